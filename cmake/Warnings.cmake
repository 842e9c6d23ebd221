# Warnings and sanitizers for every modemorph target, applied through one interface target.
add_library(modemorph_flags INTERFACE)
target_compile_options(modemorph_flags INTERFACE -Wall -Wextra -Wpedantic)
# No fused multiply-adds formed by the compiler: the lane kernels compiled for AVX-512 (which has FMA) must give
# the bits of the SSE2 baseline (src/core/lanes.h).
target_compile_options(modemorph_flags INTERFACE -ffp-contract=off)
if(MODEMORPH_WERROR)
  target_compile_options(modemorph_flags INTERFACE -Werror)
endif()
if(MODEMORPH_SANITIZE)
  target_compile_options(modemorph_flags INTERFACE -fsanitize=address,undefined -fno-omit-frame-pointer
                                                   -fno-sanitize-recover=undefined)
  target_link_options(modemorph_flags INTERFACE -fsanitize=address,undefined)
endif()
if(MODEMORPH_TSAN)
  target_compile_options(modemorph_flags INTERFACE -fsanitize=thread -fno-omit-frame-pointer)
  target_link_options(modemorph_flags INTERFACE -fsanitize=thread)
endif()
