// Where tests find real clips: $MODEMORPH_DATA, else ../shared/mocap beside the checkout.
// A test that needs the data calls MM_REQUIRE_DATA(): in CI (CI=true) a missing data root fails the test,
// elsewhere the test is skipped with a message saying where the data was looked for.
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <string>

namespace mm::test {

inline std::filesystem::path dataRoot() {
  if (const char* env = std::getenv("MODEMORPH_DATA"); env && *env) return env;
  return std::filesystem::path(MODEMORPH_SOURCE_DIR) / ".." / "shared" / "mocap";
}

inline bool dataAvailable() { return std::filesystem::exists(dataRoot() / "INDEX.tsv"); }

inline bool inCI() {
  const char* ci = std::getenv("CI");
  return ci && std::string(ci) == "true";
}

// Small files the project itself keeps (broken inputs, fixtures).
inline std::filesystem::path fixture(const std::string& name) {
  return std::filesystem::path(MODEMORPH_TEST_DATA_DIR) / name;
}

}  // namespace mm::test

#define MM_REQUIRE_DATA()                                                                        \
  do {                                                                                           \
    if (!::mm::test::dataAvailable()) {                                                          \
      if (::mm::test::inCI()) FAIL() << "motion data missing in CI: " << ::mm::test::dataRoot(); \
      GTEST_SKIP() << "motion data not found at " << ::mm::test::dataRoot()                      \
                   << " (set MODEMORPH_DATA to the mocap folder)";                               \
    }                                                                                            \
  } while (0)
