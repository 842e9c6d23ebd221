// The one-pass AMC reader's usual bone lines (amc_one_pass.h): a line's values from byte masks of the whole line
// (decimal_lines.h), with AVX-512 where the CPU has it; a frame's rows from the value words at its end.
#include <bit>
#include <cstdint>

#include "core/amc_one_pass.h"
#include "core/decimal_lines.h"
#include "core/exponent_line.h"
#include "core/fast_decimal.h"

namespace mm::detail {

#define MODEMORPH_USUAL_LINES usualLinesBaseline
#define MODEMORPH_USUAL_LINES_TARGET
#define MODEMORPH_USUAL_LINES_AVX512 0
#include "core/amc_usual_lines.h"  // included twice, see there
#undef MODEMORPH_USUAL_LINES
#undef MODEMORPH_USUAL_LINES_TARGET
#undef MODEMORPH_USUAL_LINES_AVX512

#if defined(MODEMORPH_AVX512_MASKS)
#define MODEMORPH_USUAL_LINES usualLinesAvx512
#define MODEMORPH_USUAL_LINES_TARGET MODEMORPH_AVX512_TARGET
#define MODEMORPH_USUAL_LINES_AVX512 1
#include "core/amc_usual_lines.h"
#undef MODEMORPH_USUAL_LINES
#undef MODEMORPH_USUAL_LINES_TARGET
#undef MODEMORPH_USUAL_LINES_AVX512
#endif

void OnePassAmc::usualLines() {
#if defined(MODEMORPH_AVX512_MASKS)
  if (avx512_) return usualLinesAvx512();
#endif
  usualLinesBaseline();
}

// The values of a usual line with exponents (exponentLine), out of the loop of usualLines.
[[gnu::noinline]] bool OnePassAmc::exponentValues(std::uint64_t values, const LineMasks& masks, size_t count,
                                                  size_t first) {
  double v[32];
  if (!exponentLine(p_, values, masks, count, v)) return false;
  for (size_t k = 0; k < count; ++k) put(first + k, v[k]);
  return true;
}


// The values of a usual line that boundedLine did not take, one by one (shortDecimal, else boundedDecimal):
// whether there were `count` of them, all taken.
[[gnu::noinline]] bool OnePassAmc::valuesOneByOne(std::uint64_t values, std::uint64_t dots, size_t count,
                                                  size_t first) {
  std::uint64_t starts = values & ~(values << 1), ends = values & ~(values >> 1);
  bool ok = true;
  for (size_t k = 0; k < count; ++k) {
    if (starts == 0) return false;  // fewer tokens than values
    const int s = __builtin_ctzll(starts), e = __builtin_ctzll(ends) + 1;  // ends has as many bits as starts
    starts &= starts - 1;
    ends &= ends - 1;
    double v = 0.0;
    // shortDecimal first: these lines are mostly those with exponents (boundedDecimal takes 8-digit integers).
    if (shortDecimal(p_ + s, v) != p_ + e) ok &= boundedDecimal(p_ + s, e - s, dots >> s, v);
    put(first + k, v);
  }
  return ok && starts == 0;  // starts != 0: more tokens than values
}


// The row of the frame just read: each value that boundedLine took from its value word, times its
// scale (many at a time: digitRow), then those the other paths took, times theirs.
void OnePassAmc::finishRow() {
  const size_t n = static_cast<size_t>(dofs_);
#if defined(MODEMORPH_AVX512_MASKS)
  if (avx512_)
    digitRowAvx512(words_.data(), scale_.data(), row_, n);
  else
#endif
    digitRow(words_.data(), scale_.data(), row_, n);
  for (const Taken& t : taken_) row_[t.dof] = t.value * scale_[t.dof];
  taken_.clear();
}
}  // namespace mm::detail
