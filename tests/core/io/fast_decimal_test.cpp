// shortDecimal and boundedDecimal (the AMC reader's no-end-check decimal paths) against std::from_chars: bit for
// bit, on fixed edge cases, on random short decimals, and on every numeric token of every AMC file of the data root.
#include "core/io/text/fast_decimal.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <charconv>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <random>
#include <string>

#include "core/base/file_io.h"
#include "core/io/clip_io.h"
#include "support/test_data.h"

namespace mm {
namespace {

std::uint64_t bits(double v) { return std::bit_cast<std::uint64_t>(v); }

// A value a fast path took for `token`: from_chars must read the whole token and give the same double.
void expectFromChars(std::string_view token, double got) {
  double expected = 0.0;
  auto [p, ec] = std::from_chars(token.data(), token.data() + token.size(), expected);
  EXPECT_TRUE(ec == std::errc() && p == token.data() + token.size()) << token;
  EXPECT_EQ(bits(got), bits(expected)) << token;
}

// Checks `token` (followed by padding, as in a file) and returns whether shortDecimal took it.
bool sameAsFromChars(std::string_view token) {
  std::string padded(token);
  padded += ' ';
  padded.resize(padded.size() + 40, '\0');
  double got = 0.0;
  const char* stop = detail::shortDecimal(padded.data(), got);
  if (!stop || stop != padded.data() + token.size()) return false;  // not taken (or stopped inside the token)
  expectFromChars(token, got);
  return true;
}

// The '.' mask of the 64 bytes from p, bytewise (what lineMasks gives, for boundedDecimal).
std::uint64_t dotsOf(const char* p) {
  std::uint64_t m = 0;
  for (int i = 0; i < 64; ++i) m |= static_cast<std::uint64_t>(p[i] == '.') << i;
  return m;
}

// Checks `token` (padded as in a file) with boundedDecimal; returns whether it was taken.
bool boundedSameAsFromChars(std::string_view token) {
  std::string padded(token);
  padded += '\n';
  padded.resize(padded.size() + 80, '\0');
  double got = 0.0;
  if (!detail::boundedDecimal(padded.data(), static_cast<int>(token.size()), dotsOf(padded.data()), got)) return false;
  expectFromChars(token, got);
  return true;
}

TEST(FastDecimal, BoundedEdgeCasesEqualFromChars) {
  for (const char* t : {"0", "-0", "-0.0", "1.", ".5", "-.5", "5", "12345678", "-12345678", "1234.5678", "0.0000001",
                        ".00000001", "-36.306", "59.1761", "248.435", "-0.0490239", "00000000"})
    EXPECT_TRUE(boundedSameAsFromChars(t)) << t;
  // Not taken: more than 8 digits, exponents, signs other than a leading '-', two dots, no digit, other bytes.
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
                        "1,5",
                        "0x10",
                        "nan",
                        "inf",
                        "1\xb0"
                        "2",
                        "12:5",
                        "9/8"})
    EXPECT_FALSE(boundedSameAsFromChars(t)) << t;
}

TEST(FastDecimal, RandomBoundedDecimalsEqualFromChars) {
  std::mt19937_64 rng(23);
  const std::string alphabet = "0123456789.-e+ x";
  int taken = 0;
  for (int i = 0; i < 200000; ++i) {
    std::string t;
    const int len = 1 + static_cast<int>(rng() % 11);
    if (rng() % 4 == 0) {  // mostly well-formed: [-]digits.digits
      if (rng() % 2) t += '-';
      const int n = 1 + static_cast<int>(rng() % 8), d = static_cast<int>(rng() % (n + 1));
      for (int k = 0; k < n; ++k) {
        if (k == d) t += '.';
        t += static_cast<char>('0' + rng() % 10);
      }
    } else {
      for (int k = 0; k < len; ++k) t += alphabet[rng() % alphabet.size()];
      if (t.find(' ') != std::string::npos) continue;  // a blank would end the token
    }
    taken += boundedSameAsFromChars(t);
  }
  EXPECT_GT(taken, 40000);
}

TEST(FastDecimal, EdgeCasesEqualFromChars) {
  for (const char* t : {"0", "-0", "-0.0", "1.", ".5", "-.5", "1e22", "1e-22", "7.62852e-016", "-1.27222e-014", "1E+3",
                        "9999999.9999999", "1234567.7654321", "0.0000001", "-36.306", "59.1761"})
    EXPECT_TRUE(sameAsFromChars(t)) << t;
  // Not taken: the general path decides.
  for (const char* t : {"", "-", ".", "+1", "12345678.5", "1.12345678", "1e23", "1e-23", "1e1000", "nan", "inf", "1.5x",
                        "0x10", "--1", "1e", "1e+"}) {
    std::string padded = std::string(t) + " ";
    padded.resize(padded.size() + 40, '\0');
    double v = 0.0;
    const char* stop = detail::shortDecimal(padded.data(), v);
    EXPECT_TRUE(stop == nullptr || stop != padded.data() + std::strlen(t)) << t;
  }
}

TEST(FastDecimal, RandomShortDecimalsEqualFromChars) {
  std::mt19937_64 rng(11);
  int taken = 0;
  for (int i = 0; i < 200000; ++i) {
    std::string t;
    if (rng() & 1) t += '-';
    const int n1 = static_cast<int>(rng() % 8), n2 = static_cast<int>(rng() % 8);
    for (int k = 0; k < n1; ++k) t += static_cast<char>('0' + rng() % 10);
    if (n2 > 0 || (rng() & 1)) t += '.';
    for (int k = 0; k < n2; ++k) t += static_cast<char>('0' + rng() % 10);
    if (rng() % 4 == 0) {
      t += 'e';
      t += std::to_string(static_cast<int>(rng() % 45) - 22);
    }
    taken += sameAsFromChars(t);
  }
  EXPECT_GT(taken, 150000);
}

// Every token of every AMC file that shortDecimal or boundedDecimal takes gives exactly from_chars' double.
TEST(FastDecimal, EveryAmcValueEqualsFromChars) {
  MM_REQUIRE_DATA();
  size_t files = 0, taken = 0, takenBounded = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator(test::dataRoot())) {
    if (!e.is_regular_file() || lowerExtension(e.path()) != ".amc") continue;
    Result<std::string> text = readFile(e.path());
    ASSERT_TRUE(text.ok()) << e.path();
    ++files;
    std::string& s = *text;
    const size_t size = s.size();
    s.resize(size + 128, '\0');
    const char* p = s.data();
    const char* end = p + size;
    size_t failures = 0;
    while (p < end) {
      while (p < end && (*p == ' ' || *p == '\r' || *p == '\n' || *p == '\t')) ++p;
      const char* q = p;
      while (q < end && !(*q == ' ' || *q == '\r' || *q == '\n' || *q == '\t')) ++q;
      if (q == p) break;
      double bounded = 0.0;
      if (q - p < 64 && detail::boundedDecimal(p, static_cast<int>(q - p), dotsOf(p), bounded)) {
        ++takenBounded;
        double expected = 0.0;
        auto [r, ec] = std::from_chars(p, q, expected);
        if (ec != std::errc() || r != q || bits(bounded) != bits(expected)) {
          if (++failures < 5) ADD_FAILURE() << e.path() << ": bounded '" << std::string(p, q) << "'";
        }
      }
      double got = 0.0;
      const char* stop = detail::shortDecimal(p, got);
      if (stop == q) {
        ++taken;
        double expected = 0.0;
        auto [r, ec] = std::from_chars(p, q, expected);
        if (ec != std::errc() || r != q || bits(got) != bits(expected)) {
          if (++failures < 5) ADD_FAILURE() << e.path() << ": '" << std::string(p, q) << "'";
        }
      }
      p = q;
    }
  }
  EXPECT_GT(files, 300u);
  EXPECT_GT(taken, 7000000u);
  EXPECT_GT(takenBounded, 6000000u);  // most real values have at most 8 digits
}

}  // namespace
}  // namespace mm
