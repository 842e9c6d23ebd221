// The AMC reader's whole-line decimal paths: byte-class masks of a line (SSE2, and AVX-512BW behind a CPU check),
// all value tokens of a line at once into value words (boundedLine), and a frame's value words into doubles many at a
// time (digitRow); lines with exponents: exponent_line.h. Bit for bit what std::from_chars gives. Internal to the
// core readers (namespace mm::detail).
#pragma once

#include <bit>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "core/io/text/fast_decimal.h"
#include "core/simd/config.h"

#if defined(MODEMORPH_SIMD_SSE2)
#include <emmintrin.h>
#endif
#if defined(MODEMORPH_SIMD_WIDE)
#include <immintrin.h>  // declares every intrinsic, each with its own target
#define MODEMORPH_AVX512_MASKS 1
// The target of code that may use the AVX-512 functions here (called only where __builtin_cpu_supports says so).
#define MODEMORPH_AVX512_TARGET __attribute__((target("avx512f,avx512bw,bmi,bmi2,popcnt")))
#endif

namespace mm::detail {

// Byte classes of a line as bit masks, bit i for p[i] (lineMasks).
struct LineMasks {
  std::uint64_t blank = 0;    // blanks, tabs and carriage returns
  std::uint64_t newline = 0;  // '\n'
  std::uint64_t dot = 0;      // '.'
  std::uint64_t minus = 0;    // '-'
  std::uint64_t numeric = 0;  // digits, '.' and '-'
};

// The plain twin of lineMasks32: the same masks a byte at a time (the scalar build's, MODEMORPH_SIMD=OFF).
inline void lineMasks32Plain(const char* p, int shift, LineMasks& m) {
  for (int k = 0; k < 32; ++k) {
    const char c = p[k];
    const std::uint64_t bit = std::uint64_t{1} << (shift + k);
    if (c == ' ' || c == '\t' || c == '\r') m.blank |= bit;
    if (c == '\n') m.newline |= bit;
    if (c == '.') m.dot |= bit;
    if (c == '-') m.minus |= bit;
    if ((c >= '0' && c <= '9') || c == '.' || c == '-') m.numeric |= bit;
  }
}

// The masks of 32 bytes from p (all readable), OR-ed in shifted by `shift` (0 or 32), by SSE2 compares (or the
// plain twin without SSE2). Always true. Token bounds found this way do not depend on the values being parsed, so
// the parses of one line overlap.
[[gnu::always_inline]] inline bool lineMasks32(const char* p, int shift, LineMasks& m) {
#if defined(MODEMORPH_SIMD_SSE2)
  const __m128i space = _mm_set1_epi8(' '), tab = _mm_set1_epi8('\t'), cr = _mm_set1_epi8('\r');
  const __m128i lf = _mm_set1_epi8('\n'), period = _mm_set1_epi8('.'), dash = _mm_set1_epi8('-');
  const __m128i zero = _mm_set1_epi8('0'), nine = _mm_set1_epi8(9);
  const auto bits = [](__m128i x) { return static_cast<std::uint64_t>(static_cast<unsigned>(_mm_movemask_epi8(x))); };
  for (int i = 0; i < 2; ++i) {
    const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 16 * i));
    const __m128i b =
        _mm_or_si128(_mm_cmpeq_epi8(x, space), _mm_or_si128(_mm_cmpeq_epi8(x, tab), _mm_cmpeq_epi8(x, cr)));
    const __m128i d = _mm_sub_epi8(x, zero);  // digits: 0..9 as unsigned bytes
    const __m128i digit = _mm_cmpeq_epi8(_mm_min_epu8(d, nine), d);
    const __m128i dots = _mm_cmpeq_epi8(x, period), minus = _mm_cmpeq_epi8(x, dash);
    const int at = shift + 16 * i;
    m.blank |= bits(b) << at;
    m.newline |= bits(_mm_cmpeq_epi8(x, lf)) << at;
    m.dot |= bits(dots) << at;
    m.minus |= bits(minus) << at;
    m.numeric |= bits(_mm_or_si128(digit, _mm_or_si128(dots, minus))) << at;
  }
  return true;
#else
  lineMasks32Plain(p, shift, m);
  return true;
#endif
}

// The masks up to the first '\n', for a line of at most 64 bytes (the 64 bytes from p readable): those of the
// first 32 bytes, and of the next 32 only when the line goes on (bits after the '\n' may be missing). False when
// there is no '\n' in the 64 bytes.
[[gnu::always_inline]] inline bool lineMasks(const char* p, LineMasks& m) {
  m = {};
  if (!lineMasks32(p, 0, m)) return false;
  if (m.newline == 0) lineMasks32(p + 32, 32, m);
  return m.newline != 0;
}

#if defined(MODEMORPH_AVX512_MASKS)
// lineMasks for CPUs with AVX-512BW: the 64 bytes from p at once, each class one compare into a mask register (all
// 64 bits exact). Only for functions compiled for MODEMORPH_AVX512_TARGET, on CPUs that have it.
MODEMORPH_AVX512_TARGET inline bool lineMasksAvx512(const char* p, LineMasks& m) {
  const __m512i x = _mm512_loadu_si512(p);
  m.blank = _mm512_cmpeq_epi8_mask(x, _mm512_set1_epi8(' ')) | _mm512_cmpeq_epi8_mask(x, _mm512_set1_epi8('\t')) |
            _mm512_cmpeq_epi8_mask(x, _mm512_set1_epi8('\r'));
  m.newline = _mm512_cmpeq_epi8_mask(x, _mm512_set1_epi8('\n'));
  m.dot = _mm512_cmpeq_epi8_mask(x, _mm512_set1_epi8('.'));
  m.minus = _mm512_cmpeq_epi8_mask(x, _mm512_set1_epi8('-'));
  const std::uint64_t digit = _mm512_cmple_epu8_mask(_mm512_sub_epi8(x, _mm512_set1_epi8('0')), _mm512_set1_epi8(9));
  m.numeric = digit | m.dot | m.minus;
  return m.newline != 0;
}
#endif

// A value word: a decimal of at most 8 digits as boundedLine gives it. Its 8 bytes hold the digits in their low
// nibbles, the most significant first (byte 0, the lowest byte on a little-endian machine), leading zero bytes
// for fewer digits; the high nibble of byte 7 holds the number of digits after the dot (0 to 8), bit 52 the sign.
inline constexpr std::uint64_t kDigitNibbles = 0x0F0F0F0F0F0F0F0Fu;
inline constexpr int kFractionShift = 60, kSignShift = 52;

// The digits of a value word as an integer (below 10^8).
inline std::uint64_t digitWordValue(std::uint64_t w) {
  w &= kDigitNibbles;
  w = (w * 10) + (w >> 8);
  return (((w & 0x000000FF000000FFu) * (100 + (1000000ULL << 32))) +
          (((w >> 16) & 0x000000FF000000FFu) * (1 + (10000ULL << 32)))) >>
         32;
}
// The divisor of a value word: 10^fraction digits, negative for a negative value (dividing by -10^k gives exactly
// -(m / 10^k), IEEE rounding being symmetric, and -0.0 for m = 0).
inline double wordDivisor(std::uint64_t w) {
  const double p = kPow10[w >> kFractionShift];
  return ((w >> kSignShift) & 1) != 0 ? -p : p;
}
// The value: one IEEE division of an integer below 2^53 by an exact power of ten (Clinger), so from_chars' double.
inline double wordValue(std::uint64_t w) {
  return static_cast<double>(static_cast<std::int64_t>(digitWordValue(w))) / wordDivisor(w);
}

// All values of one line at once: `values` has a bit for each byte of the value tokens of the line starting at p
// (the masks from lineMasks, the line shorter than 64 bytes, the 8 bytes before p and 64 from p readable; the
// line's name, at least one byte, and a blank before the values). When there are exactly `count` tokens, each
// [-]digits[.digits] with 1 to 8 digits (as boundedDecimal takes them), writes token k's value word to words[k]
// (wordValue(words[k]) is bit for bit from_chars' double) and returns true. Otherwise returns false, `words`
// possibly half written (the caller parses the line again). The form is checked for the whole line from the masks
// (no per-value digit test); the digits' values and the divisions are left to the caller (many at a time, packed:
// digitRow).
[[gnu::always_inline]] inline bool boundedLine(const char* p, std::uint64_t values, const LineMasks& masks,
                                               size_t count, std::uint64_t* words) {
  if constexpr (std::endian::native != std::endian::little) return false;
  if ((values & ~masks.numeric) != 0) return false;  // only digits, dots and minus signs
  std::uint64_t starts = values & ~(values << 1), ends = values & ~(values >> 1);
  if ((masks.minus & values & ~starts) != 0) return false;  // a minus only at a token's start
  const std::uint64_t stops = masks.dot | ~values;          // where a run of digits ends
  // At most one dot per token: adding a token's start bit to its bytes other than dots carries up to its first
  // dot (or its end), so the dots that sum hits are the first ones (tokens are apart, the carries do not meet).
  const std::uint64_t dots = masks.dot & values;
  if ((((values & ~dots) + starts) & dots) != dots) return false;
  unsigned badDigits = 0;
  static constexpr std::uint64_t kHighBytes[16] = {0,
                                                   0xFF00000000000000,
                                                   0xFFFF000000000000,
                                                   0xFFFFFF0000000000,
                                                   0xFFFFFFFF00000000,
                                                   0xFFFFFFFFFF000000,
                                                   0xFFFFFFFFFFFF0000,
                                                   0xFFFFFFFFFFFFFF00,
                                                   ~std::uint64_t{0},
                                                   ~std::uint64_t{0},
                                                   ~std::uint64_t{0},
                                                   ~std::uint64_t{0},
                                                   ~std::uint64_t{0},
                                                   ~std::uint64_t{0},
                                                   ~std::uint64_t{0},
                                                   ~std::uint64_t{0}};  // the high i bytes set (i < 16)
  for (size_t k = 0; k < count; ++k) {
    if (starts == 0) return false;  // fewer tokens than values (ends has as many bits as starts)
    const int s = __builtin_ctzll(starts), e = __builtin_ctzll(ends) + 1;
    starts &= starts - 1;
    ends &= ends - 1;
    const int negative = static_cast<int>((masks.minus >> s) & 1);
    const int t = s + negative, len = e - t;
    const int d = __builtin_ctzll(stops >> t);  // digits before the dot (len when there is none; bit e is a stop)
    const int hasDot = d < len;
    const int n = len - hasDot, f = n - d;      // digits in all, after the dot
    badDigits |= static_cast<unsigned>(n - 1);  // 8 or more when n is not 1 to 8
    // The 8 bytes that end the token (a) and the 8 before its last byte (b): the f fraction digits are the top f
    // bytes of a, the d integer digits the next d bytes of b (the dot dropped), so the n digits are at the top.
    std::uint64_t a, b;
    std::memcpy(&a, p + e - 8, 8);
    std::memcpy(&b, p + e - 9, 8);
    const std::uint64_t fraction = kHighBytes[f & 15] | (hasDot - std::uint64_t{1});  // all of a without a dot
    words[k] = ((((a & fraction) | (b & ~fraction)) ^ 0x3030303030303030u) & kHighBytes[n & 15]) |
               (static_cast<std::uint64_t>(f & 15) << kFractionShift) |
               (static_cast<std::uint64_t>(negative) << kSignShift);
  }
  return badDigits < 8 && starts == 0;  // no token left over
}

// out[i] = wordValue(words[i]) * scale[i] for i < n: an exact integer, one IEEE division and one multiplication,
// the same bits however many lanes do it. The digits go to integers in SIMD (pairs of digits, then fours, then
// eights), and to doubles exactly (the value is below 2^52: its bits under 2^52's exponent, minus 2^52).
inline void digitRow(const std::uint64_t* words, const double* scale, double* out, size_t n) {
  size_t i = 0;
#if defined(MODEMORPH_SIMD_SSE2)
  const __m128i nibbles = _mm_set1_epi64x(static_cast<long long>(kDigitNibbles)), lowBytes = _mm_set1_epi16(0x00FF);
  const __m128i ten = _mm_set1_epi16(10), hundredOne = _mm_set1_epi32(0x00010064);
  const __m128i tenThousand = _mm_set1_epi64x(10000), exponent = _mm_set1_epi64x(0x4330000000000000);
  const __m128d two52 = _mm_set1_pd(4503599627370496.0);
  for (; i + 2 <= n; i += 2) {
    const __m128i x = _mm_and_si128(_mm_loadu_si128(reinterpret_cast<const __m128i*>(words + i)), nibbles);
    const __m128i pairs = _mm_add_epi16(_mm_mullo_epi16(_mm_and_si128(x, lowBytes), ten), _mm_srli_epi16(x, 8));
    const __m128i fours = _mm_madd_epi16(pairs, hundredOne);
    const __m128i eights = _mm_add_epi64(_mm_mul_epu32(fours, tenThousand), _mm_srli_epi64(fours, 32));
    const __m128d m = _mm_sub_pd(_mm_castsi128_pd(_mm_or_si128(eights, exponent)), two52);
    const __m128d divisor = _mm_set_pd(wordDivisor(words[i + 1]), wordDivisor(words[i]));
    _mm_storeu_pd(out + i, _mm_mul_pd(_mm_div_pd(m, divisor), _mm_loadu_pd(scale + i)));
  }
#endif
  for (; i < n; ++i) out[i] = wordValue(words[i]) * scale[i];
}

#if defined(MODEMORPH_AVX512_MASKS)
// digitRow eight at a time (AVX-512), the same bits; the divisors by a permute from a table of powers of ten.
MODEMORPH_AVX512_TARGET inline void digitRowAvx512(const std::uint64_t* words, const double* scale, double* out,
                                                   size_t n) {
  const __m512i nibbles = _mm512_set1_epi64(static_cast<long long>(kDigitNibbles));
  const __m512i lowBytes = _mm512_set1_epi16(0x00FF), ten = _mm512_set1_epi16(10);
  const __m512i hundredOne = _mm512_set1_epi32(0x00010064), tenThousand = _mm512_set1_epi64(10000);
  const __m512i exponent = _mm512_set1_epi64(0x4330000000000000);
  const __m512i signBit = _mm512_set1_epi64(static_cast<long long>(std::uint64_t{1} << kSignShift));
  const __m512d two52 = _mm512_set1_pd(4503599627370496.0);
  const __m512d powLow = _mm512_loadu_pd(kPow10), powHigh = _mm512_loadu_pd(kPow10 + 8);
  for (size_t i = 0; i < n; i += 8) {
    const __mmask8 k = n - i >= 8 ? __mmask8(0xFF) : static_cast<__mmask8>((1u << (n - i)) - 1);
    const __m512i w = _mm512_maskz_loadu_epi64(k, words + i);  // zero words past n: divisor 1, no NaN
    // (the zero-masked forms: GCC 12's plain _mm512_mul_epu32 and _mm512_srli_epi64 trip -Wmaybe-uninitialized)
    const __m512i fraction = _mm512_maskz_srli_epi64(0xFF, w, kFractionShift);
    const __m512i sign = _mm512_maskz_slli_epi64(0xFF, _mm512_and_si512(w, signBit), 63 - kSignShift);
    const __m512d divisor = _mm512_castsi512_pd(
        _mm512_xor_si512(_mm512_castpd_si512(_mm512_permutex2var_pd(powLow, fraction, powHigh)), sign));
    const __m512i x = _mm512_and_si512(w, nibbles);
    const __m512i pairs =
        _mm512_add_epi16(_mm512_mullo_epi16(_mm512_and_si512(x, lowBytes), ten), _mm512_srli_epi16(x, 8));
    const __m512i fours = _mm512_madd_epi16(pairs, hundredOne);
    const __m512i eights =
        _mm512_add_epi64(_mm512_maskz_mul_epu32(0xFF, fours, tenThousand), _mm512_maskz_srli_epi64(0xFF, fours, 32));
    const __m512d m = _mm512_sub_pd(_mm512_castsi512_pd(_mm512_or_si512(eights, exponent)), two52);
    _mm512_mask_storeu_pd(out + i, k, _mm512_mul_pd(_mm512_div_pd(m, divisor), _mm512_maskz_loadu_pd(k, scale + i)));
  }
}
#endif

}  // namespace mm::detail
