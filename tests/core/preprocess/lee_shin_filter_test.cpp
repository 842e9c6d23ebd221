#include "core/preprocess/lee_shin_filter.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <random>

#include "core/motion/rotations.h"
#include "support/synthetic_clip.h"
#include "support/tolerances.h"

namespace mm {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// A clip with one 3-dof joint (the root) whose quaternions are set directly.
QuatMotion rotationClip(int frames, const std::function<Eigen::Quaterniond(int)>& q) {
  Skeleton s;
  Joint j;
  j.name = "root";
  j.channels = {Channel::kTx, Channel::kRx, Channel::kRy, Channel::kRz};
  s.joints = {j};
  s.assignDofIndices();
  Motion m;
  m.values = RowMatrix::Zero(frames, 4);
  for (int f = 0; f < frames; ++f) m.values(f, 0) = 0.01 * f;  // linear translation
  QuatMotion c = toQuatMotion(s, m).value();
  for (int f = 0; f < frames; ++f) c.setQuat(f, 0, q(f));
  alignHemispheres(c);
  return c;
}

Eigen::Quaterniond smooth(int f) {
  const double t = f / 120.0;
  return expMap(Eigen::Vector3d(0.6 * std::sin(1.1 * t), 0.4 * std::cos(0.7 * t + 0.3), 0.8 * std::sin(0.5 * t + 1.0)));
}

double rmsAngle(const QuatMotion& a, const QuatMotion& b, int from, int to) {
  double s = 0.0;
  for (int f = from; f < to; ++f) s += std::pow(rotationAngle(a.quat(f, 0), b.quat(f, 0)), 2);
  return std::sqrt(s / (to - from));
}

TEST(LeeShin, MasksAndWeights) {
  const std::vector<double> a = smoothingMask({MaskKind::kBinomial, 5, 1.0, 1}).value();
  ASSERT_EQ(a.size(), 5u);
  EXPECT_NEAR(a[0], 1.0 / 16, test::kExact);
  EXPECT_NEAR(a[2], 6.0 / 16, test::kExact);
  const std::vector<double> b = displacementWeights(a);
  ASSERT_EQ(b.size(), 4u);  // b_-2..b_1 = -1/16, -5/16, 5/16, 1/16
  EXPECT_NEAR(b[0], -1.0 / 16, test::kExact);
  EXPECT_NEAR(b[1], -5.0 / 16, test::kExact);
  EXPECT_NEAR(b[2], 5.0 / 16, test::kExact);
  EXPECT_NEAR(b[3], 1.0 / 16, test::kExact);
  const std::vector<double> g = smoothingMask({MaskKind::kGaussian, 0, 2.0, 1}).value();
  EXPECT_EQ(g.size(), 13u);
  EXPECT_FALSE(smoothingMask({MaskKind::kBinomial, 4, 1.0, 1}).ok());
  EXPECT_FALSE(smoothingMask({MaskKind::kGaussian, 5, 0.0, 1}).ok());
}

TEST(LeeShin, ConstantAndConstantVelocityRotationsPassUnchanged) {
  const Eigen::Quaterniond q0(Eigen::AngleAxisd(1.0, Eigen::Vector3d(1, 2, 3).normalized()));
  const Eigen::Vector3d w(0.02, -0.05, 0.03);  // half rotation vector per frame
  for (const LeeShinOptions& o :
       {LeeShinOptions{MaskKind::kBinomial, 9, 1, 1}, LeeShinOptions{MaskKind::kGaussian, 0, 3.0, 2}}) {
    QuatMotion constant = rotationClip(50, [&](int) { return q0; });
    QuatMotion velocity = rotationClip(300, [&](int f) { return q0 * expMap(f * w); });
    const QuatMotion c0 = constant, v0 = velocity;
    ASSERT_TRUE(filterLeeShin(constant, o).ok());
    ASSERT_TRUE(filterLeeShin(velocity, o).ok());
    for (int f = 0; f < 50; ++f) EXPECT_LT(rotationAngle(constant.quat(f, 0), c0.quat(f, 0)), 1e-9);
    for (int f = 0; f < 300; ++f) EXPECT_LT(rotationAngle(velocity.quat(f, 0), v0.quat(f, 0)), 1e-9) << f;
    // The linear translation (a constant velocity) passes unchanged too.
    EXPECT_LT((velocity.values.col(0) - v0.values.col(0)).cwiseAbs().maxCoeff(), 1e-12);
  }
}

TEST(LeeShin, StaysUnitLengthAndDoesNotDrift) {
  std::mt19937 rng(5);
  std::normal_distribution<double> noise(0.0, 2.0 * kDeg);
  QuatMotion clip = rotationClip(
      600, [&](int f) { return smooth(f) * expMap(0.5 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng))); });
  const QuatMotion input = clip;
  ASSERT_TRUE(filterLeeShin(clip, {MaskKind::kBinomial, 7, 1, 3}).ok());
  for (int f = 0; f < clip.frameCount(); ++f) EXPECT_NEAR(clip.quat(f, 0).norm(), 1.0, test::kExact);
  // Ends kept exactly (odd reflection), and on smooth data the output stays on the input.
  EXPECT_LT(rotationAngle(clip.quat(0, 0), input.quat(0, 0)), 1e-12);
  EXPECT_LT(rotationAngle(clip.quat(599, 0), input.quat(599, 0)), 1e-12);
  QuatMotion clean = rotationClip(600, smooth);
  const QuatMotion clean0 = clean;
  ASSERT_TRUE(filterLeeShin(clean, {MaskKind::kBinomial, 7, 1, 3}).ok());
  double worst = 0.0;
  for (int f = 0; f < 600; ++f) worst = std::max(worst, rotationAngle(clean.quat(f, 0), clean0.quat(f, 0)));
  std::printf("[ figure ] Lee-Shin binomial 7 x3 on a smooth 120 Hz rotation: max deviation %.2e deg\n", worst / kDeg);
  EXPECT_LT(worst, 0.05 * kDeg);
}

TEST(LeeShin, ReducesHighFrequencyNoise) {
  const QuatMotion clean = rotationClip(1200, smooth);
  for (double sigmaDeg : {0.5, 2.0}) {
    std::mt19937 rng(9);
    std::normal_distribution<double> noise(0.0, sigmaDeg * kDeg);
    // Per-axis rotation noise of sigmaDeg degrees (half-angle vector = half the rotation vector).
    QuatMotion noisy = rotationClip(
        1200, [&](int f) { return smooth(f) * expMap(0.5 * Eigen::Vector3d(noise(rng), noise(rng), noise(rng))); });
    const double before = rmsAngle(noisy, clean, 10, 1190);
    for (int width : {5, 9}) {
      QuatMotion filtered = noisy;
      ASSERT_TRUE(filterLeeShin(filtered, {MaskKind::kBinomial, width, 1, 1}).ok());
      const double after = rmsAngle(filtered, clean, 10, 1190);
      std::printf("[ figure ] noise %.1f deg/axis, binomial %d: RMS angle error %.3f -> %.3f deg (x%.2f)\n", sigmaDeg,
                  width, before / kDeg, after / kDeg, after / before);
      EXPECT_LT(after, (width == 5 ? 0.65 : 0.5) * before);
    }
  }
}

TEST(LeeShin, SmallAnglesMatchTheLinearMask) {
  // For tiny rotations about one axis the filter is the linear mask applied to the angle.
  std::mt19937 rng(2);
  std::normal_distribution<double> noise(0.0, 1e-4);
  std::vector<double> angle(40);
  for (double& a : angle) a = noise(rng);
  QuatMotion clip =
      rotationClip(40, [&](int f) { return expMap(Eigen::Vector3d(0, 0.5 * angle[static_cast<size_t>(f)], 0)); });
  ASSERT_TRUE(filterLeeShin(clip, {MaskKind::kBinomial, 5, 1, 1}).ok());
  const double a[5] = {1 / 16.0, 4 / 16.0, 6 / 16.0, 4 / 16.0, 1 / 16.0};
  for (int f = 2; f < 38; ++f) {
    double expect = 0.0;
    for (int j = -2; j <= 2; ++j) expect += a[j + 2] * angle[static_cast<size_t>(f + j)];
    EXPECT_NEAR(2.0 * logMap(clip.quat(f, 0)).y(), expect, 1e-11);
  }
}

TEST(LeeShin, FilterOnAMotionKeepsThePoseClose) {
  const Skeleton s = test::syntheticSkeleton();
  const Motion m = test::syntheticMotion(s, 240);
  const Motion same = filterLeeShin(s, m, {MaskKind::kBinomial, 1, 1, 1}).value();
  EXPECT_LT(test::maxPositionError(s, m, same), test::kEulerPoseMetres);
  const Motion f = filterLeeShin(s, m, {MaskKind::kBinomial, 5, 1, 1}).value();
  EXPECT_LT(test::maxPositionError(s, m, f), 0.002);  // smooth data barely moves (metres)
}

}  // namespace
}  // namespace mm
