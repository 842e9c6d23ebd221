// Which hand-vectorised paths this build has. The CMake option MODEMORPH_SIMD (ON by default) takes them all out
// when OFF, by defining MODEMORPH_SCALAR_ONLY: the SSE2 byte scans of the text readers, the AVX-512 AMC reader, the
// lane loops of the rotation and body batches (each then runs its plain twin, frame by frame). That build is the
// reference the vector paths are tested against, like ozz-animation's SIMD_REF build and ACL's -nosimd leg; every
// test passes on it (scripts/test.sh, the scalar stage).
#pragma once

// SSE2 intrinsics (16-byte scans, two-double lanes): the x86-64 baseline.
#if !defined(MODEMORPH_SCALAR_ONLY) && defined(__SSE2__)
#define MODEMORPH_SIMD_SSE2 1
#endif

// AVX2 and AVX-512 code compiled through target attributes and chosen at run time by a CPU check.
#if !defined(MODEMORPH_SCALAR_ONLY) && defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define MODEMORPH_SIMD_WIDE 1
#endif

namespace mm::detail {

// Whether the batch functions may use the lane loops at all (false: their plain twins only).
#if defined(MODEMORPH_SCALAR_ONLY)
inline constexpr bool kSimd = false;
#else
inline constexpr bool kSimd = true;
#endif

}  // namespace mm::detail
