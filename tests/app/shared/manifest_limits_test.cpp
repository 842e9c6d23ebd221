// Manifests that ask for more cells than kMaxManifestCells (core/manifest.h) are refused through parseManifest,
// with the limit in the message, before any cell is stored.
#include <gtest/gtest.h>

#include <string>

#include "app/shared/manifest_toml.h"

namespace mm::app {
namespace {

std::string labels(int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? ", \"l" : "\"l") + std::to_string(i) + "\"";
  return s + "]";
}

std::string manifestWith(int actors, int styles) {
  return "name = \"big\"\nrepresentation = \"euler\"\narrangement = \"data\"\nfps = 30\n"
         "reference = [\"l0\", \"l0\", \"1\"]\n"
         "[[mode]]\nname = \"actor\"\nlabels = " +
         labels(actors) +
         "\n"
         "[[mode]]\nname = \"style\"\nlabels = " +
         labels(styles) +
         "\n"
         "[[mode]]\nname = \"repetition\"\nlabels = [\"1\"]\n"
         "[[cell]]\nat = [\"l0\", \"l0\", \"1\"]\nmotion = \"a.amc\"\nskeleton = \"a.asf\"\n";
}

TEST(ManifestLimits, TenThousandCellsAreRefusedWithTheLimit) {
  auto m = parseManifest(manifestWith(100, 100), "big.toml", "/data");
  ASSERT_FALSE(m.ok());
  const std::string what = m.error().what();
  EXPECT_NE(what.find("big.toml"), std::string::npos) << what;
  EXPECT_NE(what.find("10000 cells; the limit is " + std::to_string(kMaxManifestCells)), std::string::npos) << what;
}

TEST(ManifestLimits, TenThousandLabelsInOneModeAreRefused) {
  auto m = parseManifest(manifestWith(10000, 1), "labels.toml", "/data");
  ASSERT_FALSE(m.ok());
  EXPECT_NE(m.error().message.find("limit " + std::to_string(kMaxManifestCells)), std::string::npos)
      << m.error().what();
}

TEST(ManifestLimits, JustUnderTheLimitIsNotRefusedForItsSize) {
  auto m = parseManifest(manifestWith(64, 64), "ok.toml", "/data");  // 4096 cells: refused only for missing cells
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().message.find("the limit is"), std::string::npos) << m.error().what();
}

}  // namespace
}  // namespace mm::app
