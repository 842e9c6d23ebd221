// Foot contacts with hysteresis and a minimum span (foot_contacts.h): the run cleaning on its own, and a real walk
// whose feet each plant in runs no shorter than the minimum, never flickering.
#include "core/physics/foot_contacts.h"

#include <gtest/gtest.h>

#include "core/io/clip_io.h"
#include "core/preprocess/preprocess.h"
#include "support/test_data.h"

namespace mm {
namespace {

std::vector<unsigned char> bits(const std::string& s) {
  std::vector<unsigned char> out;
  for (char c : s) out.push_back(c == '1' ? 1 : 0);
  return out;
}

TEST(FootContacts, ShortRunsGoAndShortGapsClose) {
  std::vector<unsigned char> m = bits("0110111110000100011111");
  cleanContactRuns(m, 3, 1);
  EXPECT_EQ(m, bits("0000111110000000011111"));  // the 2-run and the 1-run dropped
  m = bits("1110111011111");
  cleanContactRuns(m, 3, 1);
  EXPECT_EQ(m, bits("1111111111111"));  // one-frame gaps between runs filled
  m = bits("1110011");
  cleanContactRuns(m, 1, 1);
  EXPECT_EQ(m, bits("1110011"));  // a two-frame gap stays
}

TEST(FootContacts, AWalksFeetPlantInRunsAndDoNotFlicker) {
  MM_REQUIRE_DATA();
  auto clip = loadAsfAmc(test::dataRoot() / "cmu/asf/35.asf", test::dataRoot() / "cmu/amc/35_01.amc");
  ASSERT_TRUE(clip.ok()) << clip.error().what();
  auto motion = preprocess(clip->skeleton, clip->motion, PreprocessOptions{});
  ASSERT_TRUE(motion.ok());
  FootContactOptions o;
  auto c = detectFootContacts(clip->skeleton, *motion, o);
  ASSERT_TRUE(c.ok()) << c.error().what();
  ASSERT_EQ(c->points.size(), 4u);
  const int minSpan = static_cast<int>(std::lround(o.minSpanSeconds * motion->fps));
  ContactMask plain;
  ASSERT_TRUE(measureFootSkating(clip->skeleton, *motion, {}, nullptr, &plain).ok());
  for (size_t p = 0; p < c->mask.size(); ++p) {
    int runs = 0, frames = 0, plainRuns = 0;
    for (size_t f = 0; f < c->mask[p].size(); ++f) {
      frames += c->mask[p][f];
      if (c->mask[p][f] && (f == 0 || !c->mask[p][f - 1])) {
        ++runs;
        size_t e = f;
        while (e < c->mask[p].size() && c->mask[p][e]) ++e;
        EXPECT_GE(static_cast<int>(e - f), minSpan) << c->points[p] << " at " << f;
      }
      plainRuns += plain[p][f] && (f == 0 || !plain[p][f - 1]);
    }
    std::printf("[ figure ] %s: %d contact frames in %d runs (the plain detector: %d runs)\n", c->points[p].c_str(),
                frames, runs, plainRuns);
    EXPECT_GE(runs, 2) << c->points[p];          // a walk plants each foot point more than once
    EXPECT_LE(runs, plainRuns) << c->points[p];  // hysteresis merges what the plain thresholds split
    EXPECT_GE(c->contactHeight[p], 0.0);
    EXPECT_LE(c->contactHeight[p], o.exitHeightMetres);
  }
  FootContactOptions bad;
  bad.exitHeightMetres = 0.001;  // below the enter height
  EXPECT_FALSE(detectFootContacts(clip->skeleton, *motion, bad).ok());
}

}  // namespace
}  // namespace mm
