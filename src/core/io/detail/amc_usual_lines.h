// The loop of OnePassAmc::usualLines (amc_one_pass.h), included twice by amc_read.cpp, once for the
// x86-64 baseline and once for AVX-512 (a copy compiled for that target, so that lineMasksAvx512 and the rest are
// inlined into it): MODEMORPH_USUAL_LINES names the member function, MODEMORPH_USUAL_LINES_TARGET is its target
// attribute (empty for the baseline) and MODEMORPH_USUAL_LINES_AVX512 (0 or 1) picks the line masks. No include
// guard, on purpose; included alone (the header check) it defines nothing.
//
// Bone lines of the usual form, one after another, until one is not (p_ is then at its start): the predicted
// joint, spelled as before, and its values, each a short decimal, blanks between them, the whole line within 64
// bytes. Token bounds come from byte masks (lineMasks), so the values of a line parse independently of each
// other (no chain through the end of the previous value) and no byte is looked at twice.
#include "core/io/detail/amc_one_pass.h"
#include "core/io/text/decimal_lines.h"

#if defined(MODEMORPH_USUAL_LINES)
namespace mm::detail {

MODEMORPH_USUAL_LINES_TARGET void OnePassAmc::MODEMORPH_USUAL_LINES() {
  // The 64 bytes of the masks, and shortDecimal may read 40 past a token at 64; boundedLine reads 8 bytes before.
  while (end_ - p_ >= 128 && p_ - text_.data() >= 8) {
    const int j = predictedIndex();
    if (j < 0) return;
    const NameKey& key = keys_[static_cast<size_t>(j)];
    LineMasks masks;
    if (key.len == 0 || keys_[static_cast<size_t>(j)].stamp == static_cast<long long>(frames_)) return;
#if MODEMORPH_USUAL_LINES_AVX512
    if (!lineMasksAvx512(p_, masks)) return;
#else
    if (!lineMasks(p_, masks)) return;
#endif
    const int length = std::countr_zero(masks.newline);
    const std::uint64_t token = ~masks.blank & ~masks.newline & ((std::uint64_t{1} << length) - 1);
    if (!startsWithKey(p_, key) || ((token >> key.len) & 1) != 0)  // the name, ending where its spelling ends
      return;
    const size_t count = key.count, first = key.first;
    const std::uint64_t values = token & ~((std::uint64_t{2} << key.len) - 1);
    if (!boundedLine(p_, values, masks, count, words_.data() + first) && !exponentValues(values, masks, count, first) &&
        !valuesOneByOne(values, masks.dot, count, first))
      return;
    keys_[static_cast<size_t>(j)].stamp = static_cast<long long>(frames_);
    previous_ = j;
    if (count > 0) ++seen_;
    p_ += length + 1;
  }
}

}  // namespace mm::detail
#endif
