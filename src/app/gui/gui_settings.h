// App settings kept in ImGui's ini file (section [modemorph][settings]) beside the window layout: playback loop
// and speed, follow, overlay options, export and screenshot paths. Headless runs and tests use no ini file.
#pragma once

#include "app/gui/app_state.h"

namespace mm::app {

// Registers the handler on the current ImGui context; `state` must outlive the context.
void registerSettingsHandler(AppState& state);

}  // namespace mm::app
