#include "core/align/kinematic_features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "core/align/feature_set.h"

namespace mm {
namespace {

// Root (6 dofs) with hands and feet hanging directly from it at fixed offsets.
Skeleton limbs() {
  Skeleton s;
  s.name = "limbs";
  Joint root;
  root.name = "root";
  root.channels = {Channel::kTx, Channel::kTy, Channel::kTz, Channel::kRx, Channel::kRy, Channel::kRz};
  s.joints.push_back(root);
  const std::pair<const char*, Eigen::Vector3d> parts[] = {{"lhand", {0.3, 0.4, 0.1}},
                                                           {"rhand", {-0.3, 0.4, 0.1}},
                                                           {"lfoot", {0.1, -0.9, 0.0}},
                                                           {"rfoot", {-0.1, -0.9, 0.05}}};
  for (const auto& [name, offset] : parts) {
    Joint j;
    j.name = name;
    j.parent = 0;
    j.offset = offset;
    s.joints.push_back(j);
  }
  s.assignDofIndices();
  return s;
}

// Root moving along a circle of radius r with angular speed w (rad/frame), facing along its velocity.
Motion circle(int frames, double r, double w, double fps) {
  Motion m;
  m.fps = fps;
  m.values = RowMatrix::Zero(frames, 6);
  for (int f = 0; f < frames; ++f) {
    const double a = w * f;
    m.values(f, 0) = r * std::sin(a);
    m.values(f, 1) = 1.0;
    m.values(f, 2) = r * std::cos(a);
    m.values(f, 4) = a + std::numbers::pi / 2;  // ry: heading along the tangent
  }
  return m;
}

TEST(KinematicFeatures, PositionsAreFixedInTheHeadingFrame) {
  const Skeleton s = limbs();
  const Motion m = circle(50, 3.0, 0.05, 120.0);
  Result<RowMatrix> hands = limbFeature(s, m, true, 0);
  Result<RowMatrix> feet = limbFeature(s, m, false, 0);
  ASSERT_TRUE(hands.ok() && feet.ok());
  for (int f = 0; f < 50; ++f) {
    EXPECT_NEAR((hands->block<1, 3>(f, 0).transpose() - Eigen::Vector3d(0.3, 1.4, 0.1)).norm(), 0.0, 1e-9);
    EXPECT_NEAR((feet->block<1, 3>(f, 3).transpose() - Eigen::Vector3d(-0.1, 0.1, 0.05)).norm(), 0.0, 1e-9);
  }
}

TEST(KinematicFeatures, CircularMotionHasCentripetalAccelerationInTheLocalFrame) {
  // Every limb point is rigidly attached: in the heading frame the velocity and acceleration are constant.
  const Skeleton s = limbs();
  const double fps = 120.0, w = 0.01, r = 3.0;
  const Motion m = circle(200, r, w, fps);
  Result<RowMatrix> vel = limbFeature(s, m, false, 1);
  Result<RowMatrix> acc = limbFeature(s, m, false, 2);
  ASSERT_TRUE(vel.ok() && acc.ok());
  const double speed = (r + 0.0) * w * fps;  // of the root; a foot at offset x has radius r +- x
  for (int f = 10; f < 190; f += 30) {
    const Eigen::Vector3d v = vel->block<1, 3>(f, 0).transpose();  // left foot
    const Eigen::Vector3d a = acc->block<1, 3>(f, 0).transpose();
    EXPECT_NEAR(v.y(), 0.0, 1e-9);
    EXPECT_NEAR(std::abs(v.z()), speed, 0.05 * speed) << v.transpose();  // forward (local z) motion
    const double centripetal = a.norm();
    EXPECT_NEAR(centripetal, (r - 0.1) * std::pow(w * fps, 2), 0.05 * r * std::pow(w * fps, 2)) << a.transpose();
    EXPECT_NEAR(a.z(), 0.0, 1e-3);  // sideways, not along the heading
  }
  const Eigen::Vector3d a0 = acc->block<1, 3>(40, 0).transpose(), a1 = acc->block<1, 3>(150, 0).transpose();
  EXPECT_NEAR((a0 - a1).norm(), 0.0, 1e-6);  // the same vector in the heading frame all along
}

TEST(KinematicFeatures, RotationsIgnoreTheHeading) {
  const Skeleton s = limbs();
  const Motion m = circle(20, 3.0, 0.1, 120.0);
  Result<RowMatrix> rot = rotationFeature(s, m);
  ASSERT_TRUE(rot.ok());
  ASSERT_EQ(rot->cols(), 3);  // only the root has rotation channels
  EXPECT_NEAR(rot->norm(), 0.0, 1e-9);
}

TEST(KinematicFeatures, MissingJointsAreErrors) {
  Skeleton s = limbs();
  s.joints[1].name = "nothing";
  Result<RowMatrix> r = limbFeature(s, circle(5, 1, 0.1, 120), true, 0);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("lhand"), std::string::npos);
}

TEST(KinematicFeatures, EveryKnownFeatureIsRegistered) {
  const FeatureExtractor ex = defaultFeatureExtractor();
  for (const std::string& name : knownFeatureNames()) EXPECT_TRUE(ex.has(name)) << name;
}

}  // namespace
}  // namespace mm
