// The Plots tab's Figure 1 (paper): centre-of-mass acceleration of a data set cell's original clip over time,
// with the flight phases (no foot on the ground, core/physics/physics_features.h) shaded; drawn by
// core/plot/feature_plot.h into an image once per selected cell and shown as a texture.
#pragma once

#include <string>
#include <vector>

#include "core/dataset/manifest.h"
#include "core/physics/physics_features.h"
#include "core/plot/image.h"

namespace mm::app {

struct PlotsView {
  int cell = -1;
  Image comPlot;
  unsigned texture = 0;
  bool textureStale = false;
  double duration = 0.0;  // seconds of the original clip
  int flightPhases = 0;
  std::vector<FrameInterval> flight;  // the shaded phases, frames of the original clip
  std::string error;
};

// Loads the cell's original clip, computes its physics features and draws the plot (errors into p.error).
void makeComPlot(PlotsView& p, const Manifest& manifest, int cell, const std::string& title);

}  // namespace mm::app
