// The lane loops of rotation_blocks.h at the width of AVX-512 (eight doubles): the kernels are
// compiled for it through a target attribute (not a flag for the whole file, so that no inline function of the
// standard library or Eigen gets code this CPU may lack) in their own inline namespace (lanes.h);
// rotation_batch.cpp calls them only on CPUs that have it. No FMA: the same bits as SSE2.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define MODEMORPH_LANES_ISA avx512
#define MODEMORPH_LANES_TARGET __attribute__((target("avx512f")))
#define MODEMORPH_LANES_AVX512 1
#endif

#include "core/motion/detail/rotation_blocks.h"

namespace mm::detail {

#if defined(MODEMORPH_LANES_AVX512)
bool avx512Blocks(WideBlocks& out) {
  out.euler = &eulerBlocks<Lanes8>;
  out.displacements = &displacementBlocks<Lanes8>;
  out.apply = &applyBlocks<Lanes8>;
  out.candidates = &candidateBlocks<Lanes8>;
  out.across = &chooseAcross<Lanes8>;
  return true;
}
#else
bool avx512Blocks(WideBlocks&) { return false; }
#endif

}  // namespace mm::detail
