// readAmc: AMC text -> Motion in one pass (see amc.h and amc_one_pass.h), else the two-step path: the reader's
// frame loop, the text outside the usual bone lines (headers, frame numbers, unusual bone lines), then the usual
// bone lines (their loop in amc_usual_lines.h) and the rows.
#include <algorithm>
#include <bit>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <optional>

#include "core/io/amc.h"
#include "core/io/detail/amc_one_pass.h"
#include "core/io/text/decimal_lines.h"
#include "core/io/text/exponent_line.h"
#include "core/io/text/fast_decimal.h"
#include "core/io/text/text_scan.h"

#if defined(__linux__)
#include <sys/mman.h>
#endif

namespace mm {
namespace detail {

std::optional<RowMatrix> OnePassAmc::run() {
  dofs_ = sk_.dofCount();
  if (dofs_ <= 0) return std::nullopt;
  const size_t joints = sk_.joints.size();
  spelling_.assign(joints, {});
  keys_.assign(joints, {});
  for (size_t j = 0; j < joints; ++j) {
    keys_[j].count = sk_.joints[j].channels.size();
    keys_[j].first = static_cast<size_t>(sk_.joints[j].firstDof);
  }
  for (const Joint& j : sk_.joints) dofJoints_ += j.channels.empty() ? 0 : 1;
  // Real AMC values take 9 bytes or more, so this is usually enough; otherwise the rows grow by half.
  capacity_ = std::min<size_t>(text_.size() / (static_cast<size_t>(dofs_) * 8) + 16, maxFrames_ + 1);
  values_.resize(static_cast<Eigen::Index>(capacity_), dofs_);
  adviseHugePages(values_.data(), values_.size() * sizeof(double));
  while (p_ != end_) {
    while (p_ != end_ && isSep(*p_)) ++p_;
    if (p_ == end_) break;
    const char c = *p_;
    if (c == '\n') {
      ++p_;
    } else if (c == '#') {
      skipLine();
    } else if (c == ':') {
      if (frames_ > 0 || !header()) return std::nullopt;
    } else if (c >= '0' && c <= '9') {
      if (!frameNumber()) return std::nullopt;
    } else if (frames_ == 0) {
      return std::nullopt;
    } else if (const char* before = p_; (usualLines(), p_ == before) && !boneLine()) {
      return std::nullopt;
    }
  }
  if (frames_ == 0 || seen_ != dofJoints_) return std::nullopt;
  finishRow();
  values_.conservativeResize(static_cast<Eigen::Index>(frames_), dofs_);
  return std::move(values_);
}

// The rows are written once, front to back: for a large clip, ask for transparent huge pages, so that filling
// them takes one page fault per 2 MB instead of one per 4 KB. Only whole 2 MB pages inside the block are
// advised; where the kernel does not have them it is a no-op.
void OnePassAmc::adviseHugePages(void* data, size_t bytes) {
#if defined(__linux__) && defined(MADV_HUGEPAGE)
  constexpr std::uintptr_t kHuge = std::uintptr_t{2} << 20;
  const std::uintptr_t begin = (reinterpret_cast<std::uintptr_t>(data) + kHuge - 1) & ~(kHuge - 1);
  const std::uintptr_t end = (reinterpret_cast<std::uintptr_t>(data) + bytes) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
#else
  (void)data, (void)bytes;
#endif
}
void OnePassAmc::skipLine() {
  const void* nl = std::memchr(p_, '\n', static_cast<size_t>(end_ - p_));
  p_ = nl ? static_cast<const char*>(nl) + 1 : end_;
}
const char* OnePassAmc::tokenEnd(const char* q) const {
  while (!endsToken(q, end_)) ++q;
  return q;
}
bool OnePassAmc::lineEnds() {
  while (p_ != end_ && isSep(*p_)) ++p_;
  if (p_ == end_) return true;
  if (*p_ != '\n') return false;
  ++p_;
  return true;
}

bool OnePassAmc::header() {
  const char* e = tokenEnd(p_);
  const std::string_view tok(p_, static_cast<size_t>(e - p_));
  if (lowerEquals(tok, ":degrees")) degrees_ = true;
  else if (lowerEquals(tok, ":radians")) degrees_ = false;
  skipLine();
  return true;
}

bool OnePassAmc::frameNumber() {
  long long n = 0;
  int digits = 0;
  for (; p_ != end_ && detail::isDigit(*p_); ++p_, ++digits)
    if (digits < 12) n = n * 10 + (*p_ - '0');
  if (digits > 10 || n > 2147483647 || !endsToken(p_, end_) || !lineEnds()) return false;
  if (frames_ == 0) {
    first_ = n;
    const double angle = degrees_.value_or(sk_.sourceAnglesInDegrees) ? std::numbers::pi / 180.0 : 1.0;
    scale_.assign(static_cast<size_t>(dofs_), 1.0);
    words_.assign(static_cast<size_t>(dofs_), 0);
    taken_.reserve(static_cast<size_t>(dofs_));
    for (const Joint& j : sk_.joints)
      for (size_t k = 0; k < j.channels.size(); ++k)
        scale_[static_cast<size_t>(j.firstDof) + k] = isRotation(j.channels[k]) ? angle : sk_.lengthToMetres;
  } else if (seen_ != dofJoints_ || n != first_ + static_cast<long long>(frames_)) {
    return false;
  } else {
    finishRow();
  }
  if (frames_ >= maxFrames_) return false;
  if (frames_ == capacity_) {
    capacity_ = std::min<size_t>(capacity_ + capacity_ / 2 + 16, maxFrames_ + 1);
    values_.conservativeResize(static_cast<Eigen::Index>(capacity_), dofs_);
  }
  row_ = values_.data() + frames_ * static_cast<size_t>(dofs_);
  ++frames_;
  seen_ = 0;
  previous_ = -1;
  return true;
}

int OnePassAmc::joint(std::string_view name) {
  const int predicted = predictedIndex();
  if (predicted >= 0 && spelling_[static_cast<size_t>(predicted)] == name) return predicted;
  for (size_t j = 0; j < spelling_.size(); ++j)
    if (spelling_[j] == name) return static_cast<int>(j);
  const int j = sk_.findJoint(name);
  if (j >= 0 && spelling_[static_cast<size_t>(j)].empty()) setSpelling(j, name);
  return j;
}

void OnePassAmc::setSpelling(int j, std::string_view name) {
  spelling_[static_cast<size_t>(j)] = name;
  NameKey& k = keys_[static_cast<size_t>(j)];
  k.word[0] = k.word[1] = k.mask[0] = k.mask[1] = 0;
  k.len = 0;
  if (name.size() > 16 || std::endian::native != std::endian::little) return;
  char bytes[16] = {};
  std::memcpy(bytes, name.data(), name.size());
  for (size_t w = 0; w < 2; ++w) {
    const size_t n = std::min<size_t>(8, name.size() > 8 * w ? name.size() - 8 * w : 0);
    k.mask[w] = n == 8 ? ~std::uint64_t{0} : (std::uint64_t{1} << (8 * n)) - 1;
    k.word[w] = load8(bytes + 8 * w) & k.mask[w];
  }
  k.len = name.size();
}

// The joint that usually comes next, spelled as before and ending its token at p_: its index, else -1.
int OnePassAmc::predictedJoint(const char*& e) const {
  const int predicted = predictedIndex();
  if (predicted < 0) return -1;
  const NameKey& k = keys_[static_cast<size_t>(predicted)];
  if (k.len > 0 && end_ - p_ >= 32) {  // 16 bytes of name and its end are readable
    if (!startsWithKey(p_, k) || !endsToken(p_ + k.len, end_)) return -1;
    e = p_ + k.len;
    return predicted;
  }
  const std::string_view s = spelling_[static_cast<size_t>(predicted)];
  if (s.empty() || static_cast<size_t>(end_ - p_) < s.size() || std::memcmp(p_, s.data(), s.size()) != 0 ||
      !endsToken(p_ + s.size(), end_))
    return -1;
  e = p_ + s.size();
  return predicted;
}

bool OnePassAmc::boneLine() {
  const char* e = nullptr;
  int j = predictedJoint(e);
  if (j < 0) {
    e = tokenEnd(p_);
    j = joint(std::string_view(p_, static_cast<size_t>(e - p_)));
  }
  p_ = e;
  if (j < 0 || keys_[static_cast<size_t>(j)].stamp == static_cast<long long>(frames_)) return false;
  keys_[static_cast<size_t>(j)].stamp = static_cast<long long>(frames_);
  if (previous_ < 0) frameStart_ = j;
  else keys_[static_cast<size_t>(previous_)].successor = j;
  previous_ = j;
  const Joint& joint = sk_.joints[static_cast<size_t>(j)];
  const size_t count = joint.channels.size();
  if (count > 0) ++seen_;
  const size_t first = static_cast<size_t>(joint.firstDof);
  size_t k = 0;
  // The usual case: one blank, then a short decimal (shortDecimal), with 32 readable bytes (no end checks).
  for (double v; k < count && end_ - p_ >= 32; ++k) {
    const char* s = detail::shortDecimal(p_ + (*p_ == ' '), v);
    if (!s || !(*s == '\n' || isSep(*s))) break;
    p_ = s;
    put(first + k, v);
  }
  for (; k < count; ++k) {
    while (p_ != end_ && isSep(*p_)) ++p_;
    if (p_ == end_ || *p_ == '\n') return false;
    double v;
    bool exact = false;
    const char* stop = detail::scanDecimal(p_, end_, v, exact);
    if (!exact || !endsToken(stop, end_)) {
      stop = tokenEnd(std::max(stop, p_ + 1));
      if (!parseFiniteDouble(p_, stop, v)) return false;
    }
    p_ = stop;
    put(first + k, v);
  }
  return lineEnds();
}

// The usual bone lines: a line's values from byte masks of the whole line (decimal_lines.h), with AVX-512 where
// the CPU has it; a frame's row from the value words at its end.

}  // namespace detail
}  // namespace mm

#define MODEMORPH_USUAL_LINES usualLinesBaseline
#define MODEMORPH_USUAL_LINES_TARGET
#define MODEMORPH_USUAL_LINES_AVX512 0
#include "core/io/detail/amc_usual_lines.h"  // included twice, see there
#undef MODEMORPH_USUAL_LINES
#undef MODEMORPH_USUAL_LINES_TARGET
#undef MODEMORPH_USUAL_LINES_AVX512

#if defined(MODEMORPH_AVX512_MASKS)
#define MODEMORPH_USUAL_LINES usualLinesAvx512
#define MODEMORPH_USUAL_LINES_TARGET MODEMORPH_AVX512_TARGET
#define MODEMORPH_USUAL_LINES_AVX512 1
#include "core/io/detail/amc_usual_lines.h"
#undef MODEMORPH_USUAL_LINES
#undef MODEMORPH_USUAL_LINES_TARGET
#undef MODEMORPH_USUAL_LINES_AVX512
#endif

namespace mm {
namespace detail {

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
    if (starts == 0) return false;                                         // fewer tokens than values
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
  if (avx512_) digitRowAvx512(words_.data(), scale_.data(), row_, n);
  else
#endif
    digitRow(words_.data(), scale_.data(), row_, n);
  for (const Taken& t : taken_) row_[t.dof] = t.value * scale_[t.dof];
  taken_.clear();
}
}  // namespace detail

Result<Motion> readAmc(std::string_view text, std::string file, const Skeleton& skeleton, double fps, std::string name,
                       int maxFrames, AmcReadCode code) {
  if (fps > 0.0 && fps <= 1e6) {
    if (std::optional<RowMatrix> values = detail::OnePassAmc(text, skeleton, maxFrames, code).run()) {
      Motion m;
      m.values = std::move(*values);
      m.fps = fps;
      m.name = std::move(name);
      return m;
    }
  }
  Result<RawAmc> raw = parseAmc(text, std::move(file), maxFrames);
  if (!raw) return raw.error();
  return buildMotion(*raw, skeleton, fps, std::move(name));
}

}  // namespace mm
