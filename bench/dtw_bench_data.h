// Inputs of dtw_bench: two window-feature sequences of n frames.
// Real: features com_acc,feet_acc,hands_acc (window 4) of HDM05 grabHighR clips, sequence A looping actor bd's
// takes, sequence B looping the other actors' takes, each copy perturbed by Gaussian noise (sigma 0.05 per
// component before renormalising) so no two loops are identical. Synthetic (data or readers absent): smooth
// sums of sines sampled along a slowly varying time warp.
#pragma once

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <random>
#include <string>
#include <vector>

#include "core/align/dtw.h"
#include "core/align/feature_distance.h"

#if __has_include("core/clip_io.h")
#include "core/io/clip_io.h"
#define MM_BENCH_HAVE_CLIPS 1
#endif

namespace mm::bench {

struct SequencePair {
  FeatureMatrix a, b;
};

inline std::filesystem::path dataRoot() {
  if (const char* env = std::getenv("MODEMORPH_DATA"); env && *env) return env;
  return std::filesystem::path(MODEMORPH_SOURCE_DIR) / ".." / "shared" / "mocap";
}

struct BaseSequences {
  std::vector<FeatureMatrix> a, b;  // window features of the clips looped into A and B
  std::string description;
};

inline BaseSequences loadBase() {
  BaseSequences base;
#ifdef MM_BENCH_HAVE_CLIPS
  const std::filesystem::path root = dataRoot() / "hdm05";
  const FeatureExtractor ex = defaultFeatureExtractor();
  DtwFeatureOptions opt;
  opt.features = *parseFeatureSet("com_acc,feet_acc,hands_acc");
  std::error_code ec;
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(root / "amc" / "grabHighR", ec)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  std::vector<Clip> clips;
  for (const auto& f : files) {
    Result<std::filesystem::path> asf = pairedAsf(f);
    if (!asf) continue;
    Result<Clip> c = loadAsfAmc(*asf, f);
    if (c) clips.push_back(std::move(c).value());
  }
  if (clips.size() >= 8) {
    // Pair clip k of actor bd with clip k of the others; features normalised per pair.
    for (std::size_t k = 0; k + 4 < clips.size(); ++k) {
      const Clip& ref = clips[k % 4];
      const Clip& other = clips[4 + k];
      Result<FeaturePair> p = dtwFeatures(ex, opt, ref.skeleton, ref.motion, other.skeleton, other.motion);
      if (!p) continue;
      base.a.push_back(std::move(p->a));
      base.b.push_back(std::move(p->b));
    }
  }
  if (!base.a.empty()) {
    base.description = "real: HDM05 grabHighR com_acc,feet_acc,hands_acc (" + std::to_string(base.a.size()) +
                       " clip pairs, looped with noise)";
    return base;
  }
#endif
  base.description = "SYNTHETIC (no clip reader or no data at " + dataRoot().string() + ")";
  return base;
}

inline const BaseSequences& baseSequences() {
  static const BaseSequences base = loadBase();
  return base;
}

inline std::string sourceDescription() { return baseSequences().description; }

inline FeatureMatrix loopWithNoise(const std::vector<FeatureMatrix>& parts, int n, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.05);
  FeatureMatrix out(n, parts[0].cols());
  int row = 0;
  for (std::size_t k = 0; row < n; k = (k + 1) % parts.size())
    for (Eigen::Index i = 0; i < parts[k].rows() && row < n; ++i, ++row)
      for (Eigen::Index d = 0; d < out.cols(); ++d) out(row, d) = parts[k](i, d) + noise(rng);
  normaliseRows(out);
  return out;
}

inline FeatureMatrix synthetic(int n, double speed, double wobble, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> f(0.004, 0.05), ph(0.0, 6.283);
  const int dims = 15;
  std::vector<double> freq(dims * 3), phase(dims * 3);
  std::mt19937 shared(99);  // the same signal for both sequences
  for (std::size_t k = 0; k < freq.size(); ++k) {
    freq[k] = f(shared);
    phase[k] = ph(shared);
  }
  std::normal_distribution<double> noise(0.0, 0.05);
  FeatureMatrix out(n, dims);
  for (int i = 0; i < n; ++i) {
    const double t = speed * i + wobble * std::sin(i * 0.0005);
    for (int d = 0; d < dims; ++d) {
      double v = noise(rng);
      for (int k = 0; k < 3; ++k) v += std::sin(6.283185307 * freq[3 * d + k] * t + phase[3 * d + k]);
      out(i, d) = v;
    }
  }
  return windowFeatures(out, 4);
}

inline SequencePair makeSequences(int n) {
  const BaseSequences& base = baseSequences();
  if (!base.a.empty()) return {loopWithNoise(base.a, n, 1), loopWithNoise(base.b, n, 2)};
  return {synthetic(n, 1.0, 0.0, 1), synthetic(n, 1.0, 40.0, 2)};
}

}  // namespace mm::bench
