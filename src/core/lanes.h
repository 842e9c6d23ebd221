// Two doubles as one value (one SSE2 register) (GCC/Clang vector extension), for kernels written once as templates over T = double
// or T = Lanes: every lane does exactly the IEEE operations the scalar instance does, in the same order, so a
// batch over frames gives the same bits as a loop of the scalar function. No FMA is ever formed (the project
// builds without -mfma and with ISO C++, where GCC does not contract). Internal to the core (mm::detail).
#pragma once

#include <bit>
#include <cmath>
#include <cstdint>
#include <cstring>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

namespace mm::detail {

using Lanes = double __attribute__((vector_size(16)));
using LaneMask = decltype(Lanes{} < Lanes{});  // 64-bit integer lanes: all bits set (true) or none
inline constexpr int kLaneCount = 2;

inline Lanes splat(double x) { return Lanes{x, x}; }
inline double splat(double x, double) { return x; }

// `m ? a : b` per lane.
inline Lanes select(LaneMask m, Lanes a, Lanes b) {
  return reinterpret_cast<Lanes>((reinterpret_cast<LaneMask>(a) & m) | (reinterpret_cast<LaneMask>(b) & ~m));
}
inline double select(bool m, double a, double b) { return m ? a : b; }

inline bool all(LaneMask m) {
#if defined(__SSE2__)
  return _mm_movemask_pd(reinterpret_cast<__m128d>(m)) == 3;
#else
  return (m[0] & m[1]) != 0;
#endif
}
inline bool all(bool m) { return m; }

// x with its sign bit flipped where m holds (exactly -x there, -0.0 for 0.0).
inline Lanes negateWhere(LaneMask m, Lanes x) {
  constexpr auto kSign = static_cast<std::int64_t>(std::uint64_t{1} << 63);
  return reinterpret_cast<Lanes>(reinterpret_cast<LaneMask>(x) ^ (m & kSign));
}
inline double negateWhere(bool m, double x) { return m ? -x : x; }

// x with the sign bits of `bits` (only bit 63 of each lane may be set) flipped.
inline Lanes flipSigns(Lanes x, LaneMask bits) {
  return reinterpret_cast<Lanes>(reinterpret_cast<LaneMask>(x) ^ bits);
}
inline double flipSigns(double x, bool negate) { return negate ? -x : x; }

// The sign bits of x (for flipSigns).
inline LaneMask signBits(Lanes x) {
  return reinterpret_cast<LaneMask>(x) & static_cast<std::int64_t>(std::uint64_t{1} << 63);
}
inline bool signBits(double x) { return std::signbit(x); }

inline Lanes sqrt(Lanes x) {
#if defined(__SSE2__)
  return _mm_sqrt_pd(x);
#else
  return Lanes{std::sqrt(x[0]), std::sqrt(x[1])};
#endif
}
inline double sqrt(double x) { return std::sqrt(x); }

// Round to the nearest integer, ties to even (= std::nearbyint in the default rounding mode), for |x| < 2^51,
// and that integer's two lowest bits (two's complement).
inline constexpr double kRoundMagic = 6755399441055744.0;  // 1.5 * 2^52
inline Lanes roundNearest(Lanes x, LaneMask& low2) {
  const Lanes t = x + kRoundMagic;
  low2 = reinterpret_cast<LaneMask>(t) & 3;
  return t - kRoundMagic;
}
inline double roundNearest(double x, long long& low2) {
  const double k = std::nearbyint(x);  // the same integer
  low2 = static_cast<long long>(k) & 3;
  return k;
}

// Loads and stores of two consecutive doubles, or of two doubles `stride` apart.
inline Lanes load(const double* p) {
  Lanes v;
  std::memcpy(&v, p, sizeof v);
  return v;
}
inline void store(double* p, Lanes v) { std::memcpy(p, &v, sizeof v); }
inline Lanes gather(const double* p, std::ptrdiff_t stride) { return Lanes{p[0], p[stride]}; }

}  // namespace mm::detail
