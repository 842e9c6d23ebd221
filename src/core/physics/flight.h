// Flight (non-contact) phases: frames where the whole-body CoM accelerates like a free body, a ~ g.
//
// Rule, on e(f) = |a(f) - g| (m/s^2) with hysteresis:
//   a phase starts at a frame with e < enterThreshold, goes on while e < exitThreshold,
//   phases separated by at most mergeGapSeconds are joined (the CoM acceleration of real data wobbles by a few
//   m/s^2 during a flight: segment masses and joint centres are estimates), and a phase is kept only if it
//   lasts at least minSeconds.
// Defaults (2 and 3 m/s^2, 0.05 s) were chosen on the HDM05 hop clips: during ground contact of a hop |a - g|
// is tens of m/s^2; quiet standing has |a - g| ~ 9.81. The smoothing window of the derivative blurs take-off and
// landing by about half its length, so the detected phase can be a few frames shorter than the true flight.
#pragma once

#include <Eigen/Core>
#include <vector>

namespace mm {

struct FlightOptions {
  double enterThreshold = 2.0;    // m/s^2
  double exitThreshold = 4.0;     // m/s^2, >= enterThreshold
  double minSeconds = 0.05;       // shortest phase kept
  double mergeGapSeconds = 0.05;  // phases separated by a gap at most this long are joined (before minSeconds)
  Eigen::Vector3d gravity{0.0, -9.81, 0.0};
};

// Inclusive frame range [first, last] (0-based).
struct FrameInterval {
  int first = 0;
  int last = 0;
  int length() const { return last - first + 1; }
};

// Flight phases of a CoM acceleration (frames x 3, world, m/s^2) sampled at fps.
std::vector<FrameInterval> detectFlight(const Eigen::MatrixXd& comAcceleration, double fps,
                                        const FlightOptions& options = {});

// Per-frame flag (1 in flight) for `frames` frames.
std::vector<int> flightFlags(const std::vector<FrameInterval>& phases, int frames);

// Mean of column `column` of `values` over the frames of `phases` shrunk by `trim` frames at each end (phases
// shorter than 2 * trim + 1 frames contribute nothing). Returns NaN when no frame is left; `count` (optional)
// receives the number of frames averaged.
double meanOverPhases(const Eigen::MatrixXd& values, int column, const std::vector<FrameInterval>& phases, int trim,
                      int* count = nullptr);

}  // namespace mm
