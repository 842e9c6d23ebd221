// What the loop does with the model each frame, outside the panels: installs a finished build, re-truncates
// when a rank changed (setRanks), synthesises when a weight changed (at most once a frame), refreshes errors,
// and measures the per-frame reconstruction error of the selected cell.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/gui/app_state.h"
#include "app/shared/blend_cells.h"

namespace mm::app {

// Takes a finished build from state.job (if any) and installs it; errors go to the message area.
void pollModelJob(AppState& state);
void installModel(AppState& state, std::unique_ptr<BuiltModel> built);
// The DTW inspector's worker (dtw_view.h), once a frame: takes a finished computation (installs it, or reports
// its error in the window; drops it when a newer request or another model superseded it), then starts the
// requested one when the worker is free (else cancels the running one so that the request follows). Never blocks.
void pollDtwJob(AppState& state);
// Applies pending rank and weight changes; returns true when the synthesised motion changed.
bool updateModel(AppState& state);

// Per-frame mean joint-position error (cm) between a cell's aligned original and its reconstruction.
std::vector<float> frameErrorsCm(const MorphModel& model, int cell);

// Starts a background build of a manifest file (data root: $MODEMORPH_DATA or ../shared/mocap).
void openManifest(AppState& state, const std::filesystem::path& path);
// Handles the files dropped on the window since the last frame (state.dropQueue).
void handleDrops(AppState& state);

// Applies `--set mode=label:w,...` scripts to the weights (interpolation mode keeps them as given).
Status applyScripts(AppState& state, const std::vector<std::string>& scripts);

}  // namespace mm::app
