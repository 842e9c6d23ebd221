// Turns the app state into the render scene of one frame: the synthesized figure (yellow), the originals it
// blends (red, orange, ...), dropped clips, or the DTW inspector's two clips in sync along the warping path;
// trails, onion skin, camera follow and first framing. Records what it drew in state.drawn (tests compare it
// with forward kinematics of the model's synthesis).
#pragma once

#include "app/gui/app_state.h"
#include "app/shared/blend_cells.h"

namespace mm::app {

void buildScene(AppState& state, float aspect);

}  // namespace mm::app
