#include "core/dataset/data_root.h"

#include <cstdlib>

#ifndef MODEMORPH_SOURCE_DIR
#define MODEMORPH_SOURCE_DIR "."
#endif

namespace mm {

std::filesystem::path defaultDataRoot() {
  if (const char* env = std::getenv("MODEMORPH_DATA"); env && *env) return env;
  return std::filesystem::path(MODEMORPH_SOURCE_DIR) / ".." / "shared" / "mocap";
}

}  // namespace mm
