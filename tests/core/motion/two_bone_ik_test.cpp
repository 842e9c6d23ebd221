#include "core/motion/two_bone_ik.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>
#include <string>
#include <vector>

#include "core/motion/kinematics.h"
#include "support/synthetic_clip.h"

namespace mm {
namespace {

constexpr double kReachedMetres = 1e-9;  // a reachable target is reached to this
constexpr double kClampMetres = 1e-9;    // an unreachable one: the end at maxExtension of the full reach
constexpr double kHingeExact = 1e-12;    // the knee's turn keeps its hinge axis (unit vector entries)
constexpr double kSampledReach = 1e-5;   // full reach vs the largest of 20000 sampled knee angles (relative)
constexpr double kThighMetres = 0.40, kShinMetres = 0.42;

// Root (6 dofs) -> hip (rx ry rz) -> knee (rx only, or rx ry rz) -> ankle (rx rz): bones along -y, so the knee's
// hinge x is perpendicular to both and the full reach is thigh + shin.
Skeleton legChain(bool threeDofKnee) {
  Skeleton s;
  s.name = "leg";
  auto add = [&](const char* name, int parent, Eigen::Vector3d offset, Eigen::Vector3d tip, std::vector<Channel> ch) {
    test::addJoint(s, name, parent, offset, tip, std::move(ch));
  };
  using C = Channel;
  add("root", -1, {0, 0, 0}, {0.1, -0.05, 0}, {C::kTx, C::kTy, C::kTz, C::kRx, C::kRy, C::kRz});
  add("hip", 0, {0.1, -0.05, 0}, {0, -kThighMetres, 0}, {C::kRx, C::kRy, C::kRz});
  add("knee", 1, {0, -kThighMetres, 0}, {0, -kShinMetres, 0},
      threeDofKnee ? std::vector<C>{C::kRx, C::kRy, C::kRz} : std::vector<C>{C::kRx});
  add("ankle", 2, {0, -kShinMetres, 0}, {0, 0, 0.15}, {C::kRx, C::kRz});
  s.assignDofIndices();
  return s;
}

// A posed frame of legChain: root moved and turned, hip turned, knee bent by `knee` radians.
std::vector<double> legFrame(const Skeleton& s, double knee) {
  std::vector<double> f(static_cast<size_t>(s.dofCount()), 0.0);
  const double values[] = {0.3, 0.95, -0.2, 0.1, 0.7, -0.05, -0.4, 0.2, 0.1};
  std::copy(std::begin(values), std::end(values), f.begin());
  f[static_cast<size_t>(s.joints[2].firstDof)] = knee;
  return f;
}

Eigen::Vector3d originOf(const Skeleton& s, const std::vector<double>& frame, int joint) {
  return computePose(s, frame.data()).origin[static_cast<size_t>(joint)];
}

TEST(TwoBoneIk, ReachableTargetIsReachedOnATiltedOneDofKnee) {
  // The synthetic skeleton's knee has one channel in a tilted bone frame: its hinge is not perpendicular to the
  // bones, so the reach is not thigh + shin; sample it to check the closed form.
  const Skeleton s = test::syntheticSkeleton();
  const Motion m = test::syntheticMotion(s, 40, 30.0);
  auto chain = twoBoneChain(s, s.findJoint("lfoot"));
  ASSERT_TRUE(chain.ok()) << chain.error().what();
  std::vector<double> f(m.values.row(0).data(), m.values.row(0).data() + s.dofCount());
  const int knee = s.joints[static_cast<size_t>(chain->middle)].firstDof;
  double lowest = std::numeric_limits<double>::max(), highest = 0.0;
  for (int k = 0; k < 20000; ++k) {
    f[static_cast<size_t>(knee)] = 2.0 * std::numbers::pi * k / 20000.0;
    const double d = (originOf(s, f, chain->end) - originOf(s, f, chain->upper)).norm();
    lowest = std::min(lowest, d);
    highest = std::max(highest, d);
  }
  EXPECT_NEAR(twoBoneFullReach(s, *chain, f.data()), highest, kSampledReach * highest);
  double worst = 0.0;
  for (int frame = 0; frame < m.frameCount(); ++frame) {
    std::vector<double> row(m.values.row(frame).data(), m.values.row(frame).data() + s.dofCount());
    const Eigen::Vector3d a = originOf(s, row, chain->upper);
    const Eigen::Vector3d dir = Eigen::Vector3d(std::sin(0.7 * frame), -2.0, std::cos(1.3 * frame)).normalized();
    const double d = lowest + (0.05 + 0.85 * (frame % 10) / 9.0) * (highest - lowest);
    auto r = solveTwoBoneIk(s, *chain, a + d * dir, row.data());
    ASSERT_TRUE(r.ok()) << r.error().what();
    EXPECT_FALSE(r->clamped);
    EXPECT_LT(r->residualMetres, kReachedMetres) << "frame " << frame;
    EXPECT_LT((originOf(s, row, chain->end) - (a + d * dir)).norm(), kReachedMetres);
    worst = std::max(worst, r->residualMetres);
  }
  std::printf("[ figure ] two-bone IK, tilted 1-dof knee: largest residual %.3g m over %d targets\n", worst,
              m.frameCount());
}

TEST(TwoBoneIk, UnreachableTargetIsClampedAtMaxExtension) {
  for (bool threeDof : {false, true}) {
    const Skeleton s = legChain(threeDof);
    auto chain = twoBoneChain(s, 3);
    ASSERT_TRUE(chain.ok());
    std::vector<double> f = legFrame(s, 0.5);
    const Eigen::Vector3d a = originOf(s, f, 1);
    const Eigen::Vector3d target = a + 2.0 * Eigen::Vector3d(0.3, -1.0, 0.4).normalized();
    TwoBoneIkOptions o;
    o.maxExtension = 0.98;
    auto r = solveTwoBoneIk(s, *chain, target, f.data(), o);
    ASSERT_TRUE(r.ok());
    EXPECT_TRUE(r->clamped);
    EXPECT_NEAR(r->fullReachMetres, kThighMetres + kShinMetres, kClampMetres);
    const Eigen::Vector3d c = originOf(s, f, 3);
    EXPECT_NEAR((c - a).norm(), 0.98 * (kThighMetres + kShinMetres), kClampMetres);
    EXPECT_NEAR((c - a).normalized().cross((target - a).normalized()).norm(), 0.0, kClampMetres);  // on the ray
    EXPECT_NEAR(r->residualMetres, (target - a).norm() - 0.98 * (kThighMetres + kShinMetres), kClampMetres);
  }
}

TEST(TwoBoneIk, ThreeDofKneeBendsOnlyInItsPlane) {
  const Skeleton s = legChain(true);
  auto chain = twoBoneChain(s, 3);
  ASSERT_TRUE(chain.ok());
  std::vector<double> f = legFrame(s, 0.6);
  f[static_cast<size_t>(s.joints[2].firstDof + 2)] = 0.15;  // knee rz: the plane is not the hip's x plane
  const Pose before = computePose(s, f.data());
  const Eigen::Vector3d u = before.origin[2] - before.origin[1], v = before.origin[3] - before.origin[2];
  const Eigen::Vector3d hingeInThigh = (before.rotation[1].transpose() * u.cross(v)).normalized();
  const Eigen::Matrix3d kneeLocal = before.rotation[1].transpose() * before.rotation[2];
  const Eigen::Vector3d target = before.origin[1] + Eigen::Vector3d(0.15, -0.6, 0.2);
  auto r = solveTwoBoneIk(s, *chain, target, f.data());
  ASSERT_TRUE(r.ok());
  EXPECT_LT(r->residualMetres, kReachedMetres);
  const Pose after = computePose(s, f.data());
  const Eigen::Matrix3d turn = after.rotation[1].transpose() * after.rotation[2] * kneeLocal.transpose();
  EXPECT_LT((turn * hingeInThigh - hingeInThigh).cwiseAbs().maxCoeff(), kHingeExact);  // a turn about the hinge
  const Eigen::Vector3d u2 = after.origin[2] - after.origin[1], v2 = after.origin[3] - after.origin[2];
  EXPECT_LT(((after.rotation[1].transpose() * u2.cross(v2)).normalized() - hingeInThigh).cwiseAbs().maxCoeff(),
            kHingeExact);
}

TEST(TwoBoneIk, OneDofKneeChangesOnlyTheChainAndKeepsItsSide) {
  const Skeleton s = legChain(false);
  auto chain = twoBoneChain(s, 3);
  ASSERT_TRUE(chain.ok());
  const int knee = s.joints[2].firstDof;
  for (double bend : {0.4, -0.2}) {
    const std::vector<double> input = legFrame(s, bend);
    std::vector<double> f = input;
    const Eigen::Vector3d a = originOf(s, f, 1);
    const Eigen::Vector3d target = a + 0.7 * Eigen::Vector3d(0.2, -1.0, 0.3).normalized();
    auto r = solveTwoBoneIk(s, *chain, target, f.data());
    ASSERT_TRUE(r.ok());
    EXPECT_LT(r->residualMetres, kReachedMetres);
    EXPECT_GT(f[static_cast<size_t>(knee)] * bend, 0.0) << "the knee folded the other way";
    for (int k = 0; k < s.dofCount(); ++k)
      if (k < s.joints[1].firstDof || k > knee) {
        EXPECT_EQ(f[static_cast<size_t>(k)], input[static_cast<size_t>(k)]);
      }
    std::vector<double> again = input;  // deterministic: the same bits
    ASSERT_TRUE(solveTwoBoneIk(s, *chain, target, again.data()).ok());
    EXPECT_EQ(again, f);
  }
}

TEST(TwoBoneIk, BadInputIsAnError) {
  const Skeleton s = legChain(false);
  EXPECT_FALSE(twoBoneChain(s, 9).ok());
  EXPECT_FALSE(twoBoneChain(s, 1).ok());  // too few ancestors
  auto rootChain = twoBoneChain(s, 2);    // its upper joint would be the root
  ASSERT_FALSE(rootChain.ok());
  EXPECT_NE(rootChain.error().message.find("root"), std::string::npos);
  auto chain = twoBoneChain(s, 3);
  ASSERT_TRUE(chain.ok());
  std::vector<double> f = legFrame(s, 0.3);
  const std::vector<double> input = f;
  EXPECT_FALSE(solveTwoBoneIk(s, *chain, Eigen::Vector3d(0, std::nan(""), 0), f.data()).ok());
  for (double bad : {0.0, 1.5}) {
    TwoBoneIkOptions o;
    o.maxExtension = bad;
    EXPECT_FALSE(solveTwoBoneIk(s, *chain, Eigen::Vector3d::Zero(), f.data(), o).ok());
  }
  EXPECT_EQ(f, input);
  TwoBoneChain wrong = *chain;
  wrong.middle = 1;
  EXPECT_FALSE(solveTwoBoneIk(s, wrong, Eigen::Vector3d::Zero(), f.data()).ok());
}

}  // namespace
}  // namespace mm
