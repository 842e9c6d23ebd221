// libFuzzer entry point: parses BVH from the bytes; on success writes it back and parses that again, which must
// succeed (the writer's output is always readable). Any crash, sanitizer report or abort is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/bvh.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto clip = mm::parseBvh(text, "fuzz.bvh");
  if (!clip) return 0;
  auto written = mm::writeBvh(clip->skeleton, clip->motion);
  if (!written) return 0;  // e.g. a value that overflows on the way back; an Error, not a crash
  auto again = mm::parseBvh(*written, "fuzz_again.bvh");
  if (!again) std::abort();  // our own output must read back
  return 0;
}
