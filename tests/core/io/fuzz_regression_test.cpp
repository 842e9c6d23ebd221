// Inputs that crashed a fuzz target (tests/fuzz/regressions/<target>/), replayed with the target's own checks so
// that each stays fixed. The same files are also in the seed corpus (tests/fuzz/corpus/<target>/).
#include <gtest/gtest.h>

#include <filesystem>
#include <string>
#include <vector>

#include "core/base/file_io.h"
#include "core/io/amc.h"
#include "core/io/asf.h"
#include "core/io/bvh.h"
#include "core/io/bvh_convert.h"
#include "core/io/skeleton_builder.h"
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

// bvh_fuzz's finds: a hierarchy without channels that declared millions of frames (no bytes in the file), which
// bvhToAsf then turned into a motion of that length; now refused with the frame count named.
TEST(FuzzRegression, BvhInputsAreRefusedOrConvert) {
  const auto files = regressions("bvh_fuzz");
  EXPECT_FALSE(files.empty());
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    auto text = readFile(path);
    ASSERT_TRUE(text) << text.error().what();
    auto clip = parseBvh(*text, path.string());
    if (!clip) {
      EXPECT_NE(clip.error().what().find(path.string()), std::string::npos);
      continue;
    }
    EXPECT_TRUE(bvhToAsf(clip->skeleton, clip->motion).ok());
  }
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

// asf_fuzz's checks: a built skeleton writes and reads back with the same joints, or the input is refused.
TEST(FuzzRegression, AsfInputsWriteAndReadBackOrAreRefused) {
  const auto files = regressions("asf_fuzz");
  EXPECT_FALSE(files.empty());
  for (const auto& path : files) {
    SCOPED_TRACE(path.string());
    auto text = readFile(path);
    ASSERT_TRUE(text) << text.error().what();
    auto raw = parseAsf(*text, path.string());
    if (!raw) continue;
    auto skeleton = buildSkeleton(*raw);
    if (!skeleton) continue;
    auto written = writeAsf(*skeleton);
    if (!written) continue;
    auto again = parseAsf(*written, "written.asf");
    ASSERT_TRUE(again) << again.error().what() << "\n" << *written;
    auto rebuilt = buildSkeleton(*again);
    ASSERT_TRUE(rebuilt) << rebuilt.error().what();
    EXPECT_EQ(rebuilt->jointCount(), skeleton->jointCount());
  }
}

// The first asf_fuzz finding (CI, session 3): a bone of about 1e307 (finite) whose offset is finite in metres, but
// whose length back in file units overflowed to "inf" in writeAsf, text the reader refuses. Bones longer than
// kMaxBoneMetres are now refused when the skeleton is built, naming the bone.
TEST(FuzzRegression, BonesTooLongToWriteAreRefused) {
  auto text = readFile(std::filesystem::path(MODEMORPH_SOURCE_DIR) / "tests" / "fuzz" / "regressions" / "asf_fuzz" /
                       "length_overflows_when_written.asf");
  ASSERT_TRUE(text);
  auto raw = parseAsf(*text, "long.asf");
  ASSERT_TRUE(raw) << raw.error().what();
  auto skeleton = buildSkeleton(*raw);
  ASSERT_FALSE(skeleton);
  EXPECT_NE(skeleton.error().what().find("long.asf:33:10: bone 'lowerback' is longer than 10000 m"), std::string::npos)
      << skeleton.error().what();
  // A long but sane bone still builds, writes and reads back.
  std::string sane = *text;
  const size_t at = sane.find("length 2000");
  const size_t end = sane.find('\n', at);
  sane.replace(at, end - at, "length 300");
  auto ok = parseAsf(sane, "sane.asf");
  ASSERT_TRUE(ok) << ok.error().what();
  EXPECT_TRUE(buildSkeleton(*ok)) << "a 300-unit bone";
}

}  // namespace
}  // namespace mm
