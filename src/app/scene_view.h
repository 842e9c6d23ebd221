// Turns the app state into the render scene of one frame: the synthesized figure (yellow), the originals it
// blends (red, orange, ...), dropped clips, or the DTW inspector's two clips in sync along the warping path;
// trails, onion skin, camera follow and first framing. Records what it drew in state.drawn (tests compare it
// with forward kinematics of the model's synthesis).
#pragma once

#include "app/app_state.h"

namespace mm::app {

// Colour of the k-th original in the overlay (paper Figures 7-9: red, orange, then others).
glm::vec3 originalColour(int k);

// At most this many originals are drawn beside the synthesized figure.
inline constexpr int kMaxOverlay = 5;

void buildScene(AppState& state, float aspect);

}  // namespace mm::app
