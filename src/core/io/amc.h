// Acclaim Motion Capture (AMC) reading and writing.
//
// parseAmc turns the text into a RawAmc without needing the skeleton: header flags, the numbered frames, and for
// each frame its bone lines (in any order) with their values as written (degrees or radians, ASF length units).
// Bone names are interned (one string per distinct name); values sit in one flat array, so parsing allocates per
// file, not per value. RawAmc::validate(skeleton) checks names, value counts, that every frame lists every bone
// that has dofs exactly once and that frame numbers count up by one; buildMotion turns it into a Motion in radians
// and metres (translations and `l` times skeleton.lengthToMetres). AMC carries no frame rate: it is a parameter.
#pragma once

#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "core/base/error.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"

namespace mm {

struct RawAmcLine {
  int bone = 0;  // index into RawAmc::boneNames
  int line = 0;  // 1-based line and column of the bone name
  int column = 0;
  std::uint32_t first = 0;  // index of the first value in RawAmc::values
  std::uint32_t count = 0;
};

struct RawAmcFrame {
  int number = 0;               // as written
  int line = 0;                 // line of the frame number
  std::uint32_t firstLine = 0;  // index into RawAmc::lines
  std::uint32_t lineCount = 0;
};

struct RawAmc {
  std::string file;
  bool fullySpecified = false;
  std::optional<bool> degrees;  // :DEGREES / :RADIANS; unset: the skeleton's angle unit
  std::vector<std::string> boneNames;
  std::vector<int> boneNameLine, boneNameColumn;  // where each name was first seen
  std::vector<RawAmcFrame> frames;
  std::vector<RawAmcLine> lines;
  std::vector<double> values;
  int lastLine = 0;

  // Checks the motion against `skeleton` (see above). Errors name file:line:column.
  Status validate(const Skeleton& skeleton) const;
};

// A clip may have at most this many frames (about 10 GB of values for a 62-dof skeleton); more is refused with an
// error naming the limit before the values are stored.
inline constexpr int kMaxAmcFrames = 10'000'000;

// `maxFrames` (at most kMaxAmcFrames) lowers the frame limit, for tests.
Result<RawAmc> parseAmc(std::string_view text, std::string file, int maxFrames = kMaxAmcFrames);

// AMC text -> Motion in one pass, writing values straight into the Motion rows: the same result, bit for bit, and
// the same errors as buildMotion(parseAmc(text, file), skeleton, fps, name) (anything unusual, including every
// error, is handed to that two-step path). loadAmc uses it.
// `code`: the fastest code this CPU runs (AVX-512 where it has it), or the x86-64 baseline only (for tests).
enum class AmcReadCode { kBest, kBaseline };
Result<Motion> readAmc(std::string_view text, std::string file, const Skeleton& skeleton, double fps = 120.0,
                       std::string name = "", int maxFrames = kMaxAmcFrames, AmcReadCode code = AmcReadCode::kBest);

// Validates and builds: frames x skeleton.dofCount(), radians and metres. `name` is stored in Motion::name.
Result<Motion> buildMotion(const RawAmc& raw, const Skeleton& skeleton, double fps = 120.0, std::string name = "");

// AMC text: ":FULLY-SPECIFIED", ":DEGREES", frames numbered from 1, one line per joint with channels in skeleton
// order; angles in degrees, translations and `l` in skeleton units (value / lengthToMetres), 12 significant digits
// (read -> write -> read agrees to about 1e-10 relative). `motion` must match the skeleton (see checkMotion).
std::string writeAmc(const Skeleton& skeleton, const Motion& motion);

// Checks that `motion` has skeleton.dofCount() columns and only finite values.
Status checkMotion(const Skeleton& skeleton, const Motion& motion);

}  // namespace mm
