// Synthetic feature sequences for the DTW tests: smooth, non-periodic multi-dimensional signals sampled at
// known (warped) times, so the true alignment is known.
#pragma once

#include <cmath>
#include <functional>
#include <random>

#include "core/align/dtw.h"
#include "core/align/feature_distance.h"

namespace mm::test {

// A smooth signal s(t) in `dims` dimensions: sums of sines with incommensurate frequencies (per unit frame).
struct SmoothSignal {
  int dims = 6;
  std::vector<double> freq, phase, amp;
  explicit SmoothSignal(int d, unsigned seed = 7) : dims(d) {
    std::mt19937 rng(seed);
    std::uniform_real_distribution<double> f(0.004, 0.05), p(0.0, 6.283), a(0.5, 1.5);
    for (int k = 0; k < 3 * dims; ++k) {
      freq.push_back(f(rng));
      phase.push_back(p(rng));
      amp.push_back(a(rng));
    }
  }
  // Frame features at times time(0..frames-1), window features of `window` frames.
  FeatureMatrix sample(int frames, const std::function<double(int)>& time, int window = 1) const {
    FeatureMatrix f(frames, dims);
    for (int i = 0; i < frames; ++i) {
      const double t = time(i);
      for (int d = 0; d < dims; ++d) {
        double v = 0.0;
        for (int k = 0; k < 3; ++k) {
          const std::size_t q = static_cast<std::size_t>(3 * d + k);
          v += amp[q] * std::sin(6.283185307 * freq[q] * t + phase[q]);
        }
        f(i, d) = v;
      }
    }
    return windowFeatures(f, window);
  }
};

// Unit-length random rows (no structure): the hardest case for a coarse-to-fine search.
inline FeatureMatrix randomFeatures(int frames, int dims, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> g;
  FeatureMatrix f(frames, dims);
  for (int i = 0; i < frames; ++i)
    for (int d = 0; d < dims; ++d) f(i, d) = g(rng);
  normaliseRows(f);
  return f;
}

}  // namespace mm::test
