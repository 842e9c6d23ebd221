// The folder that holds real clips: $MODEMORPH_DATA, else ../shared/mocap beside the source checkout.
#pragma once

#include <filesystem>

namespace mm {

std::filesystem::path defaultDataRoot();

}  // namespace mm
