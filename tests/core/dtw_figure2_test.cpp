// The paper's Figure 2 effect on two CMU walks of subject 35 (35_01 against 35_02): with the centre-of-mass
// acceleration alone every step looks like every other (dark diagonals one step apart, a checkerboard); with
// the feet added only steps of the same foot match (dark diagonals one stride = two steps apart).
// Measured on the profile of mean local cost along the diagonals j - i = d (dtw_image.h diagonalMeans):
// dark diagonals are its local minima below the profile's median, at least a third of a step apart.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "core/clip_io.h"
#include "core/dtw_image.h"
#include "core/feature_distance.h"
#include "support/test_data.h"

namespace mm {
namespace {

struct Diagonals {
  std::vector<int> offsets;  // j - i of each dark diagonal
  double spacing = 0.0;      // median distance between neighbouring dark diagonals, frames
};

Diagonals darkDiagonals(const Clip& a, const Clip& b, const std::string& features) {
  DtwFeatureOptions opt;
  opt.features = *parseFeatureSet(features);
  Result<FeaturePair> f = dtwFeatures(defaultFeatureExtractor(), opt, a.skeleton, a.motion, b.skeleton, b.motion);
  EXPECT_TRUE(f.ok()) << f.error().what();
  if (!f) return {};
  const int shorter = static_cast<int>(std::min(f->a.rows(), f->b.rows()));
  const DiagonalProfile p = diagonalMeans(f->a, f->b, shorter / 3);
  std::vector<double> sorted = p.mean;
  std::sort(sorted.begin(), sorted.end());
  const double median = sorted[sorted.size() / 2];
  Diagonals d;
  for (int k : profileMinima(p.mean, median, 20)) d.offsets.push_back(k + p.firstOffset);
  std::vector<int> gaps;
  for (std::size_t k = 1; k < d.offsets.size(); ++k) gaps.push_back(d.offsets[k] - d.offsets[k - 1]);
  std::sort(gaps.begin(), gaps.end());
  if (!gaps.empty()) d.spacing = gaps[gaps.size() / 2];
  std::printf("%s: %zu dark diagonals, median spacing %.0f frames, offsets:", features.c_str(), d.offsets.size(),
              d.spacing);
  for (int o : d.offsets) std::printf(" %d", o);
  std::printf("\n");
  return d;
}

TEST(DtwFigure2, FeetTellTheStepsApart) {
  MM_REQUIRE_DATA();
  const auto root = test::dataRoot() / "cmu";
  Result<Clip> a = loadAsfAmc(root / "asf" / "35.asf", root / "amc" / "35_01.amc");
  Result<Clip> b = loadAsfAmc(root / "asf" / "35.asf", root / "amc" / "35_02.amc");
  ASSERT_TRUE(a.ok() && b.ok());
  const Diagonals com = darkDiagonals(*a, *b, "com_acc");
  const Diagonals feet = darkDiagonals(*a, *b, "com_acc,feet_acc");
  const Diagonals all = darkDiagonals(*a, *b, "com_acc,feet_acc,hands_acc");
  // A step of subject 35 takes about half a second (60 frames at 120 Hz); a stride two steps.
  EXPECT_GT(com.spacing, 40.0);
  EXPECT_LT(com.spacing, 80.0);
  EXPECT_NEAR(feet.spacing / com.spacing, 2.0, 0.4);
  EXPECT_NEAR(all.spacing / com.spacing, 2.0, 0.4);
  EXPECT_LT(feet.offsets.size(), com.offsets.size());
}

}  // namespace
}  // namespace mm
