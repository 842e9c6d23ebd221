// libFuzzer target for the AMC reader, against a fixed small skeleton (the one of tests/data/small.asf plus an
// `l` and translation dofs): parse, validate, build; a built motion must write and read back.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/amc.h"
#include "core/asf.h"
#include "core/skeleton_builder.h"

namespace {

const char* kAsf =
    ":units\n mass 1.0\n length 0.45\n angle deg\n"
    ":root\n order TX TY TZ RX RY RZ\n axis XYZ\n position 0 0 0\n orientation 0 0 0\n"
    ":bonedata\n"
    " begin\n id 1\n name lfemur\n direction 0 -1 0\n length 7\n axis 0 0 20 XYZ\n dof rx ry rz\n end\n"
    " begin\n id 2\n name ltibia\n direction 0 -1 0\n length 7\n axis 0 0 20 XYZ\n dof rx\n end\n"
    " begin\n id 3\n name lowerback\n direction 0 1 0\n length 2\n axis 0 0 0 XYZ\n dof rx ry rz\n end\n"
    " begin\n id 4\n name stretch\n direction 1 0 0\n length 1\n axis 0 0 0 XYZ\n dof tx l\n end\n"
    ":hierarchy\n begin\n root lfemur lowerback\n lfemur ltibia\n lowerback stretch\n end\n";

const mm::Skeleton& skeleton() {
  static const mm::Skeleton s = [] {
    mm::Result<mm::RawAsf> raw = mm::parseAsf(kAsf, "fuzz.asf");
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
