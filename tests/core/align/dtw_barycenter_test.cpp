// DTW barycenter averaging (dtw_barycenter.h) on takes that are known warps of one signal: the template is that
// signal on a common timeline, the mean cost never rises, and every take's path recovers its warp.
#include "core/align/dtw_barycenter.h"

#include <gtest/gtest.h>

#include <cmath>

#include "core/align/warp.h"
#include "support/dtw_synthetic.h"
#include "support/tolerances.h"

namespace mm {
namespace {

constexpr double kBarycenterWarpFrames = 2.0;  // recovered against the true warp, frames (as kDtwWarpFrames)

AlignFunction exactAligner() {
  return [](const FeatureMatrix& t, const FeatureMatrix& take) -> Result<WarpPath> {
    auto r = exactDtw(t, take);
    if (!r) return r.error();
    return std::move(r->path);
  };
}

// Take k: the signal at times g_k(j) over [0, 199], with a wobble of amplitude a_k.
double barycenterTime(int j, int frames, double wobble) {
  const double u = j / double(frames - 1);
  return 199.0 * (u + wobble * std::sin(2 * M_PI * u) / (2 * M_PI));
}

TEST(DtwBarycenter, AveragesKnownWarpsOntoOneTimeline) {
  const test::SmoothSignal s(6, 21);
  const int lengths[] = {200, 170, 240, 220};
  const double wobbles[] = {0.0, 0.3, -0.25, 0.2};
  std::vector<FeatureMatrix> takes;
  for (int k = 0; k < 4; ++k)
    takes.push_back(s.sample(
        lengths[k], [&](int j) { return barycenterTime(j, lengths[k], wobbles[k]); }, 4));
  BarycenterOptions o;
  o.threads = 2;
  auto b = dtwBarycenter(takes, exactAligner(), o);
  ASSERT_TRUE(b.ok()) << b.error().what();
  EXPECT_EQ(b->mean.rows(), 208);  // the mean length
  for (Eigen::Index r = 0; r < b->mean.rows(); ++r) EXPECT_NEAR(b->mean.row(r).norm(), 1.0, 1e-12);
  ASSERT_GE(b->meanCost.size(), 1u);
  for (size_t k = 1; k < b->meanCost.size(); ++k) EXPECT_LT(b->meanCost[k], b->meanCost[k - 1]);
  ASSERT_EQ(b->paths.size(), 4u);
  // Every template frame shows one moment of the signal: the takes' signal times agree there.
  std::vector<std::vector<double>> times;
  for (int k = 0; k < 4; ++k) {
    ASSERT_TRUE(isValidPath(b->paths[static_cast<size_t>(k)], 208, lengths[k]));
    auto w = warpTimes(b->paths[static_cast<size_t>(k)], 208, lengths[k]);
    ASSERT_TRUE(w.ok());
    times.push_back(*w);
  }
  for (int t = 0; t < 208; ++t) {
    double mean = 0.0;
    std::vector<double> signal;
    for (int k = 0; k < 4; ++k) {
      const double f = times[static_cast<size_t>(k)][static_cast<size_t>(t)];
      const int f0 = static_cast<int>(std::floor(f));
      const double u = f - f0;
      const int f1 = std::min(f0 + 1, lengths[k] - 1);
      signal.push_back((1 - u) * barycenterTime(f0, lengths[k], wobbles[k]) +
                       u * barycenterTime(f1, lengths[k], wobbles[k]));
      mean += signal.back() / 4;
    }
    for (double v : signal) EXPECT_NEAR(v, mean, kBarycenterWarpFrames) << "template frame " << t;
  }
}

TEST(DtwBarycenter, StartsFromTheMedoidAndHonoursTheLength) {
  const test::SmoothSignal s(4, 3);
  std::vector<FeatureMatrix> takes = {test::randomFeatures(60, 4, 1),
                                      s.sample(
                                          60, [](int i) { return i; }, 4),
                                      s.sample(
                                          64, [](int i) { return i * 59.0 / 63.0; }, 4),
                                      s.sample(
                                          56, [](int i) { return i * 59.0 / 55.0; }, 4)};
  BarycenterOptions o;
  o.frames = 50;
  o.maxIterations = 0;  // the start only
  auto b = dtwBarycenter(takes, exactAligner(), o);
  ASSERT_TRUE(b.ok()) << b.error().what();
  EXPECT_NE(b->medoid, 0);  // the unstructured take is far from all others
  EXPECT_EQ(b->mean.rows(), 50);
  EXPECT_EQ(b->meanCost.size(), 1u);
}

TEST(DtwBarycenter, RefusesBadTakes) {
  EXPECT_FALSE(dtwBarycenter({}, exactAligner()).ok());
  EXPECT_FALSE(dtwBarycenter({test::randomFeatures(10, 3, 1), test::randomFeatures(10, 4, 2)}, exactAligner()).ok());
  EXPECT_FALSE(dtwBarycenter({test::randomFeatures(1, 3, 1)}, exactAligner()).ok());
  const AlignFunction failing = [](const FeatureMatrix&, const FeatureMatrix&) -> Result<WarpPath> {
    return makeError("no path");
  };
  auto r = dtwBarycenter({test::randomFeatures(10, 3, 1), test::randomFeatures(12, 3, 2)}, failing);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().what().find("no path"), std::string::npos);
}

TEST(DtwBarycenter, ResamplesFeaturesLinearly) {
  FeatureMatrix f(3, 2);
  f << 1, 0, 0, 1, -1, 0;
  const FeatureMatrix r = resampleFeatures(f, 5);
  ASSERT_EQ(r.rows(), 5);
  EXPECT_NEAR(r(0, 0), 1.0, 1e-12);
  EXPECT_NEAR(r(1, 0), std::sqrt(0.5), 1e-12);  // halfway between (1,0) and (0,1), renormalised
  EXPECT_NEAR(r(2, 1), 1.0, 1e-12);
  EXPECT_NEAR(r(4, 0), -1.0, 1e-12);
}

}  // namespace
}  // namespace mm
