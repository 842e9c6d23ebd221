// The accuracy figure: every HDM05 grabHighR clip against the first one (HDM_bd_grabHighR_001_120),
// features com_acc,feet_acc,hands_acc: IMDTW's path cost within 1 % of exact DTW's for at least 95 % of pairs,
// at the clips' 120 Hz and resampled to 30 Hz (the paper's rate), with the coarsest level at >= 32 windows so
// that the clips (170-460 frames) are really coarsened (2-3 levels at 120 Hz). The distribution is printed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>

#include "core/align/dtw.h"
#include "core/align/feature_distance.h"
#include "core/align/imdtw.h"
#include "core/io/clip_io.h"
#include "core/preprocess/resample.h"
#include "support/test_data.h"
#include "support/tolerances.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

std::vector<Clip> grabHighClips(double fps) {
  std::vector<fs::path> files;
  for (const auto& e : fs::directory_iterator(test::dataRoot() / "hdm05" / "amc" / "grabHighR"))
    if (e.path().extension() == ".amc") files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<Clip> clips;
  for (const fs::path& f : files) {
    Result<fs::path> asf = pairedAsf(f);
    EXPECT_TRUE(asf.ok()) << f;
    if (!asf) continue;
    Result<Clip> c = loadAsfAmc(*asf, f);
    EXPECT_TRUE(c.ok()) << c.error().what();
    if (!c) continue;
    if (fps != c->motion.fps) {
      Result<Motion> r = resample(c->skeleton, c->motion, fps);
      EXPECT_TRUE(r.ok()) << r.error().what();
      if (!r) continue;
      r->name = c->motion.name;
      c->motion = std::move(r).value();
    }
    clips.push_back(std::move(c).value());
  }
  return clips;
}

void checkAgainstFirst(double fps) {
  const std::vector<Clip> clips = grabHighClips(fps);
  ASSERT_EQ(clips.size(), 29u);
  ASSERT_NE(clips[0].motion.name.find("HDM_bd_grabHighR_001_120"), std::string::npos) << clips[0].motion.name;
  DtwFeatureOptions opt;
  opt.features = *parseFeatureSet("com_acc,feet_acc,hands_acc");
  const FeatureExtractor ex = defaultFeatureExtractor();
  std::vector<double> rel;
  int levelsMin = 99, levelsMax = 0;
  for (std::size_t k = 1; k < clips.size(); ++k) {
    Result<FeaturePair> f =
        dtwFeatures(ex, opt, clips[0].skeleton, clips[0].motion, clips[k].skeleton, clips[k].motion);
    ASSERT_TRUE(f.ok()) << f.error().what();
    Result<DtwResult> exact = exactDtw(f->a, f->b);
    ImdtwOptions io;
    io.coarsestFrames = 32;  // these clips are short: with the default (256) IMDTW would be exact DTW
    Result<ImdtwResult> im = imdtw(f->a, f->b, io);
    ASSERT_TRUE(exact.ok() && im.ok());
    ASSERT_TRUE(isValidPath(im->dtw.path, static_cast<int>(f->a.rows()), static_cast<int>(f->b.rows())));
    EXPECT_GE(im->dtw.cost, exact->cost - 1e-9);  // the tube can only lose
    rel.push_back(im->dtw.cost / exact->cost - 1.0);
    levelsMin = std::min(levelsMin, im->levels);
    levelsMax = std::max(levelsMax, im->levels);
  }
  std::vector<double> sorted = rel;
  std::sort(sorted.begin(), sorted.end());
  const auto within = std::count_if(rel.begin(), rel.end(), [](double r) { return r <= test::kImdtwRelativeCost; });
  std::printf(
      "grabHighR vs 001 at %g Hz, %zu pairs, IMDTW levels %d..%d: relative cost difference min %.3g%%, "
      "median %.3g%%, max %.3g%%; within 1%%: %td of %zu\n",
      fps, rel.size(), levelsMin, levelsMax, 100 * sorted.front(), 100 * sorted[sorted.size() / 2], 100 * sorted.back(),
      within, rel.size());
  EXPECT_GE(static_cast<double>(within), 0.95 * static_cast<double>(rel.size()));
}

TEST(DtwHdm05, ImdtwWithinOnePercentOfExactAt120Hz) {
  MM_REQUIRE_DATA();
  checkAgainstFirst(120.0);
}

TEST(DtwHdm05, ImdtwWithinOnePercentOfExactAt30Hz) {
  MM_REQUIRE_DATA();
  checkAgainstFirst(30.0);
}

}  // namespace
}  // namespace mm
