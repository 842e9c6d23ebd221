// Doubles as one value (GCC/Clang vector extension), for kernels written once as templates over T = double or T =
// a lane vector: every lane does exactly the IEEE operations the scalar instance does, in the same order, so a
// batch over frames gives the same bits as a loop of the scalar function, at any lane width. No FMA is ever
// formed (the project builds without -mfma and with ISO C++, where GCC does not contract). Internal to the core.
#pragma once

#include <bit>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <utility>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif
#if defined(__x86_64__)
#include <immintrin.h>  // declares every intrinsic, each with its own target
#endif

// Each translation unit that includes this compiles it for one instruction set, named by MODEMORPH_LANES_ISA
// (default sse2; rotation_batch_avx2.cpp and _avx512.cpp define avx2 and avx512 and compile these functions for
// those): an inline namespace of that name keeps the copies apart, so that the linker never mixes them.
#ifndef MODEMORPH_LANES_ISA
#define MODEMORPH_LANES_ISA sse2
#endif
// The target attribute of every function here, e.g. __attribute__((target("avx2"))); none for the baseline.
#ifndef MODEMORPH_LANES_TARGET
#define MODEMORPH_LANES_TARGET
#endif

namespace mm::detail {
inline namespace MODEMORPH_LANES_ISA {

// Lanes: two doubles (one SSE2 register), the x86-64 baseline. Lanes4 and Lanes8 (AVX2 and AVX-512 registers) are
// only used by kernels compiled for those (rotation_batch_avx2.cpp, _avx512.cpp), called behind a CPU check.
using Lanes = double __attribute__((vector_size(16)));
using Lanes4 = double __attribute__((vector_size(32)));
using Lanes8 = double __attribute__((vector_size(64)));
using LaneMask = decltype(Lanes{} < Lanes{});  // 64-bit integer lanes: all bits set (true) or none

template <class V>
inline constexpr bool kIsLanes = std::is_same_v<V, Lanes> || std::is_same_v<V, Lanes4> || std::is_same_v<V, Lanes8>;
template <class V>
concept LaneVector = kIsLanes<V>;
template <class V>
using MaskOf = decltype(V{} < V{});
template <class V>
inline constexpr int kLanesOf = static_cast<int>(sizeof(V) / sizeof(double));

inline constexpr auto kSignBit = static_cast<std::int64_t>(std::uint64_t{1} << 63);

// `m ? a : b` per lane.
template <LaneVector V>
MODEMORPH_LANES_TARGET inline V select(MaskOf<V> m, V a, V b) {
  return reinterpret_cast<V>((reinterpret_cast<MaskOf<V>>(a) & m) | (reinterpret_cast<MaskOf<V>>(b) & ~m));
}
MODEMORPH_LANES_TARGET inline double select(bool m, double a, double b) { return m ? a : b; }

// Whether every lane of a comparison mask (each lane all ones or zero) holds: the halves of a wide mask are
// combined by shuffles down to two lanes (not read one lane at a time).
template <class M>
requires(!std::is_same_v<M, bool>) MODEMORPH_LANES_TARGET inline bool all(M m) {
  if constexpr (sizeof(M) == 64) {
    return all(__builtin_shufflevector(m, m, 0, 1, 2, 3) & __builtin_shufflevector(m, m, 4, 5, 6, 7));
  } else if constexpr (sizeof(M) == 32) {
    return all(__builtin_shufflevector(m, m, 0, 1) & __builtin_shufflevector(m, m, 2, 3));
  } else {
    static_assert(sizeof(M) == 16);
#if defined(__SSE2__)
    return _mm_movemask_pd(reinterpret_cast<__m128d>(m)) == 3;
#else
    return m[0] != 0 && m[1] != 0;
#endif
  }
}
MODEMORPH_LANES_TARGET inline bool all(bool m) { return m; }

// x with its sign bit flipped where m holds (exactly -x there, -0.0 for 0.0).
template <LaneVector V>
MODEMORPH_LANES_TARGET inline V negateWhere(MaskOf<V> m, V x) {
  return reinterpret_cast<V>(reinterpret_cast<MaskOf<V>>(x) ^ (m & kSignBit));
}
MODEMORPH_LANES_TARGET inline double negateWhere(bool m, double x) { return m ? -x : x; }

// x with the sign bits of `bits` (only bit 63 of each lane may be set) flipped.
template <LaneVector V>
MODEMORPH_LANES_TARGET inline V flipSigns(V x, MaskOf<V> bits) {
  return reinterpret_cast<V>(reinterpret_cast<MaskOf<V>>(x) ^ bits);
}
MODEMORPH_LANES_TARGET inline double flipSigns(double x, bool negate) { return negate ? -x : x; }

// The sign bits of x (for flipSigns).
template <LaneVector V>
MODEMORPH_LANES_TARGET inline MaskOf<V> signBits(V x) {
  return reinterpret_cast<MaskOf<V>>(x) & kSignBit;
}
MODEMORPH_LANES_TARGET inline bool signBits(double x) { return std::signbit(x); }

MODEMORPH_LANES_TARGET inline Lanes sqrt(Lanes x) {
#if defined(__SSE2__)
  return _mm_sqrt_pd(x);
#else
  return Lanes{std::sqrt(x[0]), std::sqrt(x[1])};
#endif
}
#if defined(MODEMORPH_LANES_AVX2)
MODEMORPH_LANES_TARGET inline Lanes4 sqrt(Lanes4 x) { return _mm256_sqrt_pd(x); }
#endif
#if defined(MODEMORPH_LANES_AVX512)
// As two AVX halves: GCC 12's _mm512_sqrt_pd trips -Wmaybe-uninitialized in its own header. The halves taken and
// joined by shuffles in registers (through memory, the joined load waits for two stores it cannot forward).
MODEMORPH_LANES_TARGET inline Lanes8 sqrt(Lanes8 x) {
  const Lanes4 lo = _mm256_sqrt_pd(__m256d(__builtin_shufflevector(x, x, 0, 1, 2, 3)));
  const Lanes4 hi = _mm256_sqrt_pd(__m256d(__builtin_shufflevector(x, x, 4, 5, 6, 7)));
  return __builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7);
}
#endif
MODEMORPH_LANES_TARGET inline double sqrt(double x) { return std::sqrt(x); }

// Round to the nearest integer, ties to even (= std::nearbyint in the default rounding mode), for |x| < 2^51,
// and that integer's two lowest bits (two's complement).
inline constexpr double kRoundMagic = 6755399441055744.0;  // 1.5 * 2^52
template <LaneVector V>
MODEMORPH_LANES_TARGET inline V roundNearest(V x, MaskOf<V>& low2) {
  const V t = x + kRoundMagic;
  low2 = reinterpret_cast<MaskOf<V>>(t) & 3;
  return t - kRoundMagic;
}
MODEMORPH_LANES_TARGET inline double roundNearest(double x, long long& low2) {
  const double k = std::nearbyint(x);                 // the same integer
  low2 = k == k ? static_cast<long long>(k) & 3 : 0;  // NaN (e.g. fewDofAngles' phi of atan2(0, 0)): no conversion
  return k;
}

// Loads and stores of consecutive doubles, or of doubles `stride` apart or at given indices.
template <LaneVector V>
MODEMORPH_LANES_TARGET inline V load(const double* p) {
  V v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
template <LaneVector V>
MODEMORPH_LANES_TARGET inline void store(double* p, V v) {
  std::memcpy(p, &v, sizeof v);
}
// (Built as one initializer, which compilers turn into a tree of independent loads and shuffles; a loop of lane
// stores would make a chain of inserts, each waiting for the one before.)
template <LaneVector V, std::size_t... I>
MODEMORPH_LANES_TARGET inline V gatherStrided(const double* p, std::ptrdiff_t stride, std::index_sequence<I...>) {
  return V{p[static_cast<std::ptrdiff_t>(I) * stride]...};
}
template <LaneVector V>
MODEMORPH_LANES_TARGET inline V gather(const double* p, std::ptrdiff_t stride) {
  return gatherStrided<V>(p, stride, std::make_index_sequence<kLanesOf<V>>{});
}

template <LaneVector V, std::size_t... I>
MODEMORPH_LANES_TARGET inline V gatherIndexed(const double* p, const int* index, std::index_sequence<I...>) {
  return V{p[index[I]]...};
}
template <LaneVector V>
MODEMORPH_LANES_TARGET inline V gather(const double* p, const int* index) {
  return gatherIndexed<V>(p, index, std::make_index_sequence<kLanesOf<V>>{});
}

// The same for V = double too (one frame), for kernels written once over both.
template <class V>
inline constexpr int kWidth = kIsLanes<V> ? kLanesOf<V> : 1;

template <class V>
MODEMORPH_LANES_TARGET inline V loadAt(const double* p) {
  if constexpr (kIsLanes<V>) return load<V>(p);
  else return *p;
}
template <class V>
MODEMORPH_LANES_TARGET inline void storeAt(double* p, V v) {
  if constexpr (kIsLanes<V>) store<V>(p, v);
  else *p = v;
}
template <class V>
MODEMORPH_LANES_TARGET inline V gatherAt(const double* p, std::ptrdiff_t stride) {
  if constexpr (kIsLanes<V>) return gather<V>(p, stride);
  else return *p;
}

}  // namespace MODEMORPH_LANES_ISA
}  // namespace mm::detail
