// The alignment study (alignment_study.h) on a small real set: both variants, every cell's events, E at the ranks.
#include "core/studies/alignment_study.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/small_manifest.h"
#include "support/test_data.h"

namespace mm {
namespace {

TEST(AlignmentStudy, MeasuresLinearAndTheManifestsAlignment) {
  MM_REQUIRE_DATA();
  auto st = studyAlignment(test::rotateArmsManifest(), {1, 2, 10});
  ASSERT_TRUE(st.ok()) << st.error().what();
  EXPECT_EQ(st->cells, 4);
  EXPECT_GT(st->referenceFrames, 10);
  ASSERT_EQ(st->variants.size(), 2u);
  EXPECT_EQ(st->variants[0].name, "linear");
  EXPECT_EQ(st->variants[1].name.rfind("dtw ", 0), 0u);
  for (const AlignmentVariant& v : st->variants) {
    // The arms circle: at least the hands getting high and leaving it are events of every cell.
    EXPECT_GE(v.events.size(), 2u) << v.name;
    for (const EventSpread& e : v.events) {
      EXPECT_EQ(e.cells, 4) << v.name << " " << e.name;
      EXPECT_TRUE(e.fraction >= 0.0 && e.fraction <= 0.5) << v.name << " " << e.name << " " << e.fraction;
    }
    EXPECT_GE(v.meanSpreadFraction, 0.0);
    // Rank 10 is beyond the data mode's 4 cells: clamped, and lossless there.
    ASSERT_EQ(v.dataRanks, (std::vector<int>{1, 2, 4})) << v.name;
    ASSERT_EQ(v.meanDegrees.size(), 3u);
    EXPECT_GT(v.meanDegrees[0], v.meanDegrees[2]) << v.name;
    EXPECT_LT(v.meanDegrees[2], 1e-6) << v.name;
  }
  EXPECT_TRUE(st->best == 0 || st->best == 1);
  // A candidate feature set is one more variant; the manifest's own is not repeated.
  auto more =
      studyAlignment(test::rotateArmsManifest(), {1}, {"hands_acc", test::rotateArmsManifest().alignment.features});
  ASSERT_TRUE(more.ok()) << more.error().what();
  ASSERT_EQ(more->variants.size(), 3u);
  EXPECT_EQ(more->variants[2].name, "dtw " + test::rotateArmsManifest().alignment.algorithm + " hands_acc");
  EXPECT_GE(more->best, 0);
  EXPECT_LT(more->best, 3);
  const std::string md = alignmentStudyMarkdown(*st);
  EXPECT_NE(md.find("| linear |"), std::string::npos);
  EXPECT_NE(md.find("rotateArms: right hand gets high"), std::string::npos);
  std::printf("[ figure ] %s", md.c_str());
}

}  // namespace
}  // namespace mm
