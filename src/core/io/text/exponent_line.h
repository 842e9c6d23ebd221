// The AMC reader's whole-line path for lines with exponents (see decimal_lines.h for the other lines): all value
// tokens of a line at once, bit for bit what std::from_chars gives. Internal to the core readers (mm::detail).
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "core/io/text/decimal_lines.h"
#include "core/io/text/fast_decimal.h"

namespace mm::detail {

// The plain twin of exponentMasks: the same masks a byte at a time (the scalar build's, MODEMORPH_SIMD=OFF).
inline void exponentMasksPlain(const char* p, std::uint64_t& e, std::uint64_t& plus) {
  e = plus = 0;
  for (int k = 0; k < 64; ++k) {
    if ((p[k] | 0x20) == 'e') e |= std::uint64_t{1} << k;
    if (p[k] == '+') plus |= std::uint64_t{1} << k;
  }
}

// The 'e'/'E' bytes and the '+' bytes of the 64 bytes from p as bit masks (all readable), by SSE2 compares (or the
// plain twin without SSE2). Always true.
inline bool exponentMasks(const char* p, std::uint64_t& e, std::uint64_t& plus) {
#if defined(MODEMORPH_SIMD_SSE2)
  e = plus = 0;
  const auto bits = [](__m128i x) { return static_cast<std::uint64_t>(static_cast<unsigned>(_mm_movemask_epi8(x))); };
  for (int i = 0; i < 4; ++i) {
    const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 16 * i));
    e |= bits(_mm_cmpeq_epi8(_mm_or_si128(x, _mm_set1_epi8(0x20)), _mm_set1_epi8('e'))) << (16 * i);
    plus |= bits(_mm_cmpeq_epi8(x, _mm_set1_epi8('+'))) << (16 * i);
  }
  return true;
#else
  exponentMasksPlain(p, e, plus);
  return true;
#endif
}

// For the lines boundedLine refuses whose tokens have exponents (AMC writers print values near zero so:
// "-1.16413e-014"): when there are exactly `count` tokens (at most 32), each [-]m[(e|E)[+-]x] with m 1 to 8 digits
// and at most one dot, x 1 to 3 digits, and the power of ten of m's last digit 10^-net with net from 0 to 22,
// writes their values to out (one division of an integer below 10^8 by an exact power of ten: from_chars' double,
// Clinger) and returns true; otherwise false. The same masks and readable bytes as boundedLine; the form is
// checked for the whole line from the masks, as there.
inline bool exponentLine(const char* p, std::uint64_t values, const LineMasks& masks, size_t count, double* out) {
  if constexpr (std::endian::native != std::endian::little) return false;
  std::uint64_t expo = 0, plus = 0;
  if (count > 32 || !exponentMasks(p, expo, plus)) return false;
  expo &= values;
  plus &= values;
  if ((values & ~(masks.numeric | expo | plus)) != 0) return false;
  std::uint64_t starts = values & ~(values << 1), ends = values & ~(values >> 1);
  // The carry from each token's start stops at its first 'e' (as the dots in boundedLine): at most one per token,
  // and the bits it passes are the token's mantissa.
  const std::uint64_t notE = values & ~expo, carried = notE + starts;
  if ((carried & expo) != expo) return false;
  const std::uint64_t mantissa = (carried ^ notE) & notE, exponent = values & ~mantissa & ~expo;
  const std::uint64_t afterE = expo << 1, digit = masks.numeric & ~masks.dot & ~masks.minus;
  if ((masks.minus & values & ~(starts | afterE)) != 0 || (plus & ~afterE) != 0) return false;  // signs' places
  if ((exponent & ~digit & ~((masks.minus | plus) & afterE)) != 0) return false;  // exponents: a sign, digits
  const std::uint64_t dots = masks.dot & mantissa;
  if ((((mantissa & ~dots) + (starts & mantissa)) & dots) != dots) return false;  // one dot per mantissa at most
  const std::uint64_t stops = masks.dot | ~mantissa;
  static constexpr std::uint32_t kTopBytes[4] = {0, 0xFF000000u, 0xFFFF0000u, 0xFFFFFF00u};
  bool bad = false;
  for (size_t k = 0; k < count; ++k) {
    if (starts == 0) return false;  // fewer tokens than values
    const int s = std::countr_zero(starts), e = std::countr_zero(ends) + 1;
    starts &= starts - 1;
    ends &= ends - 1;
    const int negative = static_cast<int>((masks.minus >> s) & 1), t = s + negative;
    const int mantissaEnd = t + std::countr_zero(~mantissa >> t), len = mantissaEnd - t;
    const int d = std::countr_zero(stops >> t);  // digits before the dot (len when there is none)
    const int hasDot = d < len, n = len - hasDot, f = n - d;
    int x = 0;
    if (mantissaEnd < e) {  // mantissaEnd is the 'e'
      const int sign = static_cast<int>(((masks.minus | plus) >> (mantissaEnd + 1)) & 1);
      const int digits = e - (mantissaEnd + 1 + sign);
      bad |= digits < 1 || digits > 3;
      std::uint32_t u;
      std::memcpy(&u, p + e - 4, 4);
      u = (u ^ 0x30303030u) & kTopBytes[digits & 3];  // the exponent's digits at the top, the last one highest
      x = static_cast<int>((u >> 24) + ((u >> 16) & 0xFF) * 10 + ((u >> 8) & 0xFF) * 100);
      if (((masks.minus >> (mantissaEnd + 1)) & 1) != 0) x = -x;
    }
    const int net = f - x;
    bad |= n < 1 || n > 8 || net < 0 || net > 22;
    std::uint64_t a, b;  // as in boundedLine, the mantissa ending at mantissaEnd
    std::memcpy(&a, p + mantissaEnd - 8, 8);
    std::memcpy(&b, p + mantissaEnd - 9, 8);
    const std::uint64_t fraction = (hasDot && f > 0 && f <= 8 ? ~std::uint64_t{0} << (8 * (8 - f)) : 0) |
                                   (hasDot - std::uint64_t{1});  // all of a without a dot
    const std::uint64_t top = n >= 8 ? ~std::uint64_t{0} : (n <= 0 ? 0 : ~(~std::uint64_t{0} >> (8 * n)));
    const std::uint64_t word = (((a & fraction) | (b & ~fraction)) ^ 0x3030303030303030u) & top;
    const double power = kPow10[net < 0 || net > 22 ? 0 : net];
    out[k] = static_cast<double>(static_cast<std::int64_t>(digitWordValue(word))) / (negative ? -power : power);
  }
  return !bad && starts == 0;  // no token left over
}

}  // namespace mm::detail
