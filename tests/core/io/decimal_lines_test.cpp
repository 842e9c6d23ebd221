// The whole-line decimal paths of decimal_lines.h: lineMasks (and its AVX-512 form) against a bytewise
// classification; boundedLine against boundedDecimal and std::from_chars on fixed and random lines (spacing, counts,
// the limits); exponentLine likewise; digitRow (and its AVX-512 form) against one value at a time. Bit for bit.
#include "core/io/text/decimal_lines.h"
#include "core/io/text/exponent_line.h"

#include <gtest/gtest.h>

#include <bit>
#include <charconv>
#include <cstdint>
#include <random>
#include <string>
#include <vector>

#include "core/io/text/fast_decimal.h"

namespace mm {
namespace {

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

TEST(DecimalLines, LineMasksClassifyEveryByte) {
  std::mt19937_64 rng(5);
  const std::string alphabet = " \t\r\n.-0123456789abc,/:\x80\xff";
  for (int i = 0; i < 2000; ++i) {
    std::string line(64, ' ');
    for (char& c : line) c = alphabet[rng() % alphabet.size()];
    detail::LineMasks m;
    const bool found = detail::lineMasks(line.data(), m);
#if defined(MODEMORPH_AVX512_MASKS)
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw")) {
      detail::LineMasks wide;
      ASSERT_EQ(detail::lineMasksAvx512(line.data(), wide), found);
      const std::uint64_t upTo = found ? (std::uint64_t{2} << std::countr_zero(m.newline)) - 1 : 0;
      EXPECT_EQ(wide.blank & upTo, m.blank & upTo);
      EXPECT_EQ(wide.newline & upTo, m.newline & upTo);
      EXPECT_EQ(wide.dot & upTo, m.dot & upTo);
      EXPECT_EQ(wide.minus & upTo, m.minus & upTo);
      EXPECT_EQ(wide.numeric & upTo, m.numeric & upTo);
    }
#endif
    const size_t nl = line.find('\n');
    ASSERT_EQ(found, nl != std::string::npos);
    if (!found) continue;
    // Bits are exact up to and including the first newline (the masks of later bytes may be missing).
    for (size_t k = 0; k <= nl; ++k) {
      const char c = line[k];
      EXPECT_EQ((m.blank >> k) & 1, static_cast<std::uint64_t>(c == ' ' || c == '\t' || c == '\r')) << k;
      EXPECT_EQ((m.newline >> k) & 1, static_cast<std::uint64_t>(c == '\n')) << k;
      EXPECT_EQ((m.dot >> k) & 1, static_cast<std::uint64_t>(c == '.')) << k;
      EXPECT_EQ((m.minus >> k) & 1, static_cast<std::uint64_t>(c == '-')) << k;
      EXPECT_EQ((m.numeric >> k) & 1, static_cast<std::uint64_t>(detail::isDigit(c) || c == '.' || c == '-')) << k;
    }
  }
}

// The SSE2 masks (where this build has them) and their plain twins agree on every byte.
TEST(DecimalLines, MaskPlainTwinsEqualTheVectorCode) {
  std::mt19937_64 rng(11);
  const std::string alphabet = " \t\r\n.-+eE0123456789abc,/:\x80\xff";
  for (int i = 0; i < 2000; ++i) {
    std::string bytes(64, ' ');
    for (char& c : bytes) c = alphabet[rng() % alphabet.size()];
    for (int shift : {0, 32}) {
      detail::LineMasks vec, plain;
      ASSERT_TRUE(detail::lineMasks32(bytes.data(), shift, vec));
      detail::lineMasks32Plain(bytes.data(), shift, plain);
      EXPECT_EQ(vec.blank, plain.blank);
      EXPECT_EQ(vec.newline, plain.newline);
      EXPECT_EQ(vec.dot, plain.dot);
      EXPECT_EQ(vec.minus, plain.minus);
      EXPECT_EQ(vec.numeric, plain.numeric);
    }
    std::uint64_t e = 0, plus = 0, e2 = 0, plus2 = 0;
    ASSERT_TRUE(detail::exponentMasks(bytes.data(), e, plus));
    detail::exponentMasksPlain(bytes.data(), e2, plus2);
    EXPECT_EQ(e, e2);
    EXPECT_EQ(plus, plus2);
  }
}

// A line as the AMC reader gives it to boundedLine: `name`, then `tokens`, each after `gaps[k]`, then `end`, in a
// buffer after the end of a previous line (boundedLine reads up to 8 bytes before the line).
struct BoundedLineCase {
  static constexpr size_t kBefore = 8;
  std::string text;  // the previous line's end, then the line
  const char* line() const { return text.data() + kBefore; }
  std::uint64_t values = 0;
  detail::LineMasks masks;
  bool fits = false;  // the line (with its '\n') fits in 64 bytes
};

BoundedLineCase boundedLineCase(const std::vector<std::string>& tokens, const std::vector<std::string>& gaps,
                                const std::string& end, const std::string& name) {
  BoundedLineCase c;
  c.text = name;
  for (size_t k = 0; k < tokens.size(); ++k) {
    c.text += gaps[k];
    c.text += tokens[k];
  }
  c.text += end;
  c.text += '\n';
  const size_t length = c.text.size() - 1;
  c.fits = c.text.size() <= 64;
  c.text.resize(c.text.size() + 144, '\0');
  c.text = "-9.5 1.\n" + c.text;
  if (!c.fits || !detail::lineMasks(c.line(), c.masks)) return c;
  const std::uint64_t line = (std::uint64_t{1} << length) - 1;
  c.values = ~c.masks.blank & ~c.masks.newline & line & ~((std::uint64_t{1} << name.size()) - 1);  // after the name
  return c;
}

// boundedLine takes a line exactly when it has `count` tokens and boundedDecimal takes each, and then gives each
// value as a quotient that is from_chars' double, bit for bit.
void checkBoundedLine(const std::vector<std::string>& tokens, const std::vector<std::string>& gaps,
                      const std::string& end, size_t count, int& taken, const std::string& name = "lhumerus") {
  const BoundedLineCase c = boundedLineCase(tokens, gaps, end, name);
  if (!c.fits) return;
  std::uint64_t words[40] = {};
  const bool got = detail::boundedLine(c.line(), c.values, c.masks, count, words);
  bool expected = tokens.size() == count && end.find_first_not_of(" \t\r") == std::string::npos;
  for (const std::string& t : tokens) {
    std::string padded = t + '\n';
    padded.resize(padded.size() + 80, '\0');
    double v = 0.0;
    std::uint64_t dots = 0;
    for (size_t i = 0; i < t.size(); ++i) dots |= static_cast<std::uint64_t>(t[i] == '.') << i;
    expected &= !t.empty() && detail::boundedDecimal(padded.data(), static_cast<int>(t.size()), dots, v);
  }
  ASSERT_EQ(got, expected) << c.line() << " count " << count;
  if (!got) return;
  ++taken;
  for (size_t k = 0; k < count; ++k) {
    double v = 0.0;
    auto [q, ec] = std::from_chars(tokens[k].data(), tokens[k].data() + tokens[k].size(), v);
    ASSERT_TRUE(ec == std::errc() && q == tokens[k].data() + tokens[k].size()) << tokens[k];
    EXPECT_EQ(bits(detail::wordValue(words[k])), bits(v)) << tokens[k] << " in " << c.line();
  }
}

TEST(DecimalLines, BoundedLineEdgeCasesEqualFromChars) {
  int taken = 0;
  const std::vector<std::string> one = {" "}, two = {" ", " "}, three = {" ", " ", " "};
  for (const char* t : {"0", "-0", "-0.0", "1.", ".5", "-.5", "5", "12345678", "-12345678", "1234.5678", "0.0000001",
                        ".00000001", "-36.306", "59.1761", "00000000", "-9999999.9", "99999999"}) {
    checkBoundedLine({t}, one, "", 1, taken, "a");
    checkBoundedLine({"1", t}, two, "\r", 2, taken);
    checkBoundedLine({t, "-2.5", t}, three, " \t", 3, taken);
  }
  EXPECT_EQ(taken, 51);
  for (const char* t : {"-",
                        ".",
                        "-.",
                        "+1",
                        "123456789",
                        "1.23456789",
                        "-0.00478198",
                        "1e5",
                        "3.97569e-015",
                        "1.2.3",
                        "1..2",
                        "--1",
                        "1-2",
                        "-1-",
                        "1,5",
                        "0x10",
                        "nan",
                        "inf",
                        "1\xb0"
                        "2",
                        "12:5",
                        "9/8",
                        "5\v",
                        "1(2"}) {
    checkBoundedLine({t}, one, "", 1, taken);
    checkBoundedLine({"1", t}, two, "", 2, taken);
    checkBoundedLine({t, "1", "2"}, three, "", 3, taken);
  }
  EXPECT_EQ(taken, 51);
  // Token counts other than `count`, text after the values, no values.
  checkBoundedLine({"1", "2"}, two, "", 1, taken);
  checkBoundedLine({"1", "2"}, two, "", 3, taken);
  checkBoundedLine({"1"}, one, "", 2, taken);
  checkBoundedLine({}, {}, "", 1, taken);
  checkBoundedLine({"1", "2"}, two, " #", 2, taken);
  checkBoundedLine({}, {}, "", 0, taken);
  EXPECT_EQ(taken, 52);
}

TEST(DecimalLines, RandomBoundedLinesEqualFromChars) {
  std::mt19937_64 rng(31);
  const std::string alphabet = "0123456789.-e+x";
  const std::vector<std::string> gapChoices = {" ", " ", " ", "  ", "\t", " \t ", "\r ", "   "};
  int taken = 0;
  for (int i = 0; i < 40000; ++i) {
    const size_t n = rng() % 8;
    std::vector<std::string> tokens, gaps;
    for (size_t k = 0; k < n; ++k) {
      std::string t;
      if (rng() % 16 != 0) {  // mostly well-formed: [-]digits[.digits], 1 to 9 digits
        if (rng() % 2) t += '-';
        const int digits = 1 + static_cast<int>(rng() % 9), d = static_cast<int>(rng() % (digits + 2));
        for (int q = 0; q < digits; ++q) {
          if (q == d) t += '.';
          t += static_cast<char>('0' + rng() % 10);
        }
        if (d == digits) t += '.';
      } else {
        const int len = 1 + static_cast<int>(rng() % 6);
        for (int q = 0; q < len; ++q) t += alphabet[rng() % alphabet.size()];
      }
      tokens.push_back(t);
      gaps.push_back(gapChoices[rng() % gapChoices.size()]);
    }
    const size_t count = rng() % 8 == 0 ? rng() % 8 : n;
    const std::string end = rng() % 4 == 0 ? "\r" : (rng() % 8 == 0 ? " " : "");
    const char* names[] = {"a", "rfoot", "lhumerus", "lowerback"};
    checkBoundedLine(tokens, gaps, end, count, taken, names[rng() % 4]);
  }
  EXPECT_GT(taken, 10000);
}

// exponentLine: what it takes is from_chars' double bit for bit; it takes the usual exponent forms and refuses
// what is not a decimal, or a power of ten it cannot divide by exactly.
bool exponentLineSameAsFromChars(const std::vector<std::string>& tokens, const std::string& end, size_t count) {
  std::vector<std::string> gaps(tokens.size(), " ");
  const BoundedLineCase c = boundedLineCase(tokens, gaps, end, "rclavicle");
  if (!c.fits) return false;
  double out[40];
  if (!detail::exponentLine(c.line(), c.values, c.masks, count, out)) return false;
  EXPECT_EQ(tokens.size(), count) << c.line();
  for (size_t k = 0; k < count && k < tokens.size(); ++k) {
    double v = 0.0;
    auto [q, ec] = std::from_chars(tokens[k].data(), tokens[k].data() + tokens[k].size(), v);
    EXPECT_TRUE(ec == std::errc() && q == tokens[k].data() + tokens[k].size()) << tokens[k];
    EXPECT_EQ(bits(out[k]), bits(v)) << tokens[k] << " in " << c.line();
  }
  return true;
}

TEST(DecimalLines, ExponentLinesEqualFromChars) {
  for (const char* t :
       {"-1.16413e-014", "2.38542e-014", "7.62852E-016", "1.5e-3", "-0.0e-5", "12345678e-14", "1.2345678e-9", "5e0",
        "5e+0", "1.5e1", "0.000001e-016", "3", "-2.5", "9.9e-13", ".5e-2", "5.e-2", "-0", "1e-022", "-12345678.e-14"})
    EXPECT_TRUE(exponentLineSameAsFromChars({"1", t, t}, "\r", 3)) << t;
  for (const char* t : {"1e5",
                        "1.5e2",
                        "1e-23",
                        "1e",
                        "1e-",
                        "1e+",
                        "1e-0001",
                        "1.2.3e-5",
                        "--1e-5",
                        "1-e5",
                        "+1e-5",
                        "123456789e-20",
                        "1e-5x",
                        "e-5",
                        ".e-5",
                        "-e-5",
                        "1e-5e-5",
                        "1E-5.0",
                        "nan",
                        "1e--5",
                        "1e+-5",
                        "1e5-",
                        "-",
                        ".",
                        "1.2.3",
                        "1\xb0"
                        "2",
                        "1e-1.5",
                        "1,5e-3"})
    EXPECT_FALSE(exponentLineSameAsFromChars({"1", t}, "", 2)) << t;
  EXPECT_FALSE(exponentLineSameAsFromChars({"1e-5", "2e-5"}, "", 1));
  EXPECT_FALSE(exponentLineSameAsFromChars({"1e-5"}, "", 2));
  EXPECT_FALSE(exponentLineSameAsFromChars({"1e-5"}, " #", 1));
  std::mt19937_64 rng(59);
  int taken = 0;
  for (int i = 0; i < 40000; ++i) {
    std::vector<std::string> tokens;
    const size_t n = 1 + rng() % 4;
    for (size_t k = 0; k < n; ++k) {
      std::string t;
      if (rng() % 2) t += '-';
      const int digits = 1 + static_cast<int>(rng() % 9), d = static_cast<int>(rng() % (digits + 1));
      for (int q = 0; q < digits; ++q) {
        if (q == d && rng() % 4 != 0) t += '.';
        t += static_cast<char>('0' + rng() % 10);
      }
      if (rng() % 4 != 0) {
        t += rng() % 2 ? 'e' : 'E';
        const int sign = static_cast<int>(rng() % 3);
        if (sign > 0) t += sign == 1 ? '-' : '+';
        const int ed = 1 + static_cast<int>(rng() % 4);
        for (int q = 0; q < ed; ++q) t += static_cast<char>('0' + rng() % (q == 0 ? 3 : 10));
      }
      if (rng() % 32 == 0) t[rng() % t.size()] = "e-+.x"[rng() % 5];  // now and then a broken one
      tokens.push_back(t);
    }
    taken += exponentLineSameAsFromChars(tokens, rng() % 2 ? "\r" : "", n);
  }
  EXPECT_GT(taken, 3000);
}

// digitRow (and its AVX-512 form where the CPU has it) against one value at a time: random value words (digits
// including the extremes 0 and 99999999, fraction digits 0 to 8, both signs) and scales, every row length up to
// 70 (the tails).
TEST(DecimalLines, DigitRowEqualsOneValueAtATime) {
  std::mt19937_64 rng(41);
  for (int round = 0; round < 300; ++round) {
    const size_t n = static_cast<size_t>(round % 71);
    std::vector<std::uint64_t> words(n);
    std::vector<double> scale(n), expected(n), got(n, -1.0);
    for (size_t i = 0; i < n; ++i) {
      std::uint64_t w = 0;
      const int choice = static_cast<int>(rng() % 8);
      const int count = 1 + static_cast<int>(rng() % 8);  // digits, at the top
      for (int b = 8 - count; b < 8; ++b) {
        const std::uint64_t digit = choice == 0 ? 0 : (choice == 1 ? 9 : rng() % 10);
        w |= digit << (8 * b);
      }
      w |= (rng() % 9) << detail::kFractionShift;
      w |= (rng() % 2) << detail::kSignShift;
      words[i] = w;
      scale[i] = rng() % 2 ? 0.017453292519943295 : 0.056444 * static_cast<double>(rng() % 100);
      expected[i] = detail::wordValue(w) * scale[i];
    }
    detail::digitRow(words.data(), scale.data(), got.data(), n);
    for (size_t i = 0; i < n; ++i) ASSERT_EQ(bits(got[i]), bits(expected[i])) << i << " of " << n;
#if defined(MODEMORPH_AVX512_MASKS)
    if (__builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw")) {
      std::vector<double> wide(n + 1, -1.0);
      detail::digitRowAvx512(words.data(), scale.data(), wide.data(), n);
      for (size_t i = 0; i < n; ++i) ASSERT_EQ(bits(wide[i]), bits(expected[i])) << i << " of " << n;
      EXPECT_EQ(wide[n], -1.0);  // nothing written past the row
    }
#endif
  }
  EXPECT_EQ(detail::digitWordValue(0x0908070605040302u), 23456789u);  // byte 0 the most significant digit
  EXPECT_EQ(detail::digitWordValue(0x0909090909090909u), 99999999u);
  EXPECT_EQ(detail::digitWordValue(0x0500000000000000u), 5u);
  EXPECT_EQ(detail::wordValue(0x1500000000000000u | (std::uint64_t{1} << detail::kSignShift)), -0.5);
  EXPECT_EQ(bits(detail::wordValue(std::uint64_t{1} << detail::kSignShift)), bits(-0.0));
}

}  // namespace
}  // namespace mm
