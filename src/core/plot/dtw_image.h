// The DTW picture of the paper's Figure 2: local costs as grey levels (dark = similar), the path in red.
//
// Rows of the image are frames of the first sequence (top to bottom), columns frames of the second (left to
// right). Only the cells of the given tube are drawn (exact DTW: fullTube; IMDTW: its finest tube), others get
// the neutral colour, so a long clip never needs its full matrix. When the matrix is larger than the image a
// pixel shows the mean cost of the tube cells that fall in it; when smaller, a cell covers several pixels.
// Contrast is stretched from the lowest drawn value (black) to the `highQuantile` of the drawn values (white).
#pragma once

#include <vector>

#include "core/align/dtw.h"
#include "core/align/imdtw.h"
#include "core/plot/image.h"

namespace mm {

struct DtwImageOptions {
  int maxSize = 512;            // longer image side, pixels
  int maxCellPixels = 4;        // at most this many pixels per cell when upscaling small matrices
  double highQuantile = 0.98;   // drawn value that becomes white
  Rgb outside = {70, 90, 120};  // cells not evaluated (outside the tube)
  Rgb path = {255, 0, 0};
};

Image drawDtwImage(const FeatureMatrix& a, const FeatureMatrix& b, const Tube& tube, const WarpPath& path,
                   const DtwImageOptions& options = {});

// Mean local cost along each diagonal j - i = d that holds at least `minOverlap` cells: mean[k] is the
// diagonal d = firstOffset + k. A periodic motion against a similar one shows dark diagonals at multiples of its
// period: used to count them (Figure 2).
struct DiagonalProfile {
  int firstOffset = 0;
  std::vector<double> mean;
};
DiagonalProfile diagonalMeans(const FeatureMatrix& a, const FeatureMatrix& b, int minOverlap = 1);

// Indices of local minima of `profile` that lie below `threshold` and are at least `minSeparation` apart
// (the lower of two close minima wins).
std::vector<int> profileMinima(const std::vector<double>& profile, double threshold, int minSeparation);

}  // namespace mm
