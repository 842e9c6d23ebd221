#include "core/align/warp.h"

#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <numbers>
#include <random>

#include "core/motion/kinematics.h"
#include "support/tolerances.h"

namespace mm {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

Skeleton oneJoint(std::vector<Channel> rot, EulerConvention conv) {
  Skeleton s;
  s.convention = conv;
  Joint root;
  root.name = "root";
  root.channels = {Channel::kTx, Channel::kTy, Channel::kTz};
  for (Channel c : rot) root.channels.push_back(c);
  Joint arm;
  arm.name = "arm";
  arm.parent = 0;
  arm.tip = Eigen::Vector3d(1, 0, 0);
  arm.channels = {Channel::kRz};
  s.joints = {root, arm};
  s.assignDofIndices();
  return s;
}

TEST(Warp, SlerpsThreeDofJointsAndLerpsTheRest) {
  const Skeleton s = oneJoint({Channel::kRx, Channel::kRy, Channel::kRz}, EulerConvention::kFirstInnermost);
  Motion m;
  m.values = RowMatrix::Zero(2, s.dofCount());
  m.values.row(0) << 0, 0, 0, 10 * kDeg, 80 * kDeg, -30 * kDeg, 0;
  m.values.row(1) << 2, 4, 6, 170 * kDeg, -20 * kDeg, 60 * kDeg, 90 * kDeg;
  Result<Motion> r = sampleMotion(s, m, {0.0, 0.25, 1.0}, 30.0);
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_EQ(r->frameCount(), 3);
  EXPECT_EQ(r->fps, 30.0);
  EXPECT_NEAR((r->values.row(0) - m.values.row(0)).norm(), 0.0, 1e-12);
  EXPECT_NEAR(r->values(1, 0), 0.5, 1e-12);
  EXPECT_NEAR(r->values(1, 6), 22.5 * kDeg, 1e-12);  // 1-dof joint: linear
  const Eigen::Quaterniond q0(channelRotation(s, 0, m.values.row(0).data()));
  const Eigen::Quaterniond q1(channelRotation(s, 0, m.values.row(1).data()));
  const Eigen::Matrix3d expect = q0.slerp(0.25, q1).toRotationMatrix();
  EXPECT_NEAR((channelRotation(s, 0, r->values.row(1).data()) - expect).norm(), 0.0, 1e-9);
  EXPECT_NEAR((channelRotation(s, 0, r->values.row(2).data()) - channelRotation(s, 0, m.values.row(1).data())).norm(),
              0.0, 1e-9);
}

TEST(Warp, TimesFollowThePathAndAreMonotone) {
  const WarpPath path = {{0, 0}, {0, 1}, {1, 2}, {2, 2}, {3, 3}, {3, 4}, {3, 5}};
  Result<std::vector<double>> t = warpTimes(path, 4, 6);
  ASSERT_TRUE(t.ok());
  EXPECT_EQ(*t, (std::vector<double>{0.5, 2.0, 2.0, 4.0}));
  Result<std::vector<double>> u = warpTimes(path, 4, 6, Reference::kSecond);
  ASSERT_TRUE(u.ok());
  EXPECT_EQ(*u, (std::vector<double>{0, 0, 1.5, 3, 3, 3}));
  EXPECT_FALSE(warpTimes({{0, 0}, {2, 2}}, 3, 3).ok());
}

TEST(Warp, WarpedClipHasTheReferenceFrameCount) {
  const Skeleton s = oneJoint({Channel::kRx, Channel::kRy, Channel::kRz}, EulerConvention::kFirstInnermost);
  Motion other;
  other.values = RowMatrix::Zero(6, s.dofCount());
  for (int f = 0; f < 6; ++f) other.values(f, 0) = f;
  const WarpPath path = {{0, 0}, {1, 1}, {2, 1}, {3, 2}, {3, 3}, {3, 4}, {4, 5}};
  Result<Motion> w = warpToReference(s, other, path, 5, 120.0);
  ASSERT_TRUE(w.ok()) << w.error().what();
  ASSERT_EQ(w->frameCount(), 5);
  const double expect[5] = {0, 1, 1, 3, 5};
  for (int f = 0; f < 5; ++f) EXPECT_NEAR(w->values(f, 0), expect[f], 1e-12);
  EXPECT_FALSE(warpToReference(s, other, path, 6, 120.0).ok());  // path does not fit
  EXPECT_FALSE(sampleMotion(s, other, {7.0}, 120.0).ok());
}

TEST(Warp, SmoothedTimesKeepTheirEndsAndOrder) {
  // A staircase (a path's half-frame stairs) around the line t = 1.5 k.
  const std::vector<double> stairs = {0, 1, 3, 4, 6, 7, 9, 10, 12, 13.5};
  const std::vector<double> s = smoothWarpTimes(stairs, 2);
  ASSERT_EQ(s.size(), stairs.size());
  EXPECT_EQ(s.front(), 0.0);
  EXPECT_EQ(s.back(), 13.5);
  EXPECT_NEAR(s[1], (0 + 1 + 3) / 3.0, 1e-12);  // the window shrinks at the ends
  EXPECT_NEAR(s[4], (3 + 4 + 6 + 7 + 9) / 5.0, 1e-12);
  for (size_t k = 1; k < s.size(); ++k) EXPECT_GE(s[k], s[k - 1]);
  double before = 0.0, after = 0.0;  // nearer the line it follows
  for (size_t k = 2; k + 2 < s.size(); ++k) {
    before += std::abs(stairs[k] - 1.5 * k);
    after += std::abs(s[k] - 1.5 * k);
  }
  EXPECT_LT(after, before);
  EXPECT_EQ(smoothWarpTimes(stairs, 0), stairs);
  EXPECT_TRUE(smoothWarpTimes({}, 2).empty());
}

}  // namespace
}  // namespace mm
