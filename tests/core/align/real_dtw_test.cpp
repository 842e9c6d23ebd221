// Time warping on real clips from ../shared/mocap: a clip against a time-stretched copy of itself, and
// warping a clip back onto the reference's timeline.
#include <gtest/gtest.h>

#include <cmath>

#include "core/align/dtw.h"
#include "core/align/feature_distance.h"
#include "core/align/imdtw.h"
#include "core/align/warp.h"
#include "core/io/clip_io.h"
#include "core/motion/kinematics.h"
#include "core/preprocess/resample.h"
#include "support/test_data.h"
#include "support/tolerances.h"

namespace mm {
namespace {

Clip loadCmu(const std::string& trial) {
  const auto root = test::dataRoot() / "cmu";
  Result<Clip> c =
      loadAsfAmc(root / "asf" / (trial.substr(0, trial.find('_')) + ".asf"), root / "amc" / (trial + ".amc"));
  EXPECT_TRUE(c.ok()) << c.error().what();
  return c.ok() ? std::move(c).value() : Clip{};
}

// B = A played 1.5 times slower (resampled to 180 Hz, then labelled 120 Hz again).
Motion slowed(const Clip& a) {
  Result<Motion> r = resample(a.skeleton, a.motion, 180.0);
  EXPECT_TRUE(r.ok()) << r.error().what();
  Motion m = r.ok() ? std::move(r).value() : Motion{};
  m.fps = a.motion.fps;
  return m;
}

TEST(RealDtw, RecoversTheStretchOfARealWalk) {
  MM_REQUIRE_DATA();
  const Clip a = loadCmu("35_01");
  const Motion b = slowed(a);
  ASSERT_GT(b.frameCount(), a.motion.frameCount() * 14 / 10);
  DtwFeatureOptions opt;
  opt.features = *parseFeatureSet("feet_pos,hands_pos,rotations");  // positions do not change with the speed
  Result<FeaturePair> f = dtwFeatures(defaultFeatureExtractor(), opt, a.skeleton, a.motion, a.skeleton, b);
  ASSERT_TRUE(f.ok()) << f.error().what();
  Result<DtwResult> exact = exactDtw(f->a, f->b);
  ImdtwOptions io;
  io.coarsestFrames = 32;  // coarsen this short clip (358 frames) for real
  Result<ImdtwResult> im = imdtw(f->a, f->b, io);
  ASSERT_TRUE(exact.ok() && im.ok());
  EXPECT_GE(im->levels, 2);
  EXPECT_NEAR(im->dtw.cost, exact->cost, test::kImdtwRelativeCost * exact->cost);
  for (const WarpPath* path : {&exact->path, &im->dtw.path}) {
    ASSERT_TRUE(isValidPath(*path, a.motion.frameCount(), b.frameCount()));
    Result<std::vector<double>> t = warpTimes(*path, a.motion.frameCount(), b.frameCount());
    ASSERT_TRUE(t.ok());
    int far = 0;
    for (int i = 0; i < a.motion.frameCount(); ++i)
      if (std::abs((*t)[static_cast<std::size_t>(i)] - 1.5 * i) > test::kDtwWarpFrames) ++far;
    EXPECT_LE(far, a.motion.frameCount() / 50) << "frames off the known stretch by more than 2 frames";
  }
}

TEST(RealDtw, WarpedClipFollowsTheReferencePoses) {
  MM_REQUIRE_DATA();
  const Clip a = loadCmu("35_01");
  const Motion b = slowed(a);
  DtwFeatureOptions opt;
  opt.features = *parseFeatureSet("feet_pos,hands_pos,rotations");
  Result<FeaturePair> f = dtwFeatures(defaultFeatureExtractor(), opt, a.skeleton, a.motion, a.skeleton, b);
  ASSERT_TRUE(f.ok());
  Result<ImdtwResult> im = imdtw(f->a, f->b);
  ASSERT_TRUE(im.ok());
  Result<Motion> w = warpToReference(a.skeleton, b, im->dtw.path, a.motion.frameCount(), a.motion.fps);
  ASSERT_TRUE(w.ok()) << w.error().what();
  ASSERT_EQ(w->frameCount(), a.motion.frameCount());
  const Eigen::MatrixXd pa = jointOrigins(a.skeleton, a.motion), pw = jointOrigins(a.skeleton, *w);
  double worst = 0.0, sum = 0.0;
  for (int i = 0; i < pa.rows(); ++i)
    for (int j = 0; j < pa.cols(); j += 3) {
      const double d = (pa.block<1, 3>(i, j) - pw.block<1, 3>(i, j)).norm();
      worst = std::max(worst, d);
      sum += d;
    }
  const double mean = sum / (pa.rows() * pa.cols() / 3.0);
  EXPECT_LT(mean * 100.0, 1.0) << "mean joint distance, cm";
  EXPECT_LT(worst * 100.0, 6.0) << "worst joint distance, cm";
}

}  // namespace
}  // namespace mm
