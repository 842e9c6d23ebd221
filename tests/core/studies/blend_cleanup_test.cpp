// The footplant cleanup on the blends of the skating table (blend_study.h), HDM05 reach (5 actors x {grabHighR,
// depositFloorR} x 4 takes): the clip `synth` writes slides at its voted contacts by at most 1 cm/s on average and
// 5 cm/s at the 95th percentile for every interpolating blend, where the uncleaned clip slides far more.
#include <gtest/gtest.h>

#include <cstdio>

#include "core/dataset/data_root.h"
#include "core/dataset/mocap_index.h"
#include "core/studies/blend_study.h"
#include "support/test_data.h"

namespace mm {
namespace {

constexpr double kPlantedMeanCmPerS = 1.0;  // the goal of the issue: at most 1 cm/s mean ...
constexpr double kPlantedP95CmPerS = 5.0;   // ... and 5 cm/s at the 95th percentile (originals: 4.5 and 11.8)

TEST(BlendCleanup, InterpolatedReachBlendsStandStill) {
  MM_REQUIRE_DATA();
  auto index = readIndex(test::dataRoot());
  ASSERT_TRUE(index.ok()) << index.error().what();
  ManifestRequest r;
  r.database = "HDM05";
  r.styles = {"grabHighR", "depositFloorR"};
  r.repetitions = 4;
  auto m = manifestFromIndex(*index, r);
  ASSERT_TRUE(m.ok()) << m.error().what();
  m->dataRoot = test::dataRoot();
  m->alignment.reference = AlignmentReference::kMean;
  m->alignment.features = "hands_acc";
  m->alignment.maxRun = 2;
  m->alignment.centreWindow = true;
  m->alignment.smooth = 2;
  auto model = buildMorphModel(*m);
  ASSERT_TRUE(model.ok()) << model.error().what();
  auto st = studyBlends(*model, "lossless");
  ASSERT_TRUE(st.ok()) << st.error().what();
  int interpolated = 0;
  for (const BlendRow& row : st->rows) {
    if (!row.usable) continue;
    std::printf(
        "[ figure ] %s: %d voted contact frames at %.0f Hz, slide %.2f / %.2f cm/s, planted %.2f / %.2f, "
        "height off %.2f cm\n",
        row.blend.c_str(), row.votedContactFrames, row.usableFps, row.unplantedSlide.meanCmPerS,
        row.unplantedSlide.p95CmPerS, row.plantedSlide.meanCmPerS, row.plantedSlide.p95CmPerS,
        row.plantedHeightErrorCm);
    if (row.blend.rfind("extrapolated", 0) == 0) continue;  // not the goal's blends (see the closing note)
    ++interpolated;
    EXPECT_GT(row.votedContactFrames, 0) << row.blend;
    EXPECT_GT(row.unplantedSlide.meanCmPerS, kPlantedMeanCmPerS) << row.blend;  // there is something to clean
    EXPECT_LE(row.plantedSlide.meanCmPerS, kPlantedMeanCmPerS) << row.blend;
    EXPECT_LE(row.plantedSlide.p95CmPerS, kPlantedP95CmPerS) << row.blend;
  }
  EXPECT_EQ(interpolated, 3);  // mean, halfway styles, halfway actors
}

}  // namespace
}  // namespace mm
