// readAmc (the one-pass AMC reader) against the two-step path parseAmc + buildMotion: the same values bit for bit
// on real clips and on unusual but valid text, the same error (file, line, column, message) on every broken file;
// the frame limit.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>

#include "core/amc.h"
#include "core/asf.h"
#include "core/clip_io.h"
#include "core/file_io.h"
#include "support/test_data.h"

namespace mm {
namespace {

Skeleton smallSkeleton() {
  Result<Skeleton> s = loadAsf(test::fixture("small.asf"));
  EXPECT_TRUE(s.ok()) << (s ? "" : s.error().what());
  return s ? *s : Skeleton{};
}

// Both paths on `text`: equal results (values compared bit for bit) or equal errors.
void expectSameAsTwoStep(const std::string& text, const Skeleton& skeleton, const std::string& what,
                         int maxFrames = kMaxAmcFrames) {
  Result<Motion> one = readAmc(text, "t.amc", skeleton, 120.0, "n", maxFrames);
  Result<RawAmc> raw = parseAmc(text, "t.amc", maxFrames);
  Result<Motion> two = raw ? buildMotion(*raw, skeleton, 120.0, "n") : Result<Motion>(raw.error());
  ASSERT_EQ(one.ok(), two.ok()) << what << ": " << (one ? two.error().what() : one.error().what());
  if (!one) {
    EXPECT_EQ(one.error().what(), two.error().what()) << what;
    return;
  }
  ASSERT_EQ(one->values.rows(), two->values.rows()) << what;
  ASSERT_EQ(one->values.cols(), two->values.cols()) << what;
  EXPECT_EQ(std::memcmp(one->values.data(), two->values.data(), sizeof(double) * one->values.size()), 0) << what;
  EXPECT_EQ(one->name, "n");
}

std::string smallText() {
  Result<std::string> t = readFile(test::fixture("small.amc"));
  EXPECT_TRUE(t.ok());
  return t ? *t : std::string();
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
  return s;
}

std::string replacedOnce(std::string s, const std::string& from, const std::string& to) {
  const size_t at = s.rfind(from);
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

TEST(AmcRead, UnusualButValidTextMatchesTwoStep) {
  const Skeleton s = smallSkeleton();
  const std::string t = smallText();
  expectSameAsTwoStep(t, s, "as is");
  expectSameAsTwoStep(replaced(t, "\n", "\r\n"), s, "CRLF");
  expectSameAsTwoStep(replaced(t, " ", "\t, "), s, "tabs and commas");
  expectSameAsTwoStep(replaced(t, "lfemur", "LFemur"), s, "upper case");
  expectSameAsTwoStep(replacedOnce(t, "lfemur 10", "LFEMUR 10"), s, "two spellings");
  expectSameAsTwoStep(replaced(t, " 17 ", " 1.7e1 "), s, "exponent");
  expectSameAsTwoStep(replaced(t, " 17 ", " +17.000000000000000000001 "), s, "long mantissa");
  expectSameAsTwoStep(replaced(t, ":DEGREES\n", "") + ":RADIANS\n", s, "header after the frames");
  expectSameAsTwoStep(replaced(t, ":DEGREES\n", ":RADIANS\n"), s, "radians");
  expectSameAsTwoStep(replaced(t, "\n2\n", "\n# comment\n\n0002\n"), s, "comment, blank line, leading zeros");
  expectSameAsTwoStep(t.substr(0, t.size() - 1), s, "no final newline");
}

TEST(AmcRead, BrokenTextGivesTheTwoStepError) {
  const Skeleton s = smallSkeleton();
  const std::string t = smallText();
  expectSameAsTwoStep("", s, "empty");
  expectSameAsTwoStep(replaced(t, "ltibia 40", "ltibia 40 1"), s, "extra value");
  expectSameAsTwoStep(replaced(t, "ltibia 40", "ltibia"), s, "missing value");
  expectSameAsTwoStep(replaced(t, " 17 ", " 1x7 "), s, "garbage value");
  expectSameAsTwoStep(replaced(t, " 17 ", " nan "), s, "nan");
  expectSameAsTwoStep(replaced(t, " 17 ", " 1e999 "), s, "out of range");
  expectSameAsTwoStep(replaced(t, "\n2\n", "\n2 x\n"), s, "text after the frame number");
  expectSameAsTwoStep(replaced(t, "\n3\n", "\n1000000000\n"), s, "frame number jumps to a billion");
  expectSameAsTwoStep(replaced(t, "\n1\n", "\n2147483647\n"), s, "frame numbers beyond int");
  expectSameAsTwoStep(replaced(t, "lowerback 1 2 3\n2", "2"), s, "bone missing");
  expectSameAsTwoStep(replaced(t, "ltibia 40\n", "ltibia 40\nltibia 40\n"), s, "bone twice");
  expectSameAsTwoStep(replaced(t, "ltibia", "lthumb"), s, "unknown bone");
  for (const auto& entry : std::filesystem::directory_iterator(test::fixture("broken"))) {
    if (entry.path().extension() != ".amc") continue;
    Result<std::string> text = readFile(entry.path());
    ASSERT_TRUE(text.ok());
    expectSameAsTwoStep(*text, s, entry.path().filename().string());
  }
}

TEST(AmcRead, FrameLimitIsRefusedWithTheLimit) {
  const Skeleton s = smallSkeleton();
  const std::string t = smallText();  // 3 frames
  expectSameAsTwoStep(t, s, "at the limit", 3);
  expectSameAsTwoStep(t, s, "over the limit", 2);
  Result<Motion> m = readAmc(t, "t.amc", s, 120.0, "", 2);
  ASSERT_FALSE(m.ok());
  EXPECT_EQ(m.error().line, 14);
  EXPECT_NE(m.error().message.find("the limit is 2 frames per clip"), std::string::npos) << m.error().what();
}

TEST(AmcRead, RealClipsMatchTwoStep) {
  MM_REQUIRE_DATA();
  const std::filesystem::path root = test::dataRoot();
  for (const char* rel : {"cmu/amc/16_15.amc", "cmu/amc/05_01.amc", "hdm05/amc/grabHighR/HDM_bd_grabHighR_001_120.amc"}) {
    const std::filesystem::path amc = root / rel;
    ASSERT_TRUE(std::filesystem::exists(amc)) << amc;
    Result<std::filesystem::path> asf = pairedAsf(amc);
    ASSERT_TRUE(asf.ok());
    Result<Skeleton> s = loadAsf(*asf);
    ASSERT_TRUE(s.ok());
    Result<std::string> text = readFile(amc);
    ASSERT_TRUE(text.ok());
    expectSameAsTwoStep(*text, *s, rel);
  }
}

}  // namespace
}  // namespace mm
