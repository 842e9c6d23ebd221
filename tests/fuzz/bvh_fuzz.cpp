// libFuzzer entry point: parses BVH from the bytes. On success the clip is written back and parsed again, which
// must succeed (the writer's output is always readable), and converted to an ASF-form skeleton and written as
// ASF and AMC text (bvhToAsf must accept anything the reader returns). Any crash, sanitizer report or abort is a bug.
#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <string_view>

#include "core/io/amc.h"
#include "core/io/asf.h"
#include "core/io/bvh.h"
#include "core/io/bvh_convert.h"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto clip = mm::parseBvh(text, "fuzz.bvh");
  if (!clip) return 0;
  auto written = mm::writeBvh(clip->skeleton, clip->motion);
  if (written) {  // an Error (a value that overflows in the output unit) is fine; a crash is not
    auto again = mm::parseBvh(*written, "fuzz_again.bvh");
    if (!again) std::abort();  // our own output must read back
  }
  auto asf = mm::bvhToAsf(clip->skeleton, clip->motion);
  if (!asf) std::abort();
  (void)mm::writeAsf(asf->skeleton);
  if (mm::checkMotion(asf->skeleton, asf->motion)) (void)mm::writeAmc(asf->skeleton, asf->motion);
  return 0;
}
