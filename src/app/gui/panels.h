// The ImGui panels: one function per panel over explicit state (no globals). drawMainPanel lays out the left
// column (status, tabs, messages); drawTimeline the playback bar under the 3D view.
#pragma once

#include <string>
#include <vector>

#include "app/gui/app_state.h"
#include "core/plot/image.h"

namespace mm::app {

void drawMainPanel(AppState& state, float displayWidth, float displayHeight);
void drawTimeline(AppState& state, float displayWidth, float displayHeight);

void drawMorphPanel(AppState& state);       // weights per natural mode, presets
void drawOverlayPanel(AppState& state);     // which figures are drawn
void drawTruncationPanel(AppState& state);  // ranks, errors, stored size, error-versus-rank curves
void drawDtwPanel(AppState& state);         // cost matrix, path, scrubbing
void drawPlotsPanel(AppState& state);       // centre-of-mass acceleration with flight, reconstruction error
void drawFilesPanel(AppState& state);       // export, screenshot, open, dropped clips
void drawMessages(AppState& state);

// Shared drawing helpers (panel_common.cpp).
// A line chart of ys over xs filling the width, `height` pixels, with a vertical marker at `markerX` (NaN: none).
void plotCurve(const char* id, const std::vector<float>& xs, const std::vector<float>& ys, float markerX, float height,
               const char* overlay = nullptr);
// Uploads an RGB image into `texture` (created on first use).
void uploadTexture(const Image& image, unsigned& texture);
// A small filled square in a figure colour, on the current line.
void colourSwatch(float r, float g, float b);

}  // namespace mm::app
