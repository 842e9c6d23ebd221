// The paper's Figure 2 effect on two CMU walks of subject 35 (35_01 against 35_02): with the centre-of-mass
// acceleration alone every step looks like every other (dark diagonals one step apart, a checkerboard); with
// the feet added only steps of the same foot match (dark diagonals one stride = two steps apart).
// Measured on the profile of mean local cost along the diagonals j - i = d (dtw_image.h diagonalMeans): step
// diagonals are its local minima below the profile's median (at least 20 frames apart); they alternate between
// same-foot and opposite-foot matches, and the discrimination index compares the two.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "core/align/feature_distance.h"
#include "core/io/clip_io.h"
#include "core/plot/dtw_image.h"
#include "support/test_data.h"

namespace mm {
namespace {

struct Diagonals {
  std::vector<int> offsets;   // j - i of each step diagonal (local minimum of the profile below its median)
  double spacing = 0.0;       // median distance between neighbouring step diagonals, frames
  double sameFoot = 0.0;      // mean cost of the diagonals of the deepest one's parity (same foot)
  double oppositeFoot = 0.0;  // mean cost of the others (opposite foot)
  double median = 0.0;        // median diagonal cost (frames that do not match)
  int dark = 0;               // step diagonals darker than 60 % of the median
  // 0: opposite-foot steps match as well as same-foot ones (steps cannot be told apart);
  // 1: opposite-foot steps look as unrelated as arbitrary frames.
  double discrimination() const { return (oppositeFoot - sameFoot) / (median - sameFoot); }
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
  Diagonals d;
  d.median = sorted[sorted.size() / 2];
  std::vector<double> cost;
  for (int k : profileMinima(p.mean, d.median, 20)) {
    d.offsets.push_back(k + p.firstOffset);
    cost.push_back(p.mean[static_cast<std::size_t>(k)]);
    if (cost.back() < 0.6 * d.median) ++d.dark;
  }
  if (cost.empty()) return d;
  std::vector<int> gaps;
  for (std::size_t k = 1; k < d.offsets.size(); ++k) gaps.push_back(d.offsets[k] - d.offsets[k - 1]);
  std::sort(gaps.begin(), gaps.end());
  if (!gaps.empty()) d.spacing = gaps[gaps.size() / 2];
  const std::size_t deepest = static_cast<std::size_t>(std::min_element(cost.begin(), cost.end()) - cost.begin());
  double same = 0.0, opposite = 0.0;
  int ns = 0, no = 0;
  for (std::size_t k = 0; k < cost.size(); ++k) {
    if ((k % 2) == (deepest % 2)) {
      same += cost[k];
      ++ns;
    } else {
      opposite += cost[k];
      ++no;
    }
  }
  d.sameFoot = same / std::max(1, ns);
  d.oppositeFoot = opposite / std::max(1, no);
  std::printf(
      "%s: %zu step diagonals, median spacing %.0f frames, %d darker than 60%% of the median %.3f; "
      "same foot %.3f, opposite foot %.3f, discrimination %.2f; offsets (cost):",
      features.c_str(), d.offsets.size(), d.spacing, d.dark, d.median, d.sameFoot, d.oppositeFoot, d.discrimination());
  for (std::size_t k = 0; k < cost.size(); ++k) std::printf(" %d(%.2f)", d.offsets[k], cost[k]);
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
  // A step of subject 35 takes a bit over half a second (about 68 frames at 120 Hz); a stride two steps.
  for (const Diagonals* d : {&com, &feet, &all}) {
    EXPECT_GT(d->spacing, 50.0);
    EXPECT_LT(d->spacing, 85.0);
  }
  // com_acc alone: every step diagonal is dark (checkerboard); with the feet only every other one.
  EXPECT_EQ(com.dark, static_cast<int>(com.offsets.size()));
  EXPECT_LE(2 * feet.dark, static_cast<int>(feet.offsets.size()) + 1);
  EXPECT_LT(com.discrimination(), 0.6);
  EXPECT_GT(feet.discrimination(), 0.7);
  EXPECT_GT(feet.discrimination(), com.discrimination() + 0.25);
  EXPECT_GT(all.discrimination(), com.discrimination() + 0.15);
}

}  // namespace
}  // namespace mm
