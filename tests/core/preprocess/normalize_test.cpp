#include "core/preprocess/normalize.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/motion/kinematics.h"
#include "support/synthetic_clip.h"
#include "support/tolerances.h"

namespace mm {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Positions of every origin and tip, frames x (6 joints * 3): compared in metres.
Eigen::MatrixXd points(const Skeleton& s, const Motion& m) {
  Eigen::MatrixXd o = jointOrigins(s, m), t = jointTips(s, m);
  Eigen::MatrixXd out(o.rows(), o.cols() + t.cols());
  out << o, t;
  return out;
}

TEST(Normalize, RootAtOriginFacingPlusZHeightKept) {
  const Skeleton s = test::syntheticSkeleton();
  const Motion m = test::syntheticMotion(s, 200);
  const Motion n = normalizeRootAndFacing(s, m).value();
  const Pose p0 = computePose(s, m.values.row(0).data());
  const Pose p = computePose(s, n.values.row(0).data());
  EXPECT_NEAR(p.origin[0].x(), 0.0, test::kEulerPoseMetres);
  EXPECT_NEAR(p.origin[0].z(), 0.0, test::kEulerPoseMetres);
  EXPECT_NEAR(p.origin[0].y(), p0.origin[0].y(), test::kEulerPoseMetres);
  const Eigen::Vector3d f = facingDirection(s, n.values.row(0).data());
  EXPECT_NEAR(f.z(), 1.0, 1e-12);
  // Left hip at +X when facing +Z.
  EXPECT_GT(p.origin[1].x(), p.origin[4].x());
  // Rigid: distances between joints over the clip are unchanged, and heights too.
  const Eigen::MatrixXd a = points(s, m), b = points(s, n);
  for (int c = 1; c < a.cols(); c += 3) EXPECT_LT((a.col(c) - b.col(c)).cwiseAbs().maxCoeff(), test::kEulerPoseMetres);
}

TEST(Normalize, TurnedAndMovedClipNormalisesToTheSameClip) {
  const Skeleton s = test::syntheticSkeleton();
  const Motion m = test::syntheticMotion(s, 300);
  // Turn the clip by 73 degrees about Y and move it, and check independently that it is the turned clip.
  QuatMotion q = toQuatMotion(s, m).value();
  const Eigen::Vector3d shift(2.5, 0.0, -4.0);
  ASSERT_TRUE(transformRoot(s, q, 73 * kDeg, shift).ok());
  const Motion turned = toMotion(q, m.values.row(0).data());
  const Eigen::Matrix3d ry = Eigen::AngleAxisd(73 * kDeg, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::MatrixXd a = points(s, m), b = points(s, turned);
  for (int f = 0; f < a.rows(); ++f)
    for (int c = 0; c < a.cols(); c += 3) {
      const Eigen::Vector3d expect = ry * Eigen::Vector3d(a(f, c), a(f, c + 1), a(f, c + 2)) + shift;
      ASSERT_LT((Eigen::Vector3d(b(f, c), b(f, c + 1), b(f, c + 2)) - expect).norm(), test::kEulerPoseMetres);
    }
  const Motion n1 = normalizeRootAndFacing(s, m).value();
  const Motion n2 = normalizeRootAndFacing(s, turned).value();
  EXPECT_LT((points(s, n1) - points(s, n2)).cwiseAbs().maxCoeff(), test::kEulerPoseMetres);
}

TEST(Normalize, WithoutHipsTheRootHeadingIsUsed) {
  Skeleton s;
  Joint j;
  j.name = "hips";
  j.channels = {Channel::kTx, Channel::kTy, Channel::kTz, Channel::kRz, Channel::kRy, Channel::kRx};
  s.joints = {j};
  s.convention = EulerConvention::kFirstOutermost;
  s.assignDofIndices();
  Motion m;
  m.values = RowMatrix::Zero(3, 6);
  m.values(0, 4) = 120 * kDeg;
  m.values(0, 0) = 3.0;
  const Motion n = normalizeRootAndFacing(s, m).value();
  EXPECT_LT((computePose(s, n.values.row(0).data()).rotation[0] - Eigen::Matrix3d::Identity()).norm(), 1e-12);
  EXPECT_NEAR(n.values(0, 0), 0.0, 1e-12);
}

TEST(Normalize, RootWithoutTranslationIsAnError) {
  Skeleton s;
  Joint j;
  j.name = "root";
  j.channels = {Channel::kRy};
  s.joints = {j};
  s.assignDofIndices();
  Motion m;
  m.values = RowMatrix::Zero(2, 1);
  const Result<Motion> n = normalizeRootAndFacing(s, m);
  ASSERT_FALSE(n.ok());
  EXPECT_NE(n.error().message.find("tx ty tz"), std::string::npos);
}

}  // namespace
}  // namespace mm
