#include "core/io/text/text_scan.h"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <random>

namespace mm {
namespace {

TEST(TextScan, LinesTokensAndColumns) {
  TextScanner s("a, b(c)\r\n\n  dd\te\nlast", "f.txt");
  std::string_view t;
  ASSERT_TRUE(s.nextLine());
  ASSERT_TRUE(s.nextToken(t));
  EXPECT_EQ(t, "a");
  EXPECT_EQ(s.tokenColumn(), 1);
  ASSERT_TRUE(s.nextToken(t));
  EXPECT_EQ(t, "b");
  EXPECT_EQ(s.tokenColumn(), 4);
  ASSERT_TRUE(s.nextToken(t));
  EXPECT_EQ(t, "c");
  EXPECT_FALSE(s.nextToken(t));
  ASSERT_TRUE(s.nextLine());
  EXPECT_TRUE(s.atLineEnd());
  ASSERT_TRUE(s.nextLine());
  EXPECT_EQ(s.lineNumber(), 3);
  ASSERT_TRUE(s.nextToken(t));
  EXPECT_EQ(t, "dd");
  EXPECT_EQ(s.tokenColumn(), 3);
  ASSERT_TRUE(s.nextLine());
  EXPECT_EQ(s.line(), "last");
  EXPECT_FALSE(s.nextLine());
}

TEST(TextScan, Latin1BytesBelongToTokens) {
  TextScanner s("F\xfcr Bonn", "f");
  std::string_view t;
  s.nextLine();
  ASSERT_TRUE(s.nextToken(t));
  EXPECT_EQ(t, "F\xfcr");
  EXPECT_EQ(printable(t), "F\\xfcr");
}

// The fast decimal path must give exactly the double from_chars gives.
TEST(TextScan, FastNumbersEqualFromChars) {
  std::mt19937_64 rng(7);
  const char* fixed[] = {"0",
                         "-0",
                         "1.",
                         ".5",
                         "-0.56844",
                         "7.62852e-016",
                         "1e22",
                         "1e23",
                         "123456789012345678",
                         "9007199254740993",
                         "0.1",
                         "3.14159265358979323846",
                         "1E-5",
                         "+2.5",
                         "-1.27222e-014",
                         "0.000000000000000000000001",
                         "1e-400",
                         "4.9e-324"};
  auto check = [](const std::string& text) {
    double expected = 0.0;
    const char* first = text.data() + (text[0] == '+' ? 1 : 0);
    auto [p, ec] = std::from_chars(first, text.data() + text.size(), expected);
    TextScanner s(text, "n");
    s.nextLine();
    double got = 0.0;
    const int r = s.nextDouble(got, "a number");
    if (ec != std::errc() || p != text.data() + text.size() || !std::isfinite(expected)) {
      EXPECT_EQ(r, -1) << text;
      return;
    }
    ASSERT_EQ(r, 1) << text;
    EXPECT_EQ(std::memcmp(&got, &expected, sizeof got), 0) << text << ": " << got << " vs " << expected;
  };
  for (const char* f : fixed) check(f);
  for (int i = 0; i < 200000; ++i) {
    const int intDigits = static_cast<int>(rng() % 8), fracDigits = static_cast<int>(rng() % 12);
    std::string t = rng() % 2 ? "-" : "";
    for (int k = 0; k < intDigits; ++k) t += static_cast<char>('0' + rng() % 10);
    if (fracDigits > 0 || intDigits == 0) t += '.';
    for (int k = 0; k < std::max(fracDigits, intDigits == 0 ? 1 : 0); ++k) t += static_cast<char>('0' + rng() % 10);
    if (rng() % 4 == 0) {
      t += 'e';
      t += std::to_string(static_cast<int>(rng() % 60) - 30);
    }
    check(t);
  }
}

TEST(TextScan, RefusesNonFiniteAndGarbage) {
  for (const char* bad :
       {"nan", "NaN", "inf", "-inf", "infinity", "1e309", "-1e400x", "1.2.3", "0x10", "--1", "+-1", "1e", "e5", "."}) {
    std::string text = "v ";
    text += bad;
    TextScanner s(text, "n.amc");
    s.nextLine();
    std::string_view t;
    s.nextToken(t);
    double v = 0.0;
    EXPECT_EQ(s.nextDouble(v, "a value"), -1) << bad;
    EXPECT_EQ(s.lastError().line, 1);
    EXPECT_EQ(s.lastError().column, 3) << bad;
    EXPECT_NE(s.lastError().what().find("n.amc:1:3:"), std::string::npos) << s.lastError().what();
  }
}

}  // namespace
}  // namespace mm
