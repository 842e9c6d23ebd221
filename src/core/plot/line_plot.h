// Line plots drawn by the core into an Image (labels in the 5x7 font): the error-versus-rank curves of the
// paper's Figures 3-6. Points are drawn as small squares joined by lines; an optional marker shows a current x.
#pragma once

#include <string>
#include <vector>

#include "core/plot/image.h"

namespace mm {

struct PlotSeries {
  std::string name;
  Rgb colour{44, 100, 200};
  std::vector<double> x, y;
};

struct LinePlot {
  std::string title, xLabel, yLabel;
  std::vector<PlotSeries> series;
  double markerX = -1.0;  // vertical line at this x when >= 0
  int width = 720, height = 420;
};

Image drawLinePlot(const LinePlot& plot);

// Colours for series k (red, green, blue, orange, purple, ...).
Rgb seriesColour(int k);

}  // namespace mm
