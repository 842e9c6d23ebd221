// A plot like the paper's Figure 1: the three components of the centre-of-mass acceleration over time, flight
// phases shaded, with axes, ticks, a zero line, the -g line and a legend (labels in the 5x7 font of
// bitmap_font.h). Drawn into an Image; render/png.h writes it.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/physics/flight.h"
#include "core/plot/image.h"

namespace mm {

struct PlotOptions {
  int width = 960;
  int height = 400;
  std::string title;       // drawn at the top (e.g. the clip name)
  double clampAbs = 60.0;  // the value axis spans at most [-clampAbs, clampAbs] m/s^2; larger values are clipped
};

// `acceleration`: frames x 3 (x, y, z) in m/s^2 at `fps`; `flight`: phases to shade.
Image plotComAcceleration(const Eigen::MatrixXd& acceleration, double fps, const std::vector<FrameInterval>& flight,
                          const PlotOptions& options = {});

// Tick positions covering [lo, hi] with a step of 1, 2 or 5 times a power of ten, about `target` ticks.
std::vector<double> niceTicks(double lo, double hi, int target);

}  // namespace mm
