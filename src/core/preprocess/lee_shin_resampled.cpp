// filterLeeShinResampled: the Lee-Shin filter evaluated only at the source frames a resampling reads, then the
// resampling (see lee_shin_filter.h). One core over a source of per-joint quaternion sequences, fed either by a
// QuatMotion or straight from a Motion's channel values.
#include <algorithm>
#include <string>

#include "core/motion/rotation_batch.h"
#include "core/motion/rotations.h"
#include "core/preprocess/lee_shin_filter.h"
#include "core/preprocess/resample.h"

namespace mm {

namespace {

// The source frames a resampling from n frames at fpsIn to fps reads, and their rows in the filtered frames.
struct LeeShinFramePlan {
  int m = 0;                // output frames
  std::vector<int> rowOf;   // per source frame: its row, -1 when the output does not read it
  std::vector<int> frames;  // per row: its source frame
  bool copies = true;       // whether every output frame o is a copied source frame, the o-th in `frames`
};

LeeShinFramePlan planLeeShinFrames(int n, double fpsIn, double fps) {
  LeeShinFramePlan p;
  p.m = resampledFrameCount(n, fpsIn, fps);
  p.rowOf.assign(static_cast<size_t>(n), -1);
  for (int o = 0; o < p.m; ++o) {
    const ResampleSource src = resampleSource(o, n, fpsIn, fps);
    for (int f : {src.i, src.u == 0.0 ? src.i : src.i + 1})
      if (p.rowOf[static_cast<size_t>(f)] < 0) {
        p.rowOf[static_cast<size_t>(f)] = static_cast<int>(p.frames.size());
        p.frames.push_back(f);
      }
    p.copies = p.copies && src.u == 0.0 && p.rowOf[static_cast<size_t>(src.i)] == o;
  }
  return p;
}

// Every joint's quaternions filtered at the planned frames into the rows of `filtered`; with `plan.copies`, each
// joint is also aligned over time on the way.
template <class Quats>
void filterLeeShinRotations(const QuatLayout& layout, const LeeShinFramePlan& plan, const std::vector<double>& b, int k,
                            int count, const Quats& quatsOf, QuatMotion& filtered) {
  const bool copies = plan.copies;
  const int rows = static_cast<int>(plan.frames.size());
  const std::vector<std::vector<int>> taps = detail::tapIndices(plan.frames, k, count);  // the same for every joint
  QuatSeries q, smoothed;
  VectorSeries omega;
  for (int r = 0; r < layout.rotationCount(); ++r) {
    quatsOf(r, q);
    displacementLogs(q, omega);
    applyTapDisplacements(q, plan.frames, omega, b, taps, smoothed);
    double* const c[4] = {smoothed.c(0), smoothed.c(1), smoothed.c(2), smoothed.c(3)};
    if (copies)  // alignHemispheres(out, r)'s arithmetic
      for (int row = 1; row < rows; ++row)
        if (c[0][row - 1] * c[0][row] + c[1][row - 1] * c[1][row] + c[2][row - 1] * c[2][row] +
                c[3][row - 1] * c[3][row] <
            0.0)
          for (int i = 0; i < 4; ++i) c[i][row] = -c[i][row];
    const int column = layout.quatColumn(r);
    for (int row = 0; row < rows; ++row) {
      double* p = filtered.values.row(row).data() + column;
      p[0] = c[0][row], p[1] = c[1][row], p[2] = c[2][row], p[3] = c[3][row];
    }
  }
}

// Every non-rotation channel filtered at the planned frames into the rows of `filtered`.
template <class Channel>
void filterLeeShinChannels(const QuatLayout& layout, const LeeShinFramePlan& plan, const std::vector<double>& b, int k,
                           int n, const Channel& channel, QuatMotion& filtered) {
  const int count = n - 1;
  const std::vector<int>& rowOf = plan.rowOf;
  std::vector<double> diff(static_cast<size_t>(count));
  for (int c = 0; c < layout.channelCount(); ++c) {
    for (int f = 0; f < count; ++f) diff[static_cast<size_t>(f)] = channel(f + 1, c) - channel(f, c);
    double x = channel(0, c);  // walked forward as filterChannel does, for the same rounding
    for (int f = 0; f < n; ++f) {
      if (const int row = rowOf[static_cast<size_t>(f)]; row >= 0) {
        double sum = 0.0;
        for (int j = -k; j < k; ++j)
          sum += b[static_cast<size_t>(j + k)] * diff[static_cast<size_t>(detail::reflectDisplacement(f + j, count))];
        filtered.values(row, c) = x + sum;
      }
      if (f < count) x += diff[static_cast<size_t>(f)];
    }
  }
}

// The output frames from the filtered rows: copied, or interpolated (channels linearly, rotations by slerp).
QuatMotion resampleLeeShinRows(const QuatMotion& filtered, const LeeShinFramePlan& plan, int n, double fpsIn,
                               double fps) {
  const QuatLayout& layout = filtered.layout;
  const int m = plan.m;
  QuatMotion out;
  out.layout = layout;
  out.fps = fps;
  out.values.resize(m, layout.width());
  const int nc = layout.channelCount();
  for (int o = 0; o < m; ++o) {
    const ResampleSource src = resampleSource(o, n, fpsIn, fps);
    const int a = plan.rowOf[static_cast<size_t>(src.i)];
    if (src.u == 0.0) {
      out.values.row(o) = filtered.values.row(a);
      continue;
    }
    const int z = plan.rowOf[static_cast<size_t>(src.i + 1)];
    const double u = src.u;
    for (int c = 0; c < nc; ++c) out.values(o, c) = (1.0 - u) * filtered.values(a, c) + u * filtered.values(z, c);
    for (int r = 0; r < layout.rotationCount(); ++r)
      out.setQuat(o, r, slerpShortest(filtered.quat(a, r), filtered.quat(z, r), u));
  }
  alignHemispheres(out);
  return out;
}

// `quatsOf(r, q)` fills q (n frames) with joint r's quaternions, any signs (the displacements take the shorter arc,
// the step keeps each frame's sign, and the output is aligned over time at the end); `channel(f, c)`
// is non-rotation channel c at frame f. Mask of at least 2 taps, n >= 2, one iteration.
template <class Quats, class Channel>
QuatMotion filterAtResampledFrames(const QuatLayout& layout, int n, double fpsIn, const std::vector<double>& mask,
                                   double fps, Quats&& quatsOf, Channel&& channel) {
  const std::vector<double> b = displacementWeights(mask);
  const int k = static_cast<int>(mask.size() / 2);
  const LeeShinFramePlan plan = planLeeShinFrames(n, fpsIn, fps);
  // With every output frame a copied source frame (e.g. 120 -> 30 Hz), the filtered frames are the output's rows
  // in order: they are filtered straight into the output.
  QuatMotion filtered;
  filtered.layout = layout;
  filtered.fps = plan.copies ? fps : fpsIn;
  filtered.values.resize(static_cast<Eigen::Index>(plan.frames.size()), layout.width());
  filterLeeShinRotations(layout, plan, b, k, n - 1, quatsOf, filtered);
  filterLeeShinChannels(layout, plan, b, k, n, channel, filtered);
  if (plan.copies) return filtered;
  return resampleLeeShinRows(filtered, plan, n, fpsIn, fps);
}

}  // namespace

Result<QuatMotion> filterLeeShinResampled(QuatMotion clip, const LeeShinOptions& options, double fps) {
  Result<std::vector<double>> mask = smoothingMask(options);
  if (!mask) return mask.error();
  if (Status st = checkResampleRates(clip, fps); !st) return st.error();
  if (options.iterations != 1 || clip.frameCount() < 2 || mask->size() < 2) {
    if (Status st = filterLeeShin(clip, options); !st) return st.error();
    return resample(clip, fps);
  }
  QuatMotion out = filterAtResampledFrames(
      clip.layout, clip.frameCount(), clip.fps, *mask, fps,
      [&](int r, QuatSeries& q) {
        q.resize(clip.frameCount());
        for (int f = 0; f < clip.frameCount(); ++f) q.set(f, clip.quat(f, r));
      },
      [&](int f, int c) { return clip.values(f, c); });
  out.name = clip.name;
  return out;
}

Result<QuatMotion> filterLeeShinResampled(const Skeleton& skeleton, const Motion& motion, const LeeShinOptions& options,
                                          double fps) {
  Result<std::vector<double>> mask = smoothingMask(options);
  if (!mask) return mask.error();
  if (options.iterations != 1 || motion.frameCount() < 2 || mask->size() < 2) {
    Result<QuatMotion> q = toQuatMotion(skeleton, motion);
    if (!q) return q.error();
    return filterLeeShinResampled(std::move(*q), options, fps);
  }
  Result<QuatLayout> layout = quatLayout(skeleton, motion);
  if (!layout) return layout.error();
  QuatMotion header;
  header.fps = motion.fps;
  header.name = motion.name;
  if (Status st = checkResampleRates(header, fps); !st) return st.error();
  const QuatLayout& l = *layout;
  QuatMotion out = filterAtResampledFrames(
      l, motion.frameCount(), motion.fps, *mask, fps,
      [&](int r, QuatSeries& q) {  // as toQuatMotion makes them, but for the signs
        eulerToQuaternionsAsIs(l.rotations[static_cast<size_t>(r)], motion.values.data(), motion.values.cols(),
                               motion.frameCount(), q);
      },
      [&](int f, int c) { return motion.values(f, l.channelColumns[static_cast<size_t>(c)]); });
  out.name = motion.name;
  return out;
}

}  // namespace mm
