// The decimal fast path shared by TextScanner and the one-pass AMC reader: Clinger's exact case with SWAR digit
// runs. Internal to the core readers (namespace mm::detail).
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

namespace mm::detail {

inline constexpr double kPow10[] = {1e0,  1e1,  1e2,  1e3,  1e4,  1e5,  1e6,  1e7,  1e8,  1e9,  1e10, 1e11,
                                    1e12, 1e13, 1e14, 1e15, 1e16, 1e17, 1e18, 1e19, 1e20, 1e21, 1e22};

inline bool isDigit(char c) { return static_cast<unsigned>(c - '0') < 10u; }

// Clinger's fast path: a decimal with at most 19 digits, a mantissa below 2^53 and a power of ten within 1e+-22 is
// an exact integer times or over an exact power of ten, so one IEEE operation rounds it correctly (the same double
// as from_chars). Scans from p and returns where it stopped; `exact` is false when the fast path does not apply
// (then from_chars decides).
// Up to 8 leading digits of p[0..8) at once (SWAR, as in fast_float): returns how many there are and their value.
inline int eightDigits(const char* p, std::uint64_t& value) {
  std::uint64_t v;
  std::memcpy(&v, p, 8);
  if constexpr (std::endian::native != std::endian::little) return -1;
  const std::uint64_t nonDigit = ((v & 0xF0F0F0F0F0F0F0F0u) ^ 0x3030303030303030u) |
                                 (((v + 0x0606060606060606u) & 0xF0F0F0F0F0F0F0F0u) ^ 0x3030303030303030u);
  const int n = nonDigit == 0 ? 8 : std::countr_zero(nonDigit) / 8;
  if (n == 0) {
    value = 0;
    return 0;
  }
  v -= 0x3030303030303030u;  // borrows only move towards later (higher) bytes, which are shifted out
  v <<= 8 * (8 - n);         // the n digits at the top, zeros (leading zero digits) below
  v = (v * 10) + (v >> 8);
  v = (((v & 0x000000FF000000FFu) * (100 + (1000000ULL << 32))) +
       (((v >> 16) & 0x000000FF000000FFu) * (1 + (10000ULL << 32)))) >>
      32;
  value = v;
  return n;
}

// Digits from p: 8 at a time while 8 bytes are readable, then one by one. Adds them to m and counts them.
inline const char* digitRun(const char* p, const char* end, std::uint64_t& m, int& count) {
  static constexpr std::uint64_t kScale[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000, 100000000};
  while (end - p >= 8) {
    std::uint64_t v = 0;
    const int n = eightDigits(p, v);
    if (n < 0) break;
    m = m * kScale[n] + v;  // may wrap when count > 19: the caller then falls back to from_chars
    count += n;
    p += n;
    if (n < 8) return p;
  }
  for (; p != end && isDigit(*p); ++p, ++count) m = m * 10 + static_cast<std::uint64_t>(*p - '0');
  return p;
}

inline const char* scanDecimal(const char* p, const char* end, double& out, bool& exact) {
  exact = false;
  bool negative = false;
  if (p != end) {
    negative = *p == '-';
    p += negative;
    if (!negative && *p == '+') ++p;
  }
  std::uint64_t m = 0;
  int digits = 0, exp10 = 0;
  p = digitRun(p, end, m, digits);
  if (p != end && *p == '.') {
    int frac = 0;
    p = digitRun(p + 1, end, m, frac);
    exp10 = -frac;
    digits += frac;
  }
  if (digits == 0) return p;
  if (p != end && (*p == 'e' || *p == 'E')) {
    ++p;
    bool eNegative = false;
    if (p != end && (*p == '-' || *p == '+')) eNegative = *p++ == '-';
    int e = 0;
    const char* e0 = p;
    for (; p != end && isDigit(*p); ++p)
      if (e < 100000) e = e * 10 + (*p - '0');
    if (p == e0) return p;
    exp10 += eNegative ? -e : e;
  }
  if (digits > 19 || m > (std::uint64_t{1} << 53)) return p;  // the mantissa may have wrapped: from_chars
  if (m == 0) {
    out = negative ? -0.0 : 0.0;
  } else {
    if (exp10 < -22 || exp10 > 22) return p;
    double v = static_cast<double>(m);
    v = exp10 < 0 ? v / kPow10[-exp10] : v * kPow10[exp10];
    out = negative ? -v : v;
  }
  exact = true;
  return p;
}

// The common short decimal in one pass without end checks: [-]d{0,7}[.d{0,7}][(e|E)[+-]d{1,3}], at least one
// digit, power of ten within 1e+-22. The caller guarantees 32 readable bytes from p (the scan reads at most 8
// bytes past each digit run). Returns where the token stopped, or nullptr when it is not of that form (then
// scanDecimal / from_chars decide). With at most 14 digits the mantissa is below 2^53, so Clinger's single
// rounded operation gives exactly the double from_chars gives.
inline const char* shortDecimal(const char* p, double& out) {
  static constexpr std::uint64_t kScale[] = {1, 10, 100, 1000, 10000, 100000, 1000000, 10000000};
  const bool negative = *p == '-';
  p += negative;
  std::uint64_t m = 0;
  const int n1 = eightDigits(p, m);
  if (n1 < 0 || n1 == 8) return nullptr;
  p += n1;
  int exp10 = 0;
  if (*p == '.') {
    std::uint64_t frac = 0;
    const int n2 = eightDigits(p + 1, frac);
    if (n2 < 0 || n2 == 8) return nullptr;
    m = m * kScale[n2] + frac;
    p += 1 + n2;
    exp10 = -n2;
    if (n1 + n2 == 0) return nullptr;
  } else if (n1 == 0) {
    return nullptr;
  }
  if ((*p | 0x20) == 'e') {
    ++p;
    const bool eNegative = *p == '-';
    p += eNegative || *p == '+';
    std::uint64_t e = 0;
    const int ne = eightDigits(p, e);
    if (ne <= 0 || ne > 3) return nullptr;
    p += ne;
    exp10 += eNegative ? -static_cast<int>(e) : static_cast<int>(e);
    if (exp10 < -22 || exp10 > 22) return nullptr;
  }
  double v = static_cast<double>(m);
  if (m != 0) v = exp10 < 0 ? v / kPow10[-exp10] : v * kPow10[exp10];
  out = negative ? -v : v;
  return p;
}

// A token of known length `len` (1 to 63 bytes) of the form [-]digits[.digits] with 1 to 8 digits in all (most AMC
// values): its value in `out`, exactly the double from_chars gives (Clinger: the mantissa is below 2^53 and the
// power of ten at most 1e8). `dots` has bit i set where t[i] == '.' (from lineMasks; bits at and above len are
// ignored). 16 bytes from t must be readable. False when the token is of another form (then shortDecimal decides).
// Unlike shortDecimal it needs no scan for the end of each digit run: the int and fraction digits are joined into
// one 8-byte word by dropping the dot, and converted at once.
inline bool boundedDecimal(const char* t, int len, std::uint64_t dots, double& out) {
  if constexpr (std::endian::native != std::endian::little) return false;
  const bool negative = *t == '-';
  t += negative;
  len -= negative;
  const int first = std::countr_zero(dots >> static_cast<int>(negative));  // 64 when there is none
  const bool hasDot = first < len;
  const int d = hasDot ? first : len;  // digits before the dot
  const int n = len - hasDot;          // digits in all (a second dot is among them: not a digit, refused below)
  if (n < 1 || n > 8) return false;
  std::uint64_t a, b;
  std::memcpy(&a, t, 8);
  std::memcpy(&b, t + 1, 8);
  static constexpr std::uint64_t kLowBytes[] = {0,
                                                0xFF,
                                                0xFFFF,
                                                0xFFFFFF,
                                                0xFFFFFFFF,
                                                0xFFFFFFFFFF,
                                                0xFFFFFFFFFFFF,
                                                0xFFFFFFFFFFFFFF,
                                                ~std::uint64_t{0}};  // the low i bytes set
  const std::uint64_t low = kLowBytes[d];                            // d <= n <= 8
  std::uint64_t w = (a & low) | (b & ~low);  // the digits after the dot moved down one byte, over it
  const std::uint64_t keep = kLowBytes[n];
  const std::uint64_t nonDigit = (((w & 0xF0F0F0F0F0F0F0F0u) ^ 0x3030303030303030u) |
                                  (((w + 0x0606060606060606u) & 0xF0F0F0F0F0F0F0F0u) ^ 0x3030303030303030u)) &
                                 keep;
  if (nonDigit != 0) return false;
  w -= 0x3030303030303030u;
  w <<= 8 * (8 - n);
  w = (w * 10) + (w >> 8);
  w = (((w & 0x000000FF000000FFu) * (100 + (1000000ULL << 32))) +
       (((w >> 16) & 0x000000FF000000FFu) * (1 + (10000ULL << 32)))) >>
      32;
  static constexpr double kSign[] = {1.0, -1.0};
  // Division by 1e0 is exact; so is the sign, applied by a multiplication off the division's path (-0.0 kept).
  out = kSign[negative] * (static_cast<double>(static_cast<std::int64_t>(w)) / kPow10[len - d - hasDot]);
  return true;
}

}  // namespace mm::detail
