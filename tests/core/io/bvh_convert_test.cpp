#include "core/io/bvh_convert.h"

#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "core/motion/kinematics.h"
#include "support/tolerances.h"

namespace mm {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// An ASF-like skeleton: root with a rest orientation, bones with turned axis frames C, dof subsets, a dof-less
// bone (like lhipjoint) and two children at the same tip.
Skeleton asfLike() {
  Skeleton s;
  s.convention = EulerConvention::kFirstInnermost;
  auto bone = [&](const char* name, int parent, Eigen::Vector3d tip, Eigen::Vector3d axisDeg,
                  std::vector<Channel> dof) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.offset = parent < 0 ? Eigen::Vector3d::Zero() : s.joints[static_cast<size_t>(parent)].tip;
    j.tip = tip;
    j.axis =
        axisRotation(2, axisDeg.z() * kDeg) * axisRotation(1, axisDeg.y() * kDeg) * axisRotation(0, axisDeg.x() * kDeg);
    j.channels = std::move(dof);
    s.joints.push_back(std::move(j));
  };
  using C = Channel;
  bone("root", -1, {0, 0, 0}, {0, 0, 0}, {C::kTx, C::kTy, C::kTz, C::kRx, C::kRy, C::kRz});
  s.joints[0].rest = axisRotation(1, 30 * kDeg);
  bone("hip", 0, {0.1, -0.1, 0.02}, {0, 0, 0}, {});  // no dofs
  bone("femur", 1, {0.1, -0.4, 0}, {0, 0, 20}, {C::kRx, C::kRy, C::kRz});
  bone("tibia", 2, {0.1, -0.4, 0}, {0, 0, 20}, {C::kRx});
  bone("foot", 3, {0.02, -0.05, 0.1}, {-90, 0, 20}, {C::kRx, C::kRz});
  bone("back", 0, {0, 0.2, -0.01}, {0, 0, 0}, {C::kRx, C::kRy, C::kRz});
  bone("humerus", 5, {0.3, 0, 0}, {180, -30, -90}, {C::kRx, C::kRy, C::kRz});
  bone("clavicle", 5, {-0.15, 0.02, 0}, {0, 0, 0}, {C::kRy, C::kRz});
  bone("wrist", 6, {0.1, 0, 0}, {0, 90, 90}, {C::kRy});
  s.assignDofIndices();
  return s;
}

Motion randomMotion(const Skeleton& s, int frames, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> angle(-170 * kDeg, 170 * kDeg), pos(-1, 1);
  Motion m;
  m.values.resize(frames, s.dofCount());
  for (int f = 0; f < frames; ++f)
    for (const Joint& j : s.joints)
      for (size_t k = 0; k < j.channels.size(); ++k)
        m.values(f, j.firstDof + static_cast<int>(k)) = isRotation(j.channels[k]) ? angle(rng) : pos(rng);
  return m;
}

double maxDistance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  double worst = 0;
  for (int f = 0; f < a.rows(); ++f)
    for (int j = 0; j < a.cols() / 3; ++j)
      worst = std::max(worst, (a.block<1, 3>(f, 3 * j) - b.block<1, 3>(f, 3 * j)).norm());
  return worst;
}

// Largest distance between same-named joints' origins and tips (the BVH writer reorders joints depth-first).
double maxDistanceByName(const Skeleton& sa, const Motion& ma, const Skeleton& sb, const Motion& mb) {
  const Eigen::MatrixXd oa = jointOrigins(sa, ma), ob = jointOrigins(sb, mb);
  const Eigen::MatrixXd ta = jointTips(sa, ma), tb = jointTips(sb, mb);
  double worst = 0;
  for (int j = 0; j < sa.jointCount(); ++j) {
    const int k = sb.findJoint(sa.joints[static_cast<size_t>(j)].name);
    EXPECT_GE(k, 0) << sa.joints[static_cast<size_t>(j)].name;
    if (k < 0) continue;
    for (int f = 0; f < oa.rows(); ++f) {
      worst = std::max(worst, (oa.block<1, 3>(f, 3 * j) - ob.block<1, 3>(f, 3 * k)).norm());
      worst = std::max(worst, (ta.block<1, 3>(f, 3 * j) - tb.block<1, 3>(f, 3 * k)).norm());
    }
  }
  return worst;
}

TEST(BvhConvert, EulerAnglesRebuildTheMatrixForEveryOrder) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-3.1, 3.1);
  const std::array<std::array<int, 3>, 6> orders = {{{0, 1, 2}, {0, 2, 1}, {1, 0, 2}, {1, 2, 0}, {2, 0, 1}, {2, 1, 0}}};
  for (const auto& o : orders)
    for (int trial = 0; trial < 50; ++trial) {
      // Include gimbal lock (middle angle +-90 degrees) every tenth trial.
      const double mid = trial % 10 == 0 ? (trial % 20 == 0 ? 90 : -90) * kDeg : u(rng) / 2;
      const Eigen::Matrix3d r = axisRotation(o[0], u(rng)) * axisRotation(o[1], mid) * axisRotation(o[2], u(rng));
      const Eigen::Vector3d e = eulerAngles(r, o);
      const Eigen::Matrix3d back = axisRotation(o[0], e[0]) * axisRotation(o[1], e[1]) * axisRotation(o[2], e[2]);
      EXPECT_LT((back - r).cwiseAbs().maxCoeff(), 1e-9) << o[0] << o[1] << o[2] << " trial " << trial;
    }
}

TEST(BvhConvert, AsfToBvhKeepsWorldPositionsAndRotations) {
  const Skeleton asf = asfLike();
  const Motion m = randomMotion(asf, 40, 1);
  auto bvh = asfToBvh(asf, m);
  ASSERT_TRUE(bvh) << bvh.error().what();
  EXPECT_LT(maxDistance(allPoints(asf, m), allPoints(bvh->skeleton, bvh->motion)), test::kExact * 100);
  for (int f = 0; f < m.frameCount(); f += 7) {
    const Pose pa = computePose(asf, m.values.row(f).data());
    const Pose pb = computePose(bvh->skeleton, bvh->motion.values.row(f).data());
    for (size_t j = 0; j < pa.rotation.size(); ++j)
      EXPECT_LT((pa.rotation[j] - pb.rotation[j]).cwiseAbs().maxCoeff(), 1e-12);
  }
  // The dof-less bone has no channels in the BVH; every other bone rotates in Z Y X order.
  EXPECT_TRUE(bvh->skeleton.joints[1].channels.empty());
  EXPECT_EQ(bvh->skeleton.joints[3].channels, (std::vector<Channel>{Channel::kRz, Channel::kRy, Channel::kRx}));
  EXPECT_EQ(bvh->skeleton.joints[0].channels.size(), 6u);
}

TEST(BvhConvert, AsfToBvhThroughTextKeepsPositionsWithinATenthOfAMillimetre) {
  const Skeleton asf = asfLike();
  const Motion m = randomMotion(asf, 40, 2);
  auto bvh = asfToBvh(asf, m);
  ASSERT_TRUE(bvh);
  auto text = writeBvh(bvh->skeleton, bvh->motion);
  ASSERT_TRUE(text) << text.error().what();
  auto back = parseBvh(*text, "converted.bvh");
  ASSERT_TRUE(back) << back.error().what();
  const double err = maxDistanceByName(asf, m, back->skeleton, back->motion);
  EXPECT_LT(err, test::kBvhPositionMetres);
  RecordProperty("max_error_m", std::to_string(err));
}

TEST(BvhConvert, BvhToAsfAndBackKeepPositions) {
  const Skeleton asf = asfLike();
  const Motion m = randomMotion(asf, 30, 3);
  auto bvh = asfToBvh(asf, m);
  ASSERT_TRUE(bvh);
  auto again = bvhToAsf(bvh->skeleton, bvh->motion);
  ASSERT_TRUE(again) << again.error().what();
  EXPECT_EQ(again->skeleton.convention, EulerConvention::kFirstInnermost);
  EXPECT_LT(maxDistance(allPoints(asf, m), allPoints(again->skeleton, again->motion)), 1e-12);
  // asfToBvh gives every rotating bone three rotations, so every one comes back as rx ry rz.
  EXPECT_EQ(again->skeleton.joints[4].channels, (std::vector<Channel>{Channel::kRx, Channel::kRy, Channel::kRz}));
  EXPECT_EQ(again->skeleton.joints[2].channels, (std::vector<Channel>{Channel::kRx, Channel::kRy, Channel::kRz}));
}

TEST(BvhConvert, TwoRotationBvhJointsKeepTheirValues) {
  // BVH "Xrotation Zrotation" (M = Rx * Rz) becomes ASF dof "rz rx" (also Rx * Rz) with the same numbers.
  Skeleton s;
  s.convention = EulerConvention::kFirstOutermost;
  Joint r;
  r.name = "root";
  r.offset = {0.5, 1, 0};
  Joint c;
  c.name = "arm";
  c.parent = 0;
  c.offset = {0, 1, 0};
  c.tip = {1, 0, 0};
  c.channels = {Channel::kRx, Channel::kRz};
  s.joints = {r, c};
  s.assignDofIndices();
  Motion m;
  m.values.resize(1, 2);
  m.values << 0.3, -1.2;
  auto a = bvhToAsf(s, m);
  ASSERT_TRUE(a) << a.error().what();
  ASSERT_EQ(a->skeleton.jointCount(), 2);
  EXPECT_EQ(a->skeleton.joints[0].channels.size(), 6u);  // the root always gets TX TY TZ RX RY RZ
  EXPECT_EQ(a->skeleton.joints[1].channels, (std::vector<Channel>{Channel::kRz, Channel::kRx}));
  EXPECT_DOUBLE_EQ(a->motion.values(0, 6), -1.2);
  EXPECT_DOUBLE_EQ(a->motion.values(0, 7), 0.3);
  EXPECT_DOUBLE_EQ(a->motion.values(0, 0), 0.5);  // the root OFFSET moved into TX
  EXPECT_LT(maxDistanceByName(s, m, a->skeleton, a->motion), test::kExact);
}

TEST(BvhConvert, JointsAwayFromTheParentTipHangFromLinkBones) {
  // Root children at two points (like IMUSim's femurs at the hips): the second gets a dof-less link bone.
  Skeleton s;
  s.convention = EulerConvention::kFirstOutermost;
  Joint r;
  r.name = "root";
  r.channels = {Channel::kTx, Channel::kTy, Channel::kTz, Channel::kRz, Channel::kRx, Channel::kRy};
  Joint spine;
  spine.name = "spine";
  spine.parent = 0;
  spine.tip = {0, 0.3, 0};
  spine.channels = {Channel::kRz, Channel::kRx, Channel::kRy};
  Joint leg = spine;
  leg.name = "leg";
  leg.offset = {0.1, -0.1, 0};
  leg.tip = {0, -0.4, 0};
  s.joints = {r, spine, leg};
  s.assignDofIndices();
  const Motion m = randomMotion(s, 5, 9);
  auto a = bvhToAsf(s, m);
  ASSERT_TRUE(a) << a.error().what();
  ASSERT_EQ(a->skeleton.jointCount(), 4);
  const int link = a->skeleton.findJoint("leg_link");
  ASSERT_GE(link, 0);
  EXPECT_TRUE(a->skeleton.joints[static_cast<size_t>(link)].channels.empty());
  EXPECT_LT(maxDistanceByName(s, m, a->skeleton, a->motion), 1e-12);
}

TEST(BvhConvert, ParentLengthDofBecomesPositionChannels) {
  Skeleton s = asfLike();
  s.joints[3].channels.push_back(Channel::kL);  // tibia lengthens: the foot moves
  s.assignDofIndices();
  const Motion m = randomMotion(s, 10, 4);
  auto bvh = asfToBvh(s, m);
  ASSERT_TRUE(bvh);
  EXPECT_EQ(bvh->skeleton.joints[4].channels.size(), 6u);  // 3 positions + 3 rotations
  const Eigen::MatrixXd a = jointOrigins(s, m), b = jointOrigins(bvh->skeleton, bvh->motion);
  EXPECT_LT(maxDistance(a, b), 1e-12);
}

TEST(BvhConvert, RejectsMismatchedMotion) {
  const Skeleton asf = asfLike();
  Motion m;
  m.values.resize(2, 3);
  EXPECT_FALSE(asfToBvh(asf, m));
  EXPECT_FALSE(bvhToAsf(asf, m));
}

}  // namespace
}  // namespace mm
