// readAmc (the one-pass AMC reader) against the two-step path parseAmc + buildMotion: the same values bit for bit
// on real clips and on unusual but valid text, the same error (file, line, column, message) on every broken file;
// the frame limit.
#include <gtest/gtest.h>

#include <cstring>
#include <filesystem>
#include <string>

#include "core/base/file_io.h"
#include "core/io/amc.h"
#include "core/io/asf.h"
#include "core/io/clip_io.h"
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
  Result<RawAmc> raw = parseAmc(text, "t.amc", maxFrames);
  Result<Motion> two = raw ? buildMotion(*raw, skeleton, 120.0, "n") : Result<Motion>(raw.error());
  for (const AmcReadCode code : {AmcReadCode::kBest, AmcReadCode::kBaseline}) {  // AVX-512 where the CPU has it
    const std::string label = what + (code == AmcReadCode::kBest ? " (best code)" : " (baseline code)");
    Result<Motion> one = readAmc(text, "t.amc", skeleton, 120.0, "n", maxFrames, code);
    ASSERT_EQ(one.ok(), two.ok()) << label << ": " << (one ? two.error().what() : one.error().what());
    if (!one) {
      EXPECT_EQ(one.error().what(), two.error().what()) << label;
      continue;
    }
    ASSERT_EQ(one->values.rows(), two->values.rows()) << label;
    ASSERT_EQ(one->values.cols(), two->values.cols()) << label;
    EXPECT_EQ(std::memcmp(one->values.data(), two->values.data(), sizeof(double) * one->values.size()), 0) << label;
    EXPECT_EQ(one->name, "n");
  }
}

std::string smallText() {
  Result<std::string> t = readFile(test::fixture("small.amc"));
  EXPECT_TRUE(t.ok());
  return t ? *t : std::string();
}

std::string replaced(std::string s, const std::string& from, const std::string& to) {
  for (size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size()))
    s.replace(at, from.size(), to);
  return s;
}

// `from` replaced once: its last occurrence, or (nearMiddle) the first one in the second half of `s`, away from
// the end, where the reader scans bytewise.
std::string replacedOnce(std::string s, const std::string& from, const std::string& to, bool nearMiddle = false) {
  const size_t at = nearMiddle ? s.find(from, s.size() / 2) : s.rfind(from);
  if (at != std::string::npos) s.replace(at, from.size(), to);
  return s;
}

std::string replacedMid(const std::string& s, const std::string& from, const std::string& to) {
  return replacedOnce(s, from, to, /*nearMiddle=*/true);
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

// 300 frames of varied real-looking values, so that most lines take the reader's mask path (it needs 128 bytes
// after the line start) and the unusual ones below fall back in the middle of a file.
std::string longText() {
  std::string t = "#!OML:ASF small.asf\n:FULLY-SPECIFIED\n:DEGREES\n";
  for (int f = 1; f <= 300; ++f) {
    const std::string a = std::to_string(f % 17) + "." + std::to_string(1000 + f * 37 % 9000);
    t += std::to_string(f) + "\nroot -" + a + " 17.25 2 -0.00" + std::to_string(f) + " 4.5 -" + a + "\n";
    t += "lfemur 10.125 -" + a + " 30\nltibia " + a + "\nlowerback 1 -2." + std::to_string(f) + " 3\n";
  }
  return t;
}

TEST(AmcRead, LongTextWithUnusualLinesMatchesTwoStep) {
  const Skeleton s = smallSkeleton();
  const std::string t = longText();
  expectSameAsTwoStep(t, s, "long, as is");
  expectSameAsTwoStep(replaced(t, "\n", "\r\n"), s, "long CRLF");
  expectSameAsTwoStep(replaced(t, " 17.25 ", "\t17.25\t"), s, "long tabs");
  expectSameAsTwoStep(replaced(t, " 17.25 ", " 17.25,  "), s, "long comma");
  expectSameAsTwoStep(replaced(t, " 4.5 ", "   4.5e0                                                   "), s,
                      "long: root lines longer than 64 bytes, exponent");
  expectSameAsTwoStep(replaced(t, "ltibia", "lTibia"), s, "long upper case");
  expectSameAsTwoStep(replacedMid(replacedMid(t, "lfemur 10", "LFEMUR 10"), "ltibia", " ltibia"), s,
                      "long: two spellings, a leading blank");
  expectSameAsTwoStep(replaced(t, " 30\n", " 30.000000001\n"), s, "long: more than 8 digits");
  expectSameAsTwoStep(replaced(t, " 30\n", " -.5\n"), s, "long: no integer digit");
  expectSameAsTwoStep(replaced(t, "lowerback 1 ", "lowerback 1. "), s, "long: no fraction digit");
  expectSameAsTwoStep(replaced(t, "ltibia ", "ltibia -0.0 #"), s, "long: text after the values");
  expectSameAsTwoStep(replacedMid(t, "ltibia ", "ltibia 1 "), s, "long: one extra value");
  expectSameAsTwoStep(replacedMid(t, " 30\n", "\n"), s, "long: one value missing");
  expectSameAsTwoStep(replacedMid(t, " 30\n", " 3.0.1\n"), s, "long: two dots");
  expectSameAsTwoStep(replacedMid(t, " 30\n", " 3-1\n"), s, "long: minus inside");
  expectSameAsTwoStep(replaced(t, " 17.25 ", " -1.16413e-014 "), s, "long: exponents");
  expectSameAsTwoStep(replaced(t, " 30\n", " 2.5E+1\n"), s, "long: exponent with a plus");
  expectSameAsTwoStep(replaced(t, " 30\n", " 3e1\n"), s, "long: exponent above the fraction digits");
  expectSameAsTwoStep(replacedMid(t, " 30\n", " 3e-1-\n"), s, "long: broken exponent");
  expectSameAsTwoStep(replacedMid(t, " 30\n", " 3e\n"), s, "long: exponent without digits");
  expectSameAsTwoStep(replaced(t, " 30\n", " -12345678\n"), s, "long: 8 digits");
  expectSameAsTwoStep(replaced(t, " 30\n", " -1234.5678\n"), s, "long: 8 digits and a dot");
  expectSameAsTwoStep(replaced(t, " 17.25 ", " -0 "), s, "long: minus zero");
  expectSameAsTwoStep(replaced(t, " 17.25 2 ", "    17.25\t\t2  "), s, "long: runs of blanks and tabs");
  expectSameAsTwoStep(replaced(t, " 30\n", " 30 \r\n"), s, "long: blank and CR at the end");
  expectSameAsTwoStep(replacedMid(t, " 30\n", " 3..0\n"), s, "long: two dots in a row");
  expectSameAsTwoStep(replacedMid(t, " 30\n", " --3\n"), s, "long: two minus signs");
  expectSameAsTwoStep(replacedMid(t, " 30\n", " -\n"), s, "long: a lone minus");
  expectSameAsTwoStep(replacedMid(t, " 30\n", " .\n"), s, "long: a lone dot");
  expectSameAsTwoStep(replacedMid(t, "\nltibia", "\nltibia 1\nltibia"), s, "long: a bone twice");
  expectSameAsTwoStep(replacedMid(t, "ltibia ", "ltibiax "), s, "long: a longer name starting with a bone's");
  expectSameAsTwoStep(replacedMid(t, "ltibia ", "ltibi "), s, "long: a shorter name");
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
  for (const char* rel :
       {"cmu/amc/16_15.amc", "cmu/amc/05_01.amc", "hdm05/amc/grabHighR/HDM_bd_grabHighR_001_120.amc"}) {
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
