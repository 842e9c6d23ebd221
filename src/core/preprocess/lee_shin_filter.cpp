#include "core/preprocess/lee_shin_filter.h"

#include <cmath>

#include "core/motion/rotation_batch.h"
#include "core/motion/rotations.h"
#include "core/preprocess/resample.h"

namespace mm {

namespace {

struct Scratch {
  QuatSeries q, smoothed;              // input and output quaternions of one joint
  VectorSeries omega;                  // per frame displacement of one joint
  std::vector<int> frames;             // 0, 1, ..., n - 1
  std::vector<std::vector<int>> taps;  // tapIndices of frames
  std::vector<double> diff;            // per frame difference of one channel
};

void filterRotation(QuatMotion& clip, int r, const std::vector<double>& b, int k, Scratch& s) {
  const int n = clip.frameCount();
  const int count = n - 1;
  s.q.resize(n);
  for (int f = 0; f < n; ++f) s.q.set(f, clip.quat(f, r));
  displacementLogs(s.q, s.omega);
  if (static_cast<int>(s.frames.size()) != n) {  // the same for every joint of the clip
    s.frames.resize(static_cast<size_t>(n));
    for (int f = 0; f < n; ++f) s.frames[static_cast<size_t>(f)] = f;
    s.taps = detail::tapIndices(s.frames, k, count);
  }
  applyTapDisplacements(s.q, s.frames, s.omega, b, s.taps, s.smoothed);
  for (int f = 0; f < n; ++f) clip.setQuat(f, r, s.smoothed.at(f));
}

void filterChannel(QuatMotion& clip, int c, const std::vector<double>& b, int k, Scratch& s) {
  const int n = clip.frameCount();
  const int count = n - 1;
  s.diff.resize(static_cast<size_t>(count));
  for (int f = 0; f < count; ++f) s.diff[static_cast<size_t>(f)] = clip.values(f + 1, c) - clip.values(f, c);
  // Walk forward keeping x_f from the unfiltered differences, since values are overwritten in place.
  double x = clip.values(0, c);
  for (int f = 0; f < n; ++f) {
    double sum = 0.0;
    for (int m = -k; m < k; ++m)
      sum += b[static_cast<size_t>(m + k)] * s.diff[static_cast<size_t>(detail::reflectDisplacement(f + m, count))];
    const double next = f < count ? x + s.diff[static_cast<size_t>(f)] : x;
    clip.values(f, c) = x + sum;
    x = next;
  }
}

}  // namespace

std::vector<std::vector<int>> detail::tapIndices(const std::vector<int>& frames, int k, int count) {
  std::vector<std::vector<int>> taps(static_cast<size_t>(2 * k), std::vector<int>(frames.size()));
  for (size_t i = 0; i < frames.size(); ++i)
    for (int j = -k; j < k; ++j) taps[static_cast<size_t>(j + k)][i] = reflectDisplacement(frames[i] + j, count);
  return taps;
}

Result<std::vector<double>> smoothingMask(const LeeShinOptions& o) {
  if (o.iterations < 1) return makeError("filter iterations must be at least 1, got " + std::to_string(o.iterations));
  std::vector<double> a;
  if (o.mask == MaskKind::kBinomial) {
    if (o.width < 1 || o.width % 2 == 0 || o.width > 201)
      return makeError("filter width must be an odd number of frames from 1 to 201, got " + std::to_string(o.width));
    a.assign(1, 1.0);
    for (int t = 1; t < o.width; ++t) {  // rows of Pascal's triangle, halved each time
      std::vector<double> next(a.size() + 1, 0.0);
      for (size_t i = 0; i < a.size(); ++i) {
        next[i] += 0.5 * a[i];
        next[i + 1] += 0.5 * a[i];
      }
      a.swap(next);
    }
  } else {
    if (!(o.sigma > 0.0) || o.sigma > 100.0) return makeError("Gaussian filter sigma must be in (0, 100] frames");
    const int k = static_cast<int>(std::ceil(3.0 * o.sigma));
    double total = 0.0;
    for (int j = -k; j <= k; ++j) {
      a.push_back(std::exp(-0.5 * j * j / (o.sigma * o.sigma)));
      total += a.back();
    }
    for (double& v : a) v /= total;
  }
  return a;
}

std::vector<double> displacementWeights(const std::vector<double>& a) {
  const int k = static_cast<int>(a.size() / 2);
  std::vector<double> b(static_cast<size_t>(2 * k), 0.0);
  for (int m = -k; m < k; ++m) {
    double sum = 0.0;
    if (m >= 0) {
      for (int j = m + 1; j <= k; ++j) sum += a[static_cast<size_t>(j + k)];
    } else {
      for (int j = -k; j <= m; ++j) sum -= a[static_cast<size_t>(j + k)];
    }
    b[static_cast<size_t>(m + k)] = sum;
  }
  return b;
}

Status filterLeeShin(QuatMotion& clip, const LeeShinOptions& options) {
  Result<std::vector<double>> mask = smoothingMask(options);
  if (!mask) return mask.error();
  if (clip.frameCount() < 2 || mask->size() < 2) return okStatus();
  const std::vector<double> b = displacementWeights(*mask);
  const int k = static_cast<int>(mask->size() / 2);
  alignHemispheres(clip);
  Scratch s;
  for (int it = 0; it < options.iterations; ++it) {
    for (int r = 0; r < clip.layout.rotationCount(); ++r) filterRotation(clip, r, b, k, s);
    for (int c = 0; c < clip.layout.channelCount(); ++c) filterChannel(clip, c, b, k, s);
  }
  alignHemispheres(clip);
  return okStatus();
}

Result<Motion> filterLeeShin(const Skeleton& skeleton, const Motion& motion, const LeeShinOptions& options) {
  Result<QuatMotion> q = toQuatMotion(skeleton, motion);
  if (!q) return q.error();
  if (Status st = filterLeeShin(*q, options); !st) return st.error();
  return toMotion(*q, motion.frameCount() > 0 ? motion.values.row(0).data() : nullptr);
}

}  // namespace mm
