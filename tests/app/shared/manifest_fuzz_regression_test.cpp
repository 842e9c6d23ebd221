// Manifests that tripped manifest_fuzz (tests/fuzz/regressions/manifest_fuzz/): each is an Error or a Manifest,
// never undefined behaviour inside toml++; non-ASCII text stays allowed in strings and comments.
#include <gtest/gtest.h>

#include <filesystem>
#include <string>

#include "app/shared/manifest_toml.h"
#include "core/base/file_io.h"

namespace mm::app {
namespace {

TEST(ManifestFuzzRegression, EveryFileIsAnErrorOrAManifest) {
  const auto dir = std::filesystem::path(MODEMORPH_SOURCE_DIR) / "tests" / "fuzz" / "regressions" / "manifest_fuzz";
  int files = 0;
  for (const auto& e : std::filesystem::directory_iterator(dir)) {
    auto text = readFile(e.path());
    ASSERT_TRUE(text) << text.error().what();
    (void)parseManifest(*text, e.path().filename().string(), "/nonexistent-data-root");
    ++files;
  }
  EXPECT_GT(files, 0);
}

TEST(ManifestFuzzRegression, NonAsciiOutsideStringsIsRefusedByLineAndColumn) {
  auto m = parseManifest(
      "name = \"tiny\"\nrepre\xce\xaf"
      "entation = \"euler\"\n",
      "bad.toml", "/nonexistent");
  ASSERT_FALSE(m);
  EXPECT_EQ(m.error().line, 2);
  EXPECT_EQ(m.error().column, 6);
  EXPECT_NE(m.error().what().find("non-ASCII character outside a string or comment"), std::string::npos)
      << m.error().what();
}

TEST(ManifestFuzzRegression, NonAsciiInStringsAndCommentsIsFine) {
  auto m = parseManifest(
      "# S\xc3\xa9"
      "ance\nname = \"pr\xc3\xa9"
      "sentation\"\ndescription = \'\'\'\xce\xaf"
      "\n\'\'\'\n",
      "ok.toml", "/nonexistent");
  if (!m) {
    EXPECT_EQ(m.error().what().find("non-ASCII"), std::string::npos) << m.error().what();
  }
}

}  // namespace
}  // namespace mm::app
