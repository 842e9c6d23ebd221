// The alignment study (alignment_study.h) on a small real set: the variants, every cell's events, E at the ranks,
// the choice.
#include "core/studies/alignment_study.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/small_manifest.h"
#include "support/test_data.h"

namespace mm {
namespace {

TEST(AlignmentStudy, MeasuresNoneLinearThePapersAndTheManifestsAlignment) {
  MM_REQUIRE_DATA();
  auto st = studyAlignment(test::rotateArmsManifest(), {1, 2, 10});
  ASSERT_TRUE(st.ok()) << st.error().what();
  EXPECT_EQ(st->cells, 4);
  EXPECT_GT(st->referenceFrames, 10);
  ASSERT_EQ(st->variants.size(), 4u);
  EXPECT_EQ(st->variants[0].name, "none");
  EXPECT_EQ(st->variants[0].role, "no alignment");
  EXPECT_EQ(st->variants[1].name, "linear");
  EXPECT_EQ(st->variants[2].role, "the paper's");
  EXPECT_EQ(st->variants[2].name, "dtw imdtw " + AlignmentOptions{}.features);
  EXPECT_EQ(st->paper, 2);
  EXPECT_EQ(st->variants[3].role, "the manifest's");
  EXPECT_EQ(st->variants[3].name, "dtw imdtw feet_acc:2,hands_acc");
  for (const AlignmentVariant& v : st->variants) {
    // The arms circle: at least the hands getting high and leaving it are events of every cell.
    EXPECT_GE(v.events.size(), 2u) << v.name;
    for (const EventSpread& e : v.events) {
      EXPECT_EQ(e.cells, 4) << v.name << " " << e.name;
      EXPECT_TRUE(e.fraction >= 0.0 && e.fraction <= 0.5) << v.name << " " << e.name << " " << e.fraction;
    }
    EXPECT_GE(v.meanSpreadFraction, 0.0);
    EXPECT_TRUE(v.featureDistance > 0.0 && v.featureDistance < 2.0) << v.name << " " << v.featureDistance;
    // Rank 10 is beyond the data mode's 4 cells: clamped, and lossless there.
    ASSERT_EQ(v.dataRanks, (std::vector<int>{1, 2, 4})) << v.name;
    ASSERT_EQ(v.meanDegrees.size(), 3u);
    EXPECT_GT(v.meanDegrees[0], v.meanDegrees[2]) << v.name;
    EXPECT_LT(v.meanDegrees[2], 1e-6) << v.name;
  }
  EXPECT_GE(st->best, 1);  // never "none"
  EXPECT_LT(st->best, 4);
  // The choice: the least spread among the variants whose E holds against the paper's (the paper's always does).
  const AlignmentVariant& paper = st->variants[2];
  const AlignmentVariant& chosen = st->variants[static_cast<size_t>(st->chosen)];
  EXPECT_GE(st->chosen, 1);
  for (size_t r = 0; r < paper.meanDegrees.size(); ++r)
    EXPECT_LE(chosen.meanDegrees[r], paper.meanDegrees[r] * (1.0 + kAlignmentErrorSlack));
  EXPECT_LE(chosen.meanSpreadFraction, paper.meanSpreadFraction);
  // Candidates: one per feature set and reference; the manifest's own is not repeated.
  AlignmentSearch search;
  search.features = {"hands_acc", test::rotateArmsManifest().alignment.features};
  search.references = {AlignmentReference::kStyle, AlignmentReference::kMean};
  search.maxRun = 0;
  search.centreWindow = false;
  search.smooth = 0;
  auto more = studyAlignment(test::rotateArmsManifest(), {1}, search);
  ASSERT_TRUE(more.ok()) << more.error().what();
  ASSERT_EQ(more->variants.size(), 8u);
  EXPECT_EQ(more->variants[4].name, "dtw imdtw hands_acc, per style");
  EXPECT_EQ(more->variants[5].name, "dtw imdtw hands_acc, mean template");
  EXPECT_EQ(more->variants[7].name, "dtw imdtw feet_acc:2,hands_acc, mean template");
  EXPECT_EQ(more->variants[7].role, "candidate");
  const std::string summary = alignmentSummaryMarkdown(*more);
  EXPECT_NE(summary.find("| none | no alignment |"), std::string::npos) << summary;
  EXPECT_NE(summary.find("the paper's"), std::string::npos) << summary;
  const std::string md = alignmentStudyMarkdown(*st);
  EXPECT_NE(md.find("| linear"), std::string::npos);
  EXPECT_NE(md.find("rotateArms: right hand gets high"), std::string::npos);
  std::printf("[ figure ] %s", md.c_str());
}

}  // namespace
}  // namespace mm
