// libFuzzer target for the TOML manifest reader (app::parseManifest, toml++ underneath): any bytes give a
// Manifest or an Error, never a crash, a hang or a huge allocation; a parsed manifest writes and parses again.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "app/shared/manifest_toml.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  mm::Result<mm::Manifest> m = mm::app::parseManifest(text, "fuzz.toml", "/nonexistent-data-root");
  if (!m) return 0;
  const std::string written = mm::app::writeManifest(*m);
  mm::Result<mm::Manifest> again = mm::app::parseManifest(written, "written.toml", "/nonexistent-data-root");
  if (!again || again->cells.size() != m->cells.size()) __builtin_trap();
  return 0;
}
