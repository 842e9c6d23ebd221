// libFuzzer target for the AMC reader, against a fixed small skeleton (the one of tests/data/small.asf plus an
// `l` and translation dofs): parse, validate, build; a built motion must write and read back.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/amc.h"
#include "core/asf.h"
#include "core/skeleton_builder.h"
#include "amc_fuzz_skeleton.h"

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
  if (!raw) return 0;
  mm::Result<mm::Motion> motion = mm::buildMotion(*raw, skeleton());
  if (!motion) return 0;
  if (!mm::checkMotion(skeleton(), *motion)) return 0;  // e.g. degrees near the double limit
  const std::string written = mm::writeAmc(skeleton(), *motion);
  mm::Result<mm::RawAmc> again = mm::parseAmc(written, "written.amc");
  if (!again) __builtin_trap();
  mm::Result<mm::Motion> back = mm::buildMotion(*again, skeleton());
  if (!back || back->frameCount() != motion->frameCount()) __builtin_trap();
  return 0;
}
