// The lane loops of body_lanes.h at the width of AVX-512 (eight doubles), compiled for it through a target attribute
// in their own inline namespace (simd/lanes.h), as motion/detail/rotation_batch_avx512.cpp does for the rotation
// kernels; body_batch.cpp calls them only on CPUs that have it. No FMA: the same bits as SSE2.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define MODEMORPH_LANES_ISA avx512
#define MODEMORPH_LANES_TARGET __attribute__((target("avx512f")))
#define MODEMORPH_LANES_AVX512 1
#endif

#include "core/physics/detail/body_lanes.h"

namespace mm::detail {

#if defined(MODEMORPH_LANES_AVX512)
bool avx512Body(WideBody& out) {
  out.body = &bodyBlocks<Lanes8>;
  out.omega = &omegaBlocks<Lanes8>;
  out.convolve = &convolveBlocks<Lanes8>;
  out.momentum = &momentumBlocks<Lanes8>;
  return true;
}
#else
bool avx512Body(WideBody&) { return false; }
#endif

}  // namespace mm::detail
