// Rotations and preprocessing on real clips (HDM05 kick and lying poses, CMU dance and kicks).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "core/io/clip_io.h"
#include "core/motion/kinematics.h"
#include "core/motion/quat_motion.h"
#include "core/preprocess/normalize.h"
#include "core/preprocess/preprocess.h"
#include "support/real_clip.h"
#include "support/test_data.h"
#include "support/tolerances.h"

namespace mm {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Largest distance between the same joint (origins and tips) in two clips, metres.
double maxJointDistance(const Skeleton& s, const Motion& a, const Motion& b) {
  double worst = 0.0;
  for (const auto& [x, y] :
       {std::pair{jointOrigins(s, a), jointOrigins(s, b)}, std::pair{jointTips(s, a), jointTips(s, b)}})
    for (int f = 0; f < x.rows(); ++f)
      for (int c = 0; c < x.cols(); c += 3) worst = std::max(worst, (x.block<1, 3>(f, c) - y.block<1, 3>(f, c)).norm());
  return worst;
}

const char* const kClips[] = {"hdm05/amc/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc",
                              "hdm05/amc/lieDownFloor/HDM_bd_lieDownFloor_001_120.amc", "cmu/amc/05_02.amc",
                              "cmu/amc/135_07.amc"};

TEST(PreprocessData, EulerQuaternionEulerKeepsEveryFrameOfRealClips) {
  MM_REQUIRE_DATA();
  for (const char* name : kClips) {
    const Clip c = test::loadRealClip(name);
    const QuatMotion q = toQuatMotion(c.skeleton, c.motion).value();
    for (int f = 1; f < q.frameCount(); ++f)
      for (int r = 0; r < q.layout.rotationCount(); ++r) ASSERT_GE(q.quat(f, r).dot(q.quat(f - 1, r)), 0.0);
    const Motion back = toMotion(q, c.motion.values.row(0).data());
    const double err = maxJointDistance(c.skeleton, c.motion, back);
    std::printf("[ figure ] %s: %d frames, Euler->quaternion->Euler max joint error %.2e m\n", name,
                c.motion.frameCount(), err);
    EXPECT_LT(err, test::kEulerPoseMetres) << name;
    // Continuity: no value jumps by more than the input's largest frame-to-frame step (no 360-degree wraps).
    const double inStep =
        (c.motion.values.bottomRows(c.motion.frameCount() - 1) - c.motion.values.topRows(c.motion.frameCount() - 1))
            .cwiseAbs()
            .maxCoeff();
    const double outStep = (back.values.bottomRows(back.frameCount() - 1) - back.values.topRows(back.frameCount() - 1))
                               .cwiseAbs()
                               .maxCoeff();
    std::printf("[ figure ] %s: largest frame-to-frame channel step in %.3f deg, out %.3f deg\n", name, inStep / kDeg,
                outStep / kDeg);
    EXPECT_LE(outStep, std::max(inStep, 30 * kDeg) + 1e-9) << name;
    std::printf("[ figure ] %s: largest change of a channel value %.2e deg\n", name,
                (back.values - c.motion.values).cwiseAbs().maxCoeff() / kDeg);
  }
}

TEST(PreprocessData, ResampleTo50HzFollowsTheOriginal) {
  MM_REQUIRE_DATA();
  const Clip c = test::loadRealClip(kClips[0]);
  const Motion r = resample(c.skeleton, c.motion, 50.0).value();
  EXPECT_EQ(r.frameCount(), resampledFrameCount(c.motion.frameCount(), 120.0, 50.0));
  const Eigen::MatrixXd a = jointTips(c.skeleton, c.motion), b = jointTips(c.skeleton, r);
  double worst = 0.0, exactWorst = 0.0;
  for (int k = 0; k < r.frameCount(); ++k) {
    const double s = k * 120.0 / 50.0;
    const int i = static_cast<int>(std::floor(s + 1e-9));
    const double u = s - i;
    const Eigen::RowVectorXd expect = u < 1e-9 ? a.row(i) : Eigen::RowVectorXd((1 - u) * a.row(i) + u * a.row(i + 1));
    for (int col = 0; col < a.cols(); col += 3) {
      const double d = (b.block<1, 3>(k, col) - expect.segment<3>(col)).norm();
      worst = std::max(worst, d);
      if (u < 1e-9) exactWorst = std::max(exactWorst, d);
    }
  }
  std::printf(
      "[ figure ] 120 -> 50 Hz %s: max joint distance to the original (linear between frames) %.2e m, at "
      "coinciding frames %.2e m\n",
      kClips[0], worst, exactWorst);
  EXPECT_LT(worst, 0.005);
  EXPECT_LT(exactWorst, test::kEulerPoseMetres);
}

TEST(PreprocessData, NormalisingATurnedRealClipGivesTheSameClip) {
  MM_REQUIRE_DATA();
  for (const char* name : {kClips[1], kClips[2]}) {
    const Clip c = test::loadRealClip(name);
    QuatMotion q = toQuatMotion(c.skeleton, c.motion).value();
    ASSERT_TRUE(transformRoot(c.skeleton, q, 73 * kDeg, Eigen::Vector3d(-3.0, 0.0, 7.5)).ok());
    const Motion turned = toMotion(q, c.motion.values.row(0).data());
    const Motion n1 = normalizeRootAndFacing(c.skeleton, c.motion).value();
    const Motion n2 = normalizeRootAndFacing(c.skeleton, turned).value();
    const double err = maxJointDistance(c.skeleton, n1, n2);
    std::printf("[ figure ] %s turned 73 deg and moved, normalised vs original normalised: %.2e m\n", name, err);
    EXPECT_LT(err, test::kEulerPoseMetres) << name;
    const Pose p = computePose(c.skeleton, n1.values.row(0).data());
    EXPECT_NEAR(p.origin[0].x(), 0.0, test::kEulerPoseMetres);
    EXPECT_NEAR(p.origin[0].z(), 0.0, test::kEulerPoseMetres);
    EXPECT_NEAR(facingDirection(c.skeleton, n1.values.row(0).data()).z(), 1.0, 1e-12);
  }
}

TEST(PreprocessData, DefaultChainOnAKick) {
  MM_REQUIRE_DATA();
  const Clip c = test::loadRealClip(kClips[3]);
  const Motion out = preprocess(c.skeleton, c.motion, PreprocessOptions{}).value();
  EXPECT_EQ(out.fps, 30.0);
  EXPECT_EQ(out.frameCount(), resampledFrameCount(c.motion.frameCount(), 120.0, 30.0));
  // The filtered clip stays near the input at the same times (the filter smooths, it does not move the clip):
  // compare against the normalised, resampled but unfiltered clip.
  PreprocessOptions noFilter;
  noFilter.filter = false;
  const Motion ref = preprocess(c.skeleton, c.motion, noFilter).value();
  const double err = maxJointDistance(c.skeleton, out, ref);
  std::printf("[ figure ] %s: filter (binomial 5) moves joints by at most %.2e m\n", kClips[3], err);
  EXPECT_LT(err, 0.03);
}

}  // namespace
}  // namespace mm
