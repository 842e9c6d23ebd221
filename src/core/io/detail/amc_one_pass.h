// The one-pass AMC reader behind readAmc (amc_read.cpp; its line loop in amc_usual_lines.h). Internal to the
// core (namespace mm::detail).
#pragma once

#include <algorithm>
#include <cstdint>
#include <cstring>
#include <optional>
#include <string_view>
#include <vector>

#include "core/io/amc.h"
#include "core/io/text/decimal_lines.h"
#include "core/io/text/text_scan.h"

namespace mm::detail {

// AMC text -> the rows of a Motion in one pass. It keeps no positions: at the first thing it does not expect (an
// error, a header after the first frame, a bone spelled two ways, ...) it gives up (run gives nothing) and the
// two-step path parseAmc + buildMotion decides, so results and error messages are those of that path.
class OnePassAmc {
 public:
  OnePassAmc(std::string_view text, const Skeleton& skeleton, int maxFrames, AmcReadCode code)
      : p_(text.data()),
        end_(text.data() + text.size()),
        sk_(skeleton),
        text_(text),
        maxFrames_(static_cast<size_t>(std::clamp(maxFrames, 0, kMaxAmcFrames))) {
#if defined(MODEMORPH_AVX512_MASKS)
    avx512_ = code == AmcReadCode::kBest && __builtin_cpu_supports("avx512f") && __builtin_cpu_supports("avx512bw") &&
              __builtin_cpu_supports("bmi") && __builtin_cpu_supports("bmi2") && __builtin_cpu_supports("popcnt");
#else
    (void)code;
#endif
  }

  // The motion, or nothing when the two-step path must decide.
  std::optional<RowMatrix> run();

 private:
  static bool isSep(char c) { return kSeparator[static_cast<unsigned char>(c)]; }
  static bool endsToken(const char* p, const char* end) { return p == end || *p == '\n' || isSep(*p); }
  static std::uint64_t load8(const char* p) {
    std::uint64_t v;
    std::memcpy(&v, p, 8);
    return v;
  }
  // What a bone line needs of its joint, in one place: the joint's spelling as two masked 8-byte words, for names
  // of 1 to 16 bytes (len 0: compare with memcmp); its values and first dof; the frame in which it was last seen;
  // the joint that followed it last time (-1: none yet).
  struct NameKey {
    std::uint64_t word[2] = {0, 0}, mask[2] = {0, 0};
    size_t len = 0;
    size_t count = 0, first = 0;
    long long stamp = -1;
    int successor = -1;
  };
  // The joint that followed the previous one last time (the first of the last frame at a frame's start), or -1.
  int predictedIndex() const { return previous_ < 0 ? frameStart_ : keys_[static_cast<size_t>(previous_)].successor; }
  // Whether the 16 bytes at p start with the spelling of key (key.len > 0).
  static bool startsWithKey(const char* p, const NameKey& key) {
    return (((load8(p) ^ key.word[0]) & key.mask[0]) | ((load8(p + 8) ^ key.word[1]) & key.mask[1])) == 0;
  }

  // A value found by a path other than boundedLine (it overrides the dof's value word at the frame's end).
  void put(size_t dof, double v) { taken_.push_back({dof, v}); }

  // The text outside the usual bone lines.
  static void adviseHugePages(void* data, size_t bytes);
  void skipLine();
  const char* tokenEnd(const char* q) const;
  bool lineEnds();  // only separators up to the end of the line: moves past it
  bool header();
  bool frameNumber();
  int joint(std::string_view name);
  void setSpelling(int j, std::string_view name);
  int predictedJoint(const char*& e) const;  // the joint that usually comes next, spelled as before, or -1
  bool boneLine();

  // The usual bone lines, their values, the rows.
  void finishRow();
  void usualLines();  // the usual bone lines (amc_usual_lines.h) with the code for this CPU
  void usualLinesBaseline();
#if defined(MODEMORPH_AVX512_MASKS)
  MODEMORPH_AVX512_TARGET void usualLinesAvx512();
#endif
  bool exponentValues(std::uint64_t values, const LineMasks& masks, size_t count, size_t first);
  bool valuesOneByOne(std::uint64_t values, std::uint64_t dots, size_t count, size_t first);

  const char* p_;
  const char* end_;
  const Skeleton& sk_;
  std::string_view text_;
  std::optional<bool> degrees_;
  std::vector<std::string_view> spelling_;  // the file's spelling of each joint seen so far
  std::vector<NameKey> keys_;               // the same, for the word compare, and more of each joint
  std::vector<double> scale_;
  // The current frame's values as boundedLine gives them (a value word for each dof),
  // and those the other paths found; into the row at the frame's end (finishRow).
  struct Taken {
    size_t dof;
    double value;
  };
  std::vector<std::uint64_t> words_;
  std::vector<Taken> taken_;
  RowMatrix values_;
  double* row_ = nullptr;
  size_t maxFrames_, capacity_ = 0, frames_ = 0;
  long long first_ = 0;
  int dofs_ = 0, dofJoints_ = 0, seen_ = 0, previous_ = -1, frameStart_ = -1;
#if defined(MODEMORPH_AVX512_MASKS)
  bool avx512_ = false;  // usualLinesAvx512 and digitRowAvx512 (the CPU has them)
#endif
};

}  // namespace mm::detail
