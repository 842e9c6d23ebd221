// libFuzzer target for the ASF reader: parse, validate, build; a built skeleton must write and read back.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "core/io/asf.h"
#include "core/io/skeleton_builder.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  mm::Result<mm::RawAsf> raw = mm::parseAsf(text, "fuzz.asf");
  if (!raw) return 0;
  mm::Result<mm::Skeleton> skeleton = mm::buildSkeleton(*raw);
  if (!skeleton) return 0;
  (void)skeleton->dofCount();
  mm::Result<std::string> written = mm::writeAsf(*skeleton);
  if (!written) return 0;
  mm::Result<mm::RawAsf> again = mm::parseAsf(*written, "written.asf");
  if (!again) __builtin_trap();  // the writer produced text its own reader refuses
  mm::Result<mm::Skeleton> rebuilt = mm::buildSkeleton(*again);
  if (!rebuilt || rebuilt->jointCount() != skeleton->jointCount()) __builtin_trap();
  return 0;
}
