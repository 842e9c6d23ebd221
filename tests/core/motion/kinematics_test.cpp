#include "core/motion/kinematics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/tolerances.h"

namespace mm {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Root with 6 dofs at the origin; bone "upper" of 1 m along -Y with dof rz; bone "lower" of 0.5 m along +X.
Skeleton twoBone() {
  Skeleton s;
  Joint root;
  root.name = "root";
  root.channels = {Channel::kTx, Channel::kTy, Channel::kTz, Channel::kRx, Channel::kRy, Channel::kRz};
  Joint upper;
  upper.name = "upper";
  upper.parent = 0;
  upper.tip = Eigen::Vector3d(0, -1, 0);
  upper.channels = {Channel::kRz};
  Joint lower;
  lower.name = "lower";
  lower.parent = 1;
  lower.offset = upper.tip;
  lower.tip = Eigen::Vector3d(0.5, 0, 0);
  lower.channels = {Channel::kRx, Channel::kRy, Channel::kRz};
  s.joints = {root, upper, lower};
  s.assignDofIndices();
  return s;
}

void expectNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol) {
  EXPECT_NEAR((a - b).norm(), 0.0, tol) << "got " << a.transpose() << " expected " << b.transpose();
}

TEST(Kinematics, RestPoseIsTheOffsets) {
  const Skeleton s = twoBone();
  std::vector<double> f(static_cast<size_t>(s.dofCount()), 0.0);
  const Pose p = computePose(s, f.data());
  expectNear(p.origin[1], {0, 0, 0}, test::kExact);
  expectNear(p.origin[2], {0, -1, 0}, test::kExact);
  expectNear(p.tip[2], {0.5, -1, 0}, test::kExact);
  EXPECT_NEAR(restHeight(s), 1.0, test::kExact);
}

TEST(Kinematics, KnownAnglesGiveKnownPositions) {
  const Skeleton s = twoBone();
  std::vector<double> f(static_cast<size_t>(s.dofCount()), 0.0);
  f[0] = 1.0;            // root tx
  f[6] = 90 * kDeg;      // upper rz: -Y turns to +X
  f[7 + 1] = 90 * kDeg;  // lower ry: +X turns to -Z (in the upper's frame)
  const Pose p = computePose(s, f.data());
  expectNear(p.origin[2], {2, 0, 0}, test::kExact);
  // lower's world rotation = Rz(90) * Ry(90): x -> (Ry) -z -> (Rz) -z.
  expectNear(p.tip[2], {2, 0, -0.5}, test::kExact);
}

TEST(Kinematics, EulerConventionsDiffer) {
  Skeleton s = twoBone();
  std::vector<double> f(static_cast<size_t>(s.dofCount()), 0.0);
  f[7] = 90 * kDeg;  // lower rx
  f[8] = 90 * kDeg;  // lower ry
  // ASF: first listed innermost: M = Ry * Rx; x -> x -> -z.
  Eigen::Matrix3d asf = channelRotation(s, 2, f.data());
  expectNear(asf * Eigen::Vector3d::UnitX(), {0, 0, -1}, test::kExact);
  // BVH: first listed outermost: M = Rx * Ry; x -> -z -> y.
  s.convention = EulerConvention::kFirstOutermost;
  Eigen::Matrix3d bvh = channelRotation(s, 2, f.data());
  expectNear(bvh * Eigen::Vector3d::UnitX(), {0, 1, 0}, test::kExact);
}

TEST(Kinematics, AxisFrameConjugatesTheRotation) {
  Skeleton s = twoBone();
  // Bone frame turned 90 degrees about Z: a local rx is then a rotation about world y.
  s.joints[2].axis = axisRotation(2, 90 * kDeg);
  std::vector<double> f(static_cast<size_t>(s.dofCount()), 0.0);
  f[7] = 90 * kDeg;
  const Pose p = computePose(s, f.data());
  // Rotation about world Y by +90: +X -> -Z.
  expectNear(p.tip[2], {0, -1, -0.5}, test::kExact);
}

TEST(Kinematics, LengthDofExtendsTheSegmentAndMovesChildren) {
  Skeleton s = twoBone();
  s.joints[1].channels.push_back(Channel::kL);
  s.assignDofIndices();
  std::vector<double> f(static_cast<size_t>(s.dofCount()), 0.0);
  f[7] = 0.25;  // upper l
  const Pose p = computePose(s, f.data());
  expectNear(p.tip[1], {0, -1.25, 0}, test::kExact);
  expectNear(p.origin[2], {0, -1.25, 0}, test::kExact);
}

TEST(Kinematics, AllFramesMatchSingleFrame) {
  const Skeleton s = twoBone();
  Motion m;
  m.values = RowMatrix::Zero(3, s.dofCount());
  for (int k = 0; k < 3; ++k) m.values(k, 6) = k * 30 * kDeg;
  const Eigen::MatrixXd o = jointTips(s, m);
  ASSERT_EQ(o.rows(), 3);
  ASSERT_EQ(o.cols(), 9);
  EXPECT_NEAR(o(2, 3), std::sin(60 * kDeg), test::kExact);
  EXPECT_NEAR(o(2, 4), -std::cos(60 * kDeg), test::kExact);
}

// The world rotations are the chain of localRotation (rest * C * M * C^-1), whatever the channels: a tilted
// axis frame, an `l` dof, both Euler conventions and a joint with more rotation channels than usual.
TEST(Kinematics, PoseIsTheChainOfLocalRotations) {
  for (EulerConvention convention : {EulerConvention::kFirstInnermost, EulerConvention::kFirstOutermost}) {
    Skeleton s = twoBone();
    s.convention = convention;
    s.joints[1].axis = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
    s.joints[1].rest = Eigen::AngleAxisd(-0.3, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
    s.joints[1].channels = {Channel::kRz, Channel::kL};
    s.joints[2].channels = {Channel::kRx, Channel::kRy, Channel::kRz, Channel::kRx,
                            Channel::kRy, Channel::kRz, Channel::kRx, Channel::kTy};
    s.assignDofIndices();
    Motion m;
    m.values = RowMatrix::Zero(4, s.dofCount());
    for (int f = 0; f < 4; ++f)
      for (int c = 0; c < s.dofCount(); ++c) m.values(f, c) = 0.1 * (f + 1) + 0.37 * c;
    const std::vector<Pose> track = poseTrack(s, m);
    for (int f = 0; f < 4; ++f) {
      const double* row = m.values.row(f).data();
      const Pose p = computePose(s, row);
      Eigen::Matrix3d world = Eigen::Matrix3d::Identity();
      for (int j = 0; j < s.jointCount(); ++j) {
        world = world * localRotation(s, j, row);
        EXPECT_LT((p.rotation[static_cast<size_t>(j)] - world).norm(), test::kExact) << "joint " << j;
        // poseTrack is computePose frame by frame, bit for bit.
        EXPECT_EQ(track[static_cast<size_t>(f)].rotation[static_cast<size_t>(j)], p.rotation[static_cast<size_t>(j)]);
        EXPECT_EQ(track[static_cast<size_t>(f)].origin[static_cast<size_t>(j)], p.origin[static_cast<size_t>(j)]);
        EXPECT_EQ(track[static_cast<size_t>(f)].tip[static_cast<size_t>(j)], p.tip[static_cast<size_t>(j)]);
      }
    }
  }
}

}  // namespace
}  // namespace mm
