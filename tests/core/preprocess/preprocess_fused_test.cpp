// The fused filter + resampling (filterLeeShinResampled, used by preprocess) against the steps one by one; its
// Motion form (quaternions made one joint at a time, no clip-long QuatMotion) against its QuatMotion form.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "core/io/clip_io.h"
#include "core/motion/kinematics.h"
#include "core/motion/quat_motion.h"
#include "core/preprocess/lee_shin_filter.h"
#include "core/preprocess/normalize.h"
#include "core/preprocess/preprocess.h"
#include "core/preprocess/resample.h"
#include "support/real_clip.h"
#include "support/test_data.h"

namespace mm {
namespace {

double maxAbsDifference(const RowMatrix& a, const RowMatrix& b) {
  EXPECT_EQ(a.rows(), b.rows());
  EXPECT_EQ(a.cols(), b.cols());
  if (a.rows() != b.rows() || a.cols() != b.cols()) return 1e300;
  return (a - b).cwiseAbs().maxCoeff();
}

const char* const kClips[] = {"hdm05/amc/hopBothLegs1hops/HDM_bd_hopBothLegs1hops_001_120.amc",
                              "hdm05/amc/grabHighR/HDM_bd_grabHighR_001_120.amc", "cmu/amc/05_01.amc"};

TEST(PreprocessFused, FilterThenResampleBitForBitAt30Hz) {
  MM_REQUIRE_DATA();
  for (const char* rel : kClips) {
    const Clip c = test::loadRealClip(rel);
    auto q = toQuatMotion(c.skeleton, c.motion);
    ASSERT_TRUE(q.ok());
    for (int width : {5, 9}) {
      LeeShinOptions o;
      o.width = width;
      QuatMotion steps = *q;
      ASSERT_TRUE(filterLeeShin(steps, o).ok());
      auto expected = resample(steps, 30.0);
      auto fused = filterLeeShinResampled(*q, o, 30.0);
      ASSERT_TRUE(expected.ok() && fused.ok());
      EXPECT_EQ(maxAbsDifference(expected->values, fused->values), 0.0) << rel << " width " << width;
    }
    // A rate that is not a divisor: slerped frames, equal to rounding.
    QuatMotion filtered = *q;
    ASSERT_TRUE(filterLeeShin(filtered, {}).ok());
    auto expected = resample(filtered, 25.0);
    auto fused = filterLeeShinResampled(*q, {}, 25.0);
    ASSERT_TRUE(expected.ok() && fused.ok());
    EXPECT_LT(maxAbsDifference(expected->values, fused->values), 1e-12) << rel;
  }
}

// preprocess (fused, normalising after resampling) gives the clip of filter -> normalise -> resample.
TEST(PreprocessFused, SameClipAsTheStepsInThePapersOrder) {
  MM_REQUIRE_DATA();
  for (const char* rel : kClips) {
    const Clip c = test::loadRealClip(rel);
    auto q = toQuatMotion(c.skeleton, c.motion);
    ASSERT_TRUE(q.ok());
    QuatMotion steps = *q;
    ASSERT_TRUE(filterLeeShin(steps, {}).ok());
    ASSERT_TRUE(normalizeRootAndFacing(c.skeleton, steps, {}).ok());
    auto expected = resample(steps, 30.0);
    ASSERT_TRUE(expected.ok());
    auto fused = preprocess(c.skeleton, *q, PreprocessOptions{});
    ASSERT_TRUE(fused.ok());
    EXPECT_LT(maxAbsDifference(expected->values, fused->values), 1e-12) << rel;
    const Motion a = toMotion(*expected), b = toMotion(*fused);
    EXPECT_LT((jointOrigins(c.skeleton, a) - jointOrigins(c.skeleton, b)).cwiseAbs().maxCoeff(), 1e-10) << rel;
  }
}

// From channel values (preprocess's path) the same values bit for bit as from toQuatMotion's QuatMotion, at 30 Hz
// and at a rate that is not a divisor; and preprocess on a Motion equals preprocess on its QuatMotion.
TEST(PreprocessFused, FromChannelsEqualsFromQuaternionsBitForBit) {
  MM_REQUIRE_DATA();
  for (const char* rel : kClips) {
    const Clip c = test::loadRealClip(rel);
    auto q = toQuatMotion(c.skeleton, c.motion);
    ASSERT_TRUE(q.ok());
    for (double fps : {30.0, 25.0}) {
      auto fromQuats = filterLeeShinResampled(*q, {}, fps);
      auto fromChannels = filterLeeShinResampled(c.skeleton, c.motion, {}, fps);
      ASSERT_TRUE(fromQuats.ok() && fromChannels.ok());
      EXPECT_EQ(maxAbsDifference(fromQuats->values, fromChannels->values), 0.0) << rel << " at " << fps;
      EXPECT_EQ(fromChannels->name, c.motion.name);
      EXPECT_EQ(fromChannels->fps, fps);
    }
    auto viaQuats = preprocess(c.skeleton, *q, PreprocessOptions{});
    auto viaChannels = preprocess(c.skeleton, c.motion, PreprocessOptions{});
    ASSERT_TRUE(viaQuats.ok() && viaChannels.ok());
    const Motion expected = toMotion(*viaQuats, c.motion.values.row(0).data());
    EXPECT_EQ(maxAbsDifference(expected.values, viaChannels->values), 0.0) << rel;
  }
  // Bad input is refused as before: a motion of the wrong width, a bad rate.
  const Clip c = test::loadRealClip(kClips[0]);
  Motion narrow = c.motion;
  narrow.values = narrow.values.leftCols(3).eval();
  EXPECT_FALSE(filterLeeShinResampled(c.skeleton, narrow, {}, 30.0).ok());
  EXPECT_FALSE(filterLeeShinResampled(c.skeleton, c.motion, {}, 0.0).ok());
}

}  // namespace
}  // namespace mm
