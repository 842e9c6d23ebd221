// The decimal fast path shared by TextScanner and the one-pass AMC reader: Clinger's exact case with SWAR digit
// runs. Internal to the core readers (namespace mm::detail).
#pragma once

#include <bit>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#include <immintrin.h>  // declares every intrinsic, each with its own target
#define MODEMORPH_AVX512_MASKS 1
// The target of code that may use lineMasksAvx512 (called only where __builtin_cpu_supports says so).
#define MODEMORPH_AVX512_TARGET __attribute__((target("avx512f,avx512bw,bmi,bmi2,popcnt")))
#endif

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
       (((v >> 16) & 0x000000FF000000FFu) * (1 + (10000ULL << 32)))) >> 32;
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

// Byte classes of a line as bit masks, bit i for p[i] (lineMasks).
struct LineMasks {
  std::uint64_t blank = 0;    // blanks, tabs and carriage returns
  std::uint64_t newline = 0;  // '\n'
  std::uint64_t dot = 0;      // '.'
  std::uint64_t minus = 0;    // '-'
  std::uint64_t numeric = 0;  // digits, '.' and '-'
};

// The masks of 32 bytes from p (all readable), OR-ed in shifted by `shift` (0 or 32). False where SSE2 is missing
// (then the callers scan bytewise). Token bounds found this way do not depend on the values being parsed, so the
// parses of one line overlap.
inline bool lineMasks32(const char* p, int shift, LineMasks& m) {
#if defined(__SSE2__)
  const __m128i space = _mm_set1_epi8(' '), tab = _mm_set1_epi8('\t'), cr = _mm_set1_epi8('\r');
  const __m128i lf = _mm_set1_epi8('\n'), period = _mm_set1_epi8('.'), dash = _mm_set1_epi8('-');
  const __m128i zero = _mm_set1_epi8('0'), nine = _mm_set1_epi8(9);
  const auto bits = [](__m128i x) { return static_cast<std::uint64_t>(static_cast<unsigned>(_mm_movemask_epi8(x))); };
  for (int i = 0; i < 2; ++i) {
    const __m128i x = _mm_loadu_si128(reinterpret_cast<const __m128i*>(p + 16 * i));
    const __m128i b = _mm_or_si128(_mm_cmpeq_epi8(x, space), _mm_or_si128(_mm_cmpeq_epi8(x, tab), _mm_cmpeq_epi8(x, cr)));
    const __m128i d = _mm_sub_epi8(x, zero);                      // digits: 0..9 as unsigned bytes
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
  (void)p, (void)shift, (void)m;
  return false;
#endif
}

// The masks up to the first '\n', for a line of at most 64 bytes (the 64 bytes from p readable): those of the
// first 32 bytes, and of the next 32 only when the line goes on (bits after the '\n' may be missing). False when
// there is no '\n' in the 64 bytes or no SSE2.
inline bool lineMasks(const char* p, LineMasks& m) {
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
  const std::uint64_t low = kLowBytes[d];  // d <= n <= 8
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
       (((w >> 16) & 0x000000FF000000FFu) * (1 + (10000ULL << 32)))) >> 32;
  static constexpr double kSign[] = {1.0, -1.0};
  // Division by 1e0 is exact; so is the sign, applied by a multiplication off the division's path (-0.0 kept).
  out = kSign[negative] * (static_cast<double>(static_cast<std::int64_t>(w)) / kPow10[len - d - hasDot]);
  return true;
}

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
          (((w >> 16) & 0x000000FF000000FFu) * (1 + (10000ULL << 32)))) >> 32;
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
inline bool boundedLine(const char* p, std::uint64_t values, const LineMasks& masks, size_t count,
                        std::uint64_t* words) {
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
    const int n = len - hasDot, f = n - d;  // digits in all, after the dot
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
#if defined(__SSE2__)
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
    const __m512i eights = _mm512_add_epi64(_mm512_maskz_mul_epu32(0xFF, fours, tenThousand),
                                            _mm512_maskz_srli_epi64(0xFF, fours, 32));
    const __m512d m = _mm512_sub_pd(_mm512_castsi512_pd(_mm512_or_si512(eights, exponent)), two52);
    _mm512_mask_storeu_pd(out + i, k, _mm512_mul_pd(_mm512_div_pd(m, divisor), _mm512_maskz_loadu_pd(k, scale + i)));
  }
}
#endif

}  // namespace mm::detail
