#include "core/preprocess/resample.h"

#include <gtest/gtest.h>

#include "core/motion/rotations.h"
#include "support/synthetic_clip.h"
#include "support/tolerances.h"

namespace mm {
namespace {

TEST(Resample, FrameCount) {
  EXPECT_EQ(resampledFrameCount(121, 120, 30), 31);
  EXPECT_EQ(resampledFrameCount(120, 120, 30), 30);  // duration 119/120 s -> floor(29.75) + 1
  EXPECT_EQ(resampledFrameCount(1, 120, 30), 1);
  EXPECT_EQ(resampledFrameCount(0, 120, 30), 0);
  EXPECT_EQ(resampledFrameCount(121, 120, 50), 51);
  EXPECT_EQ(resampledFrameCount(31, 30, 120), 121);
}

TEST(Resample, IntegerRatioTakesEveryFourthFrameExactly) {
  const Skeleton s = test::syntheticSkeleton();
  const Motion m = test::syntheticMotion(s, 481);
  const QuatMotion q = toQuatMotion(s, m).value();
  const QuatMotion r = resample(q, 30.0).value();
  ASSERT_EQ(r.frameCount(), 121);
  EXPECT_EQ(r.fps, 30.0);
  for (int k = 0; k < r.frameCount(); ++k)
    EXPECT_TRUE((r.values.row(k).array() == q.values.row(4 * k).array()).all()) << k;
  // Through channels: every 4th frame's pose.
  const Motion rm = resample(s, m, 30.0).value();
  Motion every4;
  every4.values.resize(121, m.values.cols());
  for (int k = 0; k < 121; ++k) every4.values.row(k) = m.values.row(4 * k);
  EXPECT_LT(test::maxPositionError(s, rm, every4), test::kEulerPoseMetres);
}

TEST(Resample, SlerpFollowsAConstantAngularVelocity) {
  const Skeleton s = test::syntheticSkeleton();
  Motion m = test::syntheticMotion(s, 121);
  QuatMotion q = toQuatMotion(s, m).value();
  const Eigen::Vector3d w(0.01, 0.02, -0.015);
  for (int f = 0; f < 121; ++f) {
    q.setQuat(f, 1, expMap(f * w));
    q.values(f, 0) = 0.5 * f;  // linear tx
  }
  const QuatMotion r = resample(q, 50.0).value();
  ASSERT_EQ(r.frameCount(), 51);
  for (int k = 0; k < 51; ++k) {
    const double s120 = k * 120.0 / 50.0;
    EXPECT_LT(rotationAngle(r.quat(k, 1), expMap(s120 * w)), 1e-12);
    EXPECT_NEAR(r.values(k, 0), 0.5 * s120, 1e-12);
  }
}

TEST(Resample, UpsamplingKeepsTheOriginalFrames) {
  const Skeleton s = test::syntheticSkeleton();
  const Motion m = test::syntheticMotion(s, 31, 30.0);
  const QuatMotion q = toQuatMotion(s, m).value();
  const QuatMotion r = resample(q, 120.0).value();
  ASSERT_EQ(r.frameCount(), 121);
  for (int k = 0; k < 31; ++k) EXPECT_TRUE((r.values.row(4 * k).array() == q.values.row(k).array()).all());
}

TEST(Resample, BadRateIsAnError) {
  const Skeleton s = test::syntheticSkeleton();
  const Motion m = test::syntheticMotion(s, 10);
  EXPECT_FALSE(resample(s, m, 0.0).ok());
  EXPECT_FALSE(resample(s, m, -5.0).ok());
}

}  // namespace
}  // namespace mm
