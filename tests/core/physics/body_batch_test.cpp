// The body trajectories and angular velocities of many frames at once (body_batch.h) against the per-frame poses
// and Eigen, on real clips (or a generated one without the data, support/lane_clip.h); every lane width against the
// one-frame kernels, bit for bit.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/motion/kinematics.h"
#include "core/physics/anthropometry.h"
#include "core/physics/center_of_mass.h"
#include "core/physics/derivative.h"
#include "core/physics/detail/body_batch.h"
#include "core/physics/detail/body_lanes.h"
#include "core/preprocess/preprocess.h"
#include "support/lane_clip.h"
#include "support/real_clip.h"
#include "support/tolerances.h"

namespace mm {
namespace {

const char* const kClips[] = {
    "hdm05/amc/hopBothLegs1hops/HDM_bd_hopBothLegs1hops_001_120.amc",
    "hdm05/amc/rotateArmsBothBackward1Reps/HDM_mm_rotateArmsBothBackward1Reps_011_120.amc",
    "hdm05/amc/lieDownFloor/HDM_bd_lieDownFloor_001_120.amc",
    "cmu/amc/135_07.amc",
};

// The reference: w(f) = log(R(b) R(a)^T) / ((b - a) dt) from the per-frame poses, through Eigen's AngleAxis.
Eigen::MatrixXd referenceOmega(const BodyTrajectories& t, int segments) {
  const int n = t.frameCount();
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(n, 3 * segments);
  for (int f = 0; n > 1 && f < n; ++f) {
    const int a = std::max(f - 1, 0), b = std::min(f + 1, n - 1);
    for (int s = 0; s < segments; ++s) {
      const Eigen::AngleAxisd aa(Eigen::Matrix3d(t.rotation(b, s) * t.rotation(a, s).transpose()));
      w.block<1, 3>(f, 3 * s) = (aa.axis() * aa.angle() / ((b - a) / t.fps)).transpose();
    }
  }
  return w;
}

double maxRelative(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return ((a - b).array().abs() / (1.0 + b.array().abs())).maxCoeff();
}

void expectBatchMatchesPoses(const Skeleton& s, const Motion& m, const std::string& name) {
  auto body = buildBodyModel(s);
  ASSERT_TRUE(body.ok()) << body.error().what();
  const BodyTrajectories batch = bodyTrajectories(*body, s, m);
  const BodyTrajectories ref = bodyTrajectories(*body, poseTrack(s, m), m.fps);
  const double centres = (batch.segmentCenters - ref.segmentCenters).cwiseAbs().maxCoeff();
  const double rotations = (batch.rotations - ref.rotations).cwiseAbs().maxCoeff();
  const double heading = (batch.heading - ref.heading).cwiseAbs().maxCoeff();
  EXPECT_LT(centres, test::kBatchPoseMetres) << name;
  EXPECT_LT(rotations, test::kBatchPoseMetres) << name;
  EXPECT_LT(heading, test::kBatchPoseMetres) << name;
  const int segs = body->segmentCount();
  Eigen::MatrixXd omega(batch.frameCount(), 3 * segs);
  detail::angularVelocityFrames(batch.rotations.data(), batch.frameCount(), segs, batch.fps, omega.data());
  const double w = maxRelative(omega, referenceOmega(ref, segs));
  EXPECT_LT(w, test::kBatchOmegaRelative) << name;
  std::printf(
      "[ figure ] %s at %.0f Hz, batch vs per-frame poses: centres %.2e m, rotations %.2e, heading %.2e rad, "
      "angular velocity %.2e (relative)\n",
      name.c_str(), m.fps, centres, rotations, heading, w);
}

TEST(BodyBatch, TrajectoriesAndAngularVelocitiesMatchThePerFramePoses) {
  for (const char* rel : kClips) {
    const Clip clip = test::laneClip(rel);
    if (clip.motion.frameCount() == 0) continue;
    expectBatchMatchesPoses(clip.skeleton, clip.motion, rel);
    auto m30 = preprocess(clip.skeleton, clip.motion, PreprocessOptions{});
    ASSERT_TRUE(m30.ok()) << m30.error().what();
    expectBatchMatchesPoses(clip.skeleton, *m30, rel);
  }
}

// A root spinning by 80 degrees a frame turns by 160 degrees between the frames around each: the lanes hand those
// to Eigen (trace < 0), which must still agree.
TEST(BodyBatch, FastSpinsTakeTheGeneralPath) {
  Clip clip = test::laneClip(kClips[0]);
  if (clip.motion.frameCount() == 0) return;
  const Joint& root = clip.skeleton.joints[0];
  int ry = -1;
  for (size_t k = 0; k < root.channels.size(); ++k)
    if (root.channels[k] == Channel::kRy) ry = root.firstDof + static_cast<int>(k);
  ASSERT_GE(ry, 0);
  for (int f = 0; f < clip.motion.frameCount(); ++f) clip.motion.values(f, ry) = f * 80.0 * std::numbers::pi / 180.0;
  expectBatchMatchesPoses(clip.skeleton, clip.motion, "spinning hop");
}

// The wide lanes (whatever this CPU picks) give the bits of the one-frame kernels, also where some frames of a
// lane group take the other paths (the series for small turns, Eigen beyond 120 degrees: the root turned by 137
// degrees every fifth frame).
TEST(BodyBatch, EveryLaneWidthGivesTheSameBits) {
  Clip clip = test::laneClip(kClips[1]);
  if (clip.motion.frameCount() == 0) return;
  auto body = buildBodyModel(clip.skeleton);
  ASSERT_TRUE(body.ok());
  const detail::BodyBatchPlan plan(*body, clip.skeleton);
  const int n = clip.motion.frameCount(), segs = body->segmentCount();
  std::vector<double> scratch(plan.joints.size() * detail::kJointScratch * 8);
  for (int spin : {0, 1}) {
    if (spin) {
      const Joint& root = clip.skeleton.joints[0];
      for (size_t k = 0; k < root.channels.size(); ++k)
        if (root.channels[k] == Channel::kRy)
          for (int f = 0; f < n; ++f) clip.motion.values(f, root.firstDof + static_cast<int>(k)) += (f / 5) * 2.4;
    }
    auto run = [&](bool wide, Eigen::MatrixXd& centres, Eigen::MatrixXd& rotations, std::vector<double>& heading) {
      centres.resize(n, 3 * segs);
      rotations.resize(n, 9 * segs);
      heading.assign(static_cast<size_t>(n), 0.0);
      std::vector<double> forward(static_cast<size_t>(n));
      const detail::BodyColumns out{centres.data(), rotations.data(), heading.data(), forward.data(), n};
      const double* v = clip.motion.values.data();
      const auto stride = clip.motion.values.cols();
      if (wide) detail::bodyFrames(plan, v, stride, 0, n, out, scratch.data());
      else detail::bodyBlocks<double>(plan, v, stride, 0, n, out, scratch.data());
    };
    Eigen::MatrixXd c1, r1, c2, r2;
    std::vector<double> h1, h2;
    run(true, c1, r1, h1);
    run(false, c2, r2, h2);
    EXPECT_TRUE(c1 == c2) << "spin " << spin;
    EXPECT_TRUE(r1 == r2) << "spin " << spin;
    EXPECT_TRUE(h1 == h2) << "spin " << spin;
    Eigen::MatrixXd w1(n, 3 * segs), w2(n, 3 * segs);
    detail::angularVelocityFrames(r1.data(), n, segs, 120.0, w1.data());
    const double endRate = 1.0 / (1.0 / 120.0);  // the ends, one-sided
    for (int s = 0; s < segs; ++s) detail::omegaGroup<double>(r1.data(), n, s, 120.0, w2.data(), 0, 0, 1, endRate);
    const int f = detail::omegaBlocks<double>(r1.data(), n, segs, 120.0, w2.data(), 1);
    for (int s = 0; s < segs; ++s) detail::omegaGroup<double>(r1.data(), n, s, 120.0, w2.data(), f, 1, 0, endRate);
    EXPECT_TRUE(w1 == w2) << "spin " << spin;
  }
}

// Savitzky-Golay filtering of columns equals its weights applied window by window, for lengths around the window
// and the lane widths.
TEST(BodyBatch, SavitzkyGolayIsItsWeightsWindowByWindow) {
  std::mt19937 rng(7);
  std::normal_distribution<double> g;
  for (int n : {1, 2, 4, 5, 6, 12, 13, 14, 21, 29, 100}) {
    Eigen::MatrixXd x(n, 5);
    for (Eigen::Index i = 0; i < x.size(); ++i) x.data()[i] = g(rng);
    for (int deriv = 0; deriv <= 2; ++deriv) {
      const Eigen::MatrixXd y = savitzkyGolay(x, 120.0, deriv);
      if (n == 1) continue;
      const int window = std::min(savitzkyGolayWindow(120.0, {}), n);
      const Eigen::MatrixXd w = savitzkyGolayWeights(window, 3, deriv, 1.0 / 120.0);
      for (int i = 0; i < n; ++i) {
        const int start = std::clamp(i - window / 2, 0, n - window);
        const Eigen::RowVectorXd expected = w.row(i - start) * x.middleRows(start, window);
        const double scale = 1.0 + expected.cwiseAbs().maxCoeff();
        EXPECT_LT((y.row(i) - expected).cwiseAbs().maxCoeff() / scale, test::kBatchOmegaRelative)
            << "n " << n << " deriv " << deriv << " row " << i;
      }
    }
  }
}

}  // namespace
}  // namespace mm

namespace mm {
namespace {

// The plan made with the body model is reused only while the skeleton and the segments still match it: a moved
// bone or a changed segment gets a plan of its own, whose trajectories are those of a fresh model.
TEST(BodyBatch, ThePlanMadeWithTheModelIsReusedOnlyWhileItMatches) {
  const Clip c = test::laneClip(kClips[0]);
  auto body = buildBodyModel(c.skeleton);
  ASSERT_TRUE(body.ok());
  ASSERT_TRUE(body->batchPlan);
  std::unique_ptr<detail::BodyBatchPlan> local;
  EXPECT_EQ(&detail::planFor(*body, c.skeleton, local), body->batchPlan.get());
  EXPECT_FALSE(local);

  Skeleton moved = c.skeleton;
  moved.joints[5].offset.y() += 0.01;
  EXPECT_NE(&detail::planFor(*body, moved, local), body->batchPlan.get());
  ASSERT_TRUE(local);
  EXPECT_EQ(local->key, detail::planKey(*body, moved));
  auto fresh = buildBodyModel(moved);
  ASSERT_TRUE(fresh.ok());
  const BodyTrajectories a = bodyTrajectories(*body, moved, c.motion);
  const BodyTrajectories b = bodyTrajectories(*fresh, moved, c.motion);
  EXPECT_EQ((a.segmentCenters - b.segmentCenters).cwiseAbs().maxCoeff(), 0.0);
  EXPECT_NE((a.segmentCenters - bodyTrajectories(*body, c.skeleton, c.motion).segmentCenters).cwiseAbs().maxCoeff(),
            0.0);

  BodyModel changed = *body;
  changed.segments[3].comFraction += 0.01;
  local.reset();
  EXPECT_NE(&detail::planFor(changed, c.skeleton, local), body->batchPlan.get());
  EXPECT_TRUE(local);
}

}  // namespace
}  // namespace mm
