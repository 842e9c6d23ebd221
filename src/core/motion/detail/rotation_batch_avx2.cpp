// The lane loops of rotation_blocks.h at the width of AVX2 (four doubles): the kernels are compiled for it
// through a target attribute (not a flag for the whole file, so that no inline function of the standard library
// or Eigen gets code this CPU may lack) in their own inline namespace (lanes.h); rotation_batch.cpp calls them only
// on CPUs that have it. No FMA: the same bits as SSE2.
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
#define MODEMORPH_LANES_ISA avx2
#define MODEMORPH_LANES_TARGET __attribute__((target("avx2")))
#define MODEMORPH_LANES_AVX2 1
#endif

#include "core/motion/detail/rotation_blocks.h"

namespace mm::detail {

#if defined(MODEMORPH_LANES_AVX2)
bool avx2Blocks(WideBlocks& out) {
  out.euler = &eulerBlocks<Lanes4>;
  out.displacements = &displacementBlocks<Lanes4>;
  out.apply = &applyBlocks<Lanes4>;
  out.candidates = &candidateBlocks<Lanes4>;
  out.across = &chooseAcross<Lanes4>;
  return true;
}
#else
bool avx2Blocks(WideBlocks&) { return false; }
#endif

}  // namespace mm::detail
