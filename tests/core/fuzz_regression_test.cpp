// Inputs that crashed a fuzz target (tests/fuzz/regressions/<target>/), replayed with the target's own checks so
// that each stays fixed. The same files are also in the seed corpus (tests/fuzz/corpus/<target>/).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/amc.h"
#include "core/asf.h"
#include "core/file_io.h"
#include "core/skeleton_builder.h"
#include "fuzz/amc_fuzz_skeleton.h"

namespace mm {
namespace {

std::vector<std::filesystem::path> regressions(const std::string& target) {
  std::vector<std::filesystem::path> out;
  const auto dir = std::filesystem::path(MODEMORPH_SOURCE_DIR) / "tests" / "fuzz" / "regressions" / target;
  if (!std::filesystem::exists(dir)) return out;
  for (const auto& e : std::filesystem::directory_iterator(dir)) out.push_back(e.path());
  return out;
}


TEST(FuzzRegression, AmcInputsReadBackOrAreRefused) {
  auto raw = parseAsf(kAmcFuzzAsf, "fuzz.asf");
  ASSERT_TRUE(raw) << raw.error().what();
  auto skeleton = buildSkeleton(*raw);
  ASSERT_TRUE(skeleton) << skeleton.error().what();
  const auto files = regressions("amc_fuzz");
  EXPECT_FALSE(files.empty());
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    auto text = readFile(path);
    ASSERT_TRUE(text) << text.error().what();
    auto amc = parseAmc(*text, path.string());
    if (!amc) continue;
    auto motion = buildMotion(*amc, *skeleton);
    if (!motion) continue;
    if (!checkMotion(*skeleton, *motion)) continue;  // refused before writing: fine
    const std::string written = writeAmc(*skeleton, *motion);
    auto again = parseAmc(written, "written.amc");
    ASSERT_TRUE(again) << again.error().what() << "\n" << written;
    auto back = buildMotion(*again, *skeleton);
    ASSERT_TRUE(back) << back.error().what();
    EXPECT_EQ(back->frameCount(), motion->frameCount());
  }
}

// The first amc_fuzz finding: 3.1e307 radians is finite, but not in degrees; checkMotion refuses it by bone.
TEST(FuzzRegression, AnglesTooLargeForDegreesAreRefused) {
  auto raw = parseAsf(kAmcFuzzAsf, "fuzz.asf");
  ASSERT_TRUE(raw);
  auto skeleton = buildSkeleton(*raw);
  ASSERT_TRUE(skeleton);
  Motion m;
  m.values = RowMatrix::Zero(2, skeleton->dofCount());
  EXPECT_TRUE(checkMotion(*skeleton, m));
  m.values(1, 5) = 3.1e307;  // root rz, radians
  Status s = checkMotion(*skeleton, m);
  ASSERT_FALSE(s);
  EXPECT_NE(s.error().what().find("bone 'root': a value (3.1e+307) is too large to write"), std::string::npos)
      << s.error().what();
}

}  // namespace
}  // namespace mm
