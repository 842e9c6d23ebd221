// libFuzzer target for the AMC reader, against a fixed small skeleton (the one of tests/data/small.asf plus an
// `l` and translation dofs): parse, validate, build; a built motion must write and read back. The one-pass reader
// readAmc (with its best code and with the baseline code) must give what the two-step path gives: the same values
// bit for bit, or the same error.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <string_view>

#include "amc_fuzz_skeleton.h"
#include "core/io/amc.h"
#include "core/io/asf.h"
#include "core/io/skeleton_builder.h"

namespace {

const mm::Skeleton& skeleton() {
  static const mm::Skeleton s = [] {
    mm::Result<mm::RawAsf> raw = mm::parseAsf(kAmcFuzzAsf, "fuzz.asf");
    if (!raw) std::abort();
    mm::Result<mm::Skeleton> built = mm::buildSkeleton(*raw);
    if (!built) std::abort();
    return *built;
  }();
  return s;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  mm::Result<mm::RawAmc> raw = mm::parseAmc(text, "fuzz.amc");
  mm::Result<mm::Motion> motion = raw ? mm::buildMotion(*raw, skeleton()) : mm::Result<mm::Motion>(raw.error());
  for (const mm::AmcReadCode code : {mm::AmcReadCode::kBest, mm::AmcReadCode::kBaseline}) {
    mm::Result<mm::Motion> one = mm::readAmc(text, "fuzz.amc", skeleton(), 120.0, "", mm::kMaxAmcFrames, code);
    if (one.ok() != motion.ok()) __builtin_trap();
    if (!one) {
      if (one.error().what() != motion.error().what()) __builtin_trap();
    } else if (one->values.rows() != motion->values.rows() || one->values.cols() != motion->values.cols() ||
               std::memcmp(one->values.data(), motion->values.data(),
                           sizeof(double) * static_cast<size_t>(one->values.size())) != 0) {
      __builtin_trap();
    }
  }
  if (!motion) return 0;
  if (!mm::checkMotion(skeleton(), *motion)) return 0;  // e.g. degrees near the double limit
  const std::string written = mm::writeAmc(skeleton(), *motion);
  mm::Result<mm::RawAmc> again = mm::parseAmc(written, "written.amc");
  if (!again) __builtin_trap();
  mm::Result<mm::Motion> back = mm::buildMotion(*again, skeleton());
  if (!back || back->frameCount() != motion->frameCount()) __builtin_trap();
  return 0;
}
