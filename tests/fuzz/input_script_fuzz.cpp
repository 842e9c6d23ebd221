// libFuzzer target for the app's input scripts (`modemorph gui --input FILE`, app::parseInputScript): any bytes
// give events or an Error naming source:line:column, never a crash, a hang or a huge allocation; events come out
// sorted by frame.
#include <cstddef>
#include <cstdint>
#include <string_view>

#include "app/gui/input_events.h"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size > 1 << 16) return 0;
  const std::string_view text(reinterpret_cast<const char*>(data), size);
  auto events = mm::app::parseInputScript(text, "fuzz.txt", "/nonexistent-base");
  if (!events) {
    if (events.error().what().find("fuzz.txt") == std::string::npos) __builtin_trap();  // the error names the file
    return 0;
  }
  for (std::size_t i = 1; i < events->size(); ++i)
    if ((*events)[i].frame < (*events)[i - 1].frame) __builtin_trap();
  return 0;
}
