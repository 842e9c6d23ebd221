// Smoothed time derivatives of sampled signals: Savitzky-Golay filters.
//
// Each output sample is the d-th derivative, at that sample, of the least-squares polynomial of degree `order`
// fitted to the `window` samples around it. Near the ends the window keeps its length and slides inwards
// (the polynomial is evaluated off-centre), so the filter stays exact for polynomials of degree <= order up to the
// first and last sample. Default: cubic over 0.1 s (13 frames at 120 Hz, scaled with the frame rate). In the
// interior a cubic and a quadratic fit give the same weights for the second derivative.
//
// The plain second difference (x[i+1] - 2 x[i] + x[i-1]) * fps^2 is given for comparison: it amplifies white
// position noise by sqrt(6) fps^2.
#pragma once

#include <Eigen/Core>

namespace mm {

struct SavitzkyGolayOptions {
  double windowSeconds = 0.1;  // window length in seconds; frames = odd number nearest windowSeconds * fps
  int order = 3;               // polynomial degree
};

// The window length in frames for a frame rate (odd, at least order + 2 when possible, at least 1).
int savitzkyGolayWindow(double fps, const SavitzkyGolayOptions& options);

// Weights of one filter: row p holds the weights applied to the `window` samples of a window whose evaluation
// point is sample p of that window (p = window / 2 in the interior). Includes the 1/dt^deriv scaling.
Eigen::MatrixXd savitzkyGolayWeights(int window, int order, int deriv, double dt);

// d-th derivative (0 = smoothing) of every column of `x` (rows = samples at `fps`). Signals shorter than the
// window use a window (and a degree) as large as the signal allows; a signal of one sample has derivative 0.
Eigen::MatrixXd savitzkyGolay(const Eigen::MatrixXd& x, double fps, int deriv,
                              const SavitzkyGolayOptions& options = {});

// Plain central second difference per column, one-sided copies at the two ends; fewer than 3 rows give zeros.
Eigen::MatrixXd secondDifference(const Eigen::MatrixXd& x, double fps);

}  // namespace mm
