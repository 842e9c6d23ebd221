#include "core/physics/flight.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace mm {

std::vector<FrameInterval> detectFlight(const Eigen::MatrixXd& acc, double fps, const FlightOptions& options) {
  std::vector<FrameInterval> out;
  const int n = static_cast<int>(acc.rows());
  const int minFrames = std::max(1, static_cast<int>(std::ceil(options.minSeconds * fps - 1e-9)));
  const double exitThreshold = std::max(options.exitThreshold, options.enterThreshold);
  const int maxGap = std::max(0, static_cast<int>(std::floor(options.mergeGapSeconds * fps + 1e-9)));
  std::vector<FrameInterval> raw;
  int start = -1;
  auto close = [&](int last) {
    if (start < 0) return;
    if (!raw.empty() && start - raw.back().last - 1 <= maxGap) raw.back().last = last;
    else raw.push_back({start, last});
    start = -1;
  };
  for (int f = 0; f < n; ++f) {
    const double e = (acc.row(f).transpose() - options.gravity).norm();
    if (start < 0) {
      if (e < options.enterThreshold) start = f;
    } else if (!(e < exitThreshold)) {
      close(f - 1);
    }
  }
  close(n - 1);
  for (const FrameInterval& p : raw)
    if (p.length() >= minFrames) out.push_back(p);
  return out;
}

std::vector<int> flightFlags(const std::vector<FrameInterval>& phases, int frames) {
  std::vector<int> flags(static_cast<size_t>(std::max(0, frames)), 0);
  for (const FrameInterval& p : phases)
    for (int f = std::max(0, p.first); f <= std::min(frames - 1, p.last); ++f) flags[static_cast<size_t>(f)] = 1;
  return flags;
}

double meanOverPhases(const Eigen::MatrixXd& values, int column, const std::vector<FrameInterval>& phases, int trim,
                      int* count) {
  double sum = 0.0;
  int k = 0;
  for (const FrameInterval& p : phases)
    for (int f = p.first + trim; f <= p.last - trim; ++f) {
      if (f < 0 || f >= values.rows()) continue;
      sum += values(f, column);
      ++k;
    }
  if (count) *count = k;
  return k > 0 ? sum / k : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace mm
