#include "core/motion/rotation_batch.h"

#include <algorithm>
#include <bit>
#include <cstdint>

#include "core/motion/detail/rotation_blocks.h"
#include "core/simd/config.h"

namespace mm {

namespace detail {

// The widest lane loops this build and CPU have: AVX-512, AVX2, else SSE2 (the x86-64 baseline). All give the
// same bits (rotation_batch_test), so the choice only changes the speed. Asked for only when kSimd: the scalar
// build (MODEMORPH_SIMD=OFF) runs every batch frame by frame.
const WideBlocks& laneBlocks() {
  static const WideBlocks chosen = [] {
#if defined(MODEMORPH_SIMD_WIDE)
    WideBlocks wide{};
    if (__builtin_cpu_supports("avx512f") && avx512Blocks(wide)) return wide;
    if (__builtin_cpu_supports("avx2") && avx2Blocks(wide)) return wide;
#endif
    return WideBlocks{&eulerBlocks<Lanes>, &displacementBlocks<Lanes>, &applyBlocks<Lanes>, &candidateBlocks<Lanes>,
                      &chooseAcross<Lanes>};
  }();
  return chosen;
}

}  // namespace detail

namespace {

// The widest lane group (AVX-512): a range's last frames are done again as one group ending at its end.
constexpr int kLastRotationGroup = 8;

// The sign flips of toQuatMotion: q[f] . q[f - 1] >= 0, in the order of Eigen's SSE2 dot over (x, y, z, w). The
// dot is taken with the unflipped neighbour (flipping it only negates the dot, exactly), so that the arithmetic
// of one frame does not wait for the previous frame's flip.
void alignOverTime(QuatSeries& q) {
  const int n = q.size();
  if (n < 2) return;
  double* w = q.c(0);
  double* x = q.c(1);
  double* y = q.c(2);
  double* z = q.c(3);
  double pw = w[0], px = x[0], py = y[0], pz = z[0];  // q[f - 1] as it came
  bool flipped = false;                               // whether q[f - 1] was flipped
  for (int f = 1; f < n; ++f) {
    const double cw = w[f], cx = x[f], cy = y[f], cz = z[f];
    const double d = (cx * px + cz * pz) + (cy * py + cw * pw);
    flipped = flipped ? d > 0.0 : d < 0.0;
    if (flipped) w[f] = -cw, x[f] = -cx, y[f] = -cy, z[f] = -cz;
    pw = cw, px = cx, py = cy, pz = cz;
  }
}

// Frames [from, to) of one joint, without the sign alignment.
void eulerRange(const RotationLayout& l, const double* values, std::ptrdiff_t stride, int from, int to, QuatSeries& q) {
  double* const out[4] = {q.c(0) + from, q.c(1) + from, q.c(2) + from, q.c(3) + from};
  const double* rows = values + from * stride;
  if constexpr (!detail::kSimd) {
    for (int f = from; f < to; ++f) q.set(f, eulerToQuaternion(l, values + f * stride));
    return;
  }
  const detail::WideBlocks& wide = detail::laneBlocks();
  int done = l.count > 0 ? wide.euler(l, rows, stride, to - from, out) : 0;
  // The frames left (fewer than a group, unless a block stopped early) again in one group ending at `to`.
  if (l.count > 0 && done < to - from && to - from - done < kLastRotationGroup && to - from >= kLastRotationGroup) {
    const int last = to - from - kLastRotationGroup;
    double* const tail[4] = {out[0] + last, out[1] + last, out[2] + last, out[3] + last};
    if (wide.euler(l, rows + last * stride, stride, kLastRotationGroup, tail) == kLastRotationGroup) done = to - from;
  }
  for (int f = from + done; f < to; ++f) q.set(f, eulerToQuaternion(l, values + f * stride));
}

}  // namespace

void eulerToQuaternions(const std::vector<RotationLayout>& layouts, const double* values, std::ptrdiff_t stride, int n,
                        std::vector<QuatSeries>& series) {
  constexpr int kChunk = 64;  // frames: 64 rows of a 62-value clip are 31 KB, within the first-level cache
  series.resize(layouts.size());
  for (QuatSeries& q : series) q.resize(n);
  // The rows are read once, here, and each joint takes a few values of each: without help the first joint to
  // touch a cache line waits for memory. So the next chunk's rows are asked for while this one is converted.
  auto prefetch = [&](int from, int to) {
    const char* end = reinterpret_cast<const char*>(values + static_cast<std::ptrdiff_t>(to) * stride);
    const char* p = reinterpret_cast<const char*>(values + static_cast<std::ptrdiff_t>(from) * stride);
    for (; p < end; p += 64) __builtin_prefetch(p);
  };
  prefetch(0, std::min(n, kChunk));
  for (int from = 0; from < n; from += kChunk) {
    prefetch(std::min(n, from + kChunk), std::min(n, from + 2 * kChunk));
    for (size_t r = 0; r < layouts.size(); ++r)
      eulerRange(layouts[r], values, stride, from, std::min(n, from + kChunk), series[r]);
  }
  for (QuatSeries& q : series) alignOverTime(q);
}

void displacementLogs(const QuatSeries& q, VectorSeries& omega) {
  const int count = q.size() > 0 ? q.size() - 1 : 0;
  for (std::vector<double>& v : omega) v.resize(static_cast<size_t>(count));
  int f = 0;
  if constexpr (detail::kSimd) {
    const detail::WideBlocks& wide = detail::laneBlocks();
    f = wide.displacements(q, omega, count, 0);
    // The last frames again in one group ending at `count` (each frame's values do not depend on its group).
    if (f < count && count >= kLastRotationGroup) f = wide.displacements(q, omega, count, count - kLastRotationGroup);
  }
  for (; f < count; ++f) {  // the plain twin: the frames no lane group took (all of them without kSimd)
    double a[4], b[4], d[4];
    for (int i = 0; i < 4; ++i) {
      a[i] = (i == 0 ? 1.0 : -1.0) * q.c(i)[static_cast<size_t>(f)];
      b[i] = q.c(i)[static_cast<size_t>(f + 1)];
    }
    detail::productKernel<double>(a, b, d);
    const Eigen::Vector3d o = logMap(Eigen::Quaterniond(d[0], d[1], d[2], d[3]));
    for (int i = 0; i < 3; ++i) omega[static_cast<size_t>(i)][static_cast<size_t>(f)] = o[i];
  }
}

void eulerToQuaternionsAsIs(const RotationLayout& l, const double* values, std::ptrdiff_t stride, int n,
                            QuatSeries& q) {
  q.resize(n);
  eulerRange(l, values, stride, 0, n, q);
}

void applyTapDisplacements(const QuatSeries& q, const std::vector<int>& frames, const VectorSeries& omega,
                           const std::vector<double>& b, const std::vector<std::vector<int>>& taps, QuatSeries& out) {
  const int m = static_cast<int>(frames.size());
  out.resize(m);
  int i = 0;
  if constexpr (detail::kSimd) {
    const detail::WideBlocks& wide = detail::laneBlocks();
    i = wide.apply(q, frames, omega, b, taps, out, 0);
    if (i < m && m >= kLastRotationGroup) i = wide.apply(q, frames, omega, b, taps, out, m - kLastRotationGroup);
  }
  for (; i < m; ++i) {  // the plain twin: the frames no lane group took (all of them without kSimd)
    const size_t s = static_cast<size_t>(i);
    Eigen::Vector3d v = Eigen::Vector3d::Zero();
    for (size_t t = 0; t < taps.size(); ++t)
      for (int k = 0; k < 3; ++k) v[k] += b[t] * omega[static_cast<size_t>(k)][static_cast<size_t>(taps[t][s])];
    const Eigen::Quaterniond x = expMap(v);
    const double e[4] = {x.w(), x.x(), x.y(), x.z()};
    double a[4], r[4];
    for (int k = 0; k < 4; ++k) a[k] = q.c(k)[static_cast<size_t>(frames[s])];
    detail::productKernel<double>(a, e, r);
    detail::normalizeKernel<double>(r);
    for (int k = 0; k < 4; ++k) out.c(k)[s] = r[k];
  }
}

namespace {

// The lanes of quaternionsToEuler for these layouts (EulerScratch): 3-dof joints one lane each, the angles of the
// others one lane each, both padded to whole blocks.
void planEuler(const std::vector<RotationLayout>& layouts, EulerScratch& c) {
  c.three.clear();
  c.few.clear();
  c.fewLane.clear();
  c.three.reserve(layouts.size());
  c.few.reserve(layouts.size());
  c.fewLane.reserve(layouts.size());
  c.pairs.reserve(3 * layouts.size());
  int angles = 0;
  for (size_t r = 0; r < layouts.size(); ++r) {
    if (layouts[r].count == 3) c.three.push_back(static_cast<int>(r));
    if (layouts[r].count == 1 || layouts[r].count == 2) {
      c.few.push_back(static_cast<int>(r));
      c.fewLane.push_back(angles);
      angles += layouts[r].count;
    }
  }
  // Lanes in groups of four (chooseAcross), the columns in groups of eight (the transposes of candidateBlocks).
  const auto whole = [](int lanes) { return (lanes + 3) / 4 * 4; };
  c.threeWidth = whole(static_cast<int>(c.three.size()));
  c.fewWidth = whole(angles);
  if ((3 * c.threeWidth + c.fewWidth) % kEulerBlock != 0) c.fewWidth += 4;
  const int w = c.threeWidth;
  c.laneJoint.assign(static_cast<size_t>(w + c.fewWidth), -1);
  c.pairs.clear();
  for (size_t jj = 0; jj < c.three.size(); ++jj) {
    const RotationLayout& l = layouts[static_cast<size_t>(c.three[jj])];
    c.laneJoint[jj] = c.three[jj];
    for (int s = 0; s < 3; ++s) c.pairs.push_back({s * w + static_cast<int>(jj), l.column[static_cast<size_t>(s)]});
  }
  for (size_t k = 0; k < c.few.size(); ++k) {
    const RotationLayout& l = layouts[static_cast<size_t>(c.few[k])];
    for (int s = 0; s < l.count; ++s) {
      c.laneJoint[static_cast<size_t>(w + c.fewLane[k] + s)] = c.few[k];
      c.pairs.push_back({3 * w + c.fewLane[k] + s, l.column[static_cast<size_t>(s)]});
    }
  }
  c.staging.assign(static_cast<size_t>(c.columns()) * kEulerBlock, 0.0);  // padding columns stay zero
  c.block.resize(static_cast<size_t>(c.columns()) * kEulerBlock);
  c.quats.resize(4 * layouts.size() * kEulerBlock);
  c.state.assign(2 * static_cast<size_t>(c.columns()) + static_cast<size_t>(2 * w + c.fewWidth), 0.0);
  double* const proper = c.state.data() + 2 * c.columns() + w + c.fewWidth;
  for (size_t jj = 0; jj < c.three.size(); ++jj) {
    const RotationLayout& l = layouts[static_cast<size_t>(c.three[jj])];
    if (l.axis[0] == l.axis[2]) proper[jj] = std::bit_cast<double>(~std::uint64_t{0});
  }
}

Eigen::Quaterniond quatAt(const double* p) { return Eigen::Quaterniond(p[0], p[1], p[2], p[3]); }

}  // namespace

void quaternionsToEulerFrames(const std::vector<RotationLayout>& layouts, const double* quats,
                              std::ptrdiff_t quatStride, int n, const double* seed, double* values,
                              std::ptrdiff_t stride) {
  for (int f = 0; f < n; ++f) {
    double* row = values + f * stride;
    const double* previous = f > 0 ? row - stride : seed;
    for (size_t r = 0; r < layouts.size(); ++r)
      quaternionToEuler(layouts[r], quatAt(quats + f * quatStride + 4 * static_cast<std::ptrdiff_t>(r)), previous, row);
  }
}

void quaternionsToEuler(const std::vector<RotationLayout>& layouts, const double* quats, std::ptrdiff_t quatStride,
                        int n, const double* seed, double* values, std::ptrdiff_t stride, EulerScratch& c) {
  if (n <= 0) return;
  if constexpr (!detail::kSimd) {
    quaternionsToEulerFrames(layouts, quats, quatStride, n, seed, values, stride);
    return;
  }
  // Each block reads its rows once: they are asked for ahead, the first two blocks' while the plan is made, then
  // each time the block two on.
  auto prefetchBlock = [&](int first) {
    if (first >= n) return;
    const char* p = reinterpret_cast<const char*>(quats + first * quatStride);
    const char* end = reinterpret_cast<const char*>(quats + std::min(n, first + kEulerBlock) * quatStride);
    for (; p < end; p += 64) __builtin_prefetch(p);
  };
  prefetchBlock(0);
  prefetchBlock(kEulerBlock);
  planEuler(layouts, c);
  const int columns = c.columns();
  double* prev = c.state.data();
  double* out = prev + columns;
  double* const fix = out + columns;
  const double* const proper = fix + c.threeWidth + c.fewWidth;
  if (seed)
    for (const auto& [at, column] : c.pairs) prev[at] = seed[column];
  const detail::WideBlocks& wide = detail::laneBlocks();
  const int lanes = c.threeWidth + c.fewWidth;
  for (int from = 0; from < n; from += kEulerBlock) {
    const double* rows[kEulerBlock];  // the last block repeats the last frame
    for (int t = 0; t < kEulerBlock; ++t) rows[t] = quats + std::min(from + t, n - 1) * quatStride;
    prefetchBlock(from + 2 * kEulerBlock);
    wide.candidates(layouts, rows, c);
    for (int t = 0; t < kEulerBlock && from + t < n; ++t) {
      const int f = from + t;
      double* row = values + f * stride;
      const double* previous = f > 0 ? row - stride : seed;
      if (!previous) {  // no reference: every joint one at a time (wrapped into [-pi, pi])
        for (size_t r = 0; r < layouts.size(); ++r)
          quaternionToEuler(layouts[r], quatAt(rows[t] + 4 * r), nullptr, row);
      } else {
        const bool any = wide.across(c.block.data() + t * columns, prev, proper, out, fix, c.threeWidth, c.fewWidth);
        for (const auto& [at, column] : c.pairs) row[column] = out[at];
        if (!any) {
          std::swap(prev, out);  // the reference of the next frame
          continue;
        }
        int done = -1;  // a joint's angle lanes are side by side: each joint once
        for (int lane = 0; lane < lanes; ++lane) {
          const int r = c.laneJoint[static_cast<size_t>(lane)];
          if (fix[lane] == 0.0 || r < 0 || r == done) continue;
          quaternionToEuler(layouts[static_cast<size_t>(r)], quatAt(rows[t] + 4 * r), previous, row);
          done = r;
        }
      }
      for (const auto& [at, column] : c.pairs) out[at] = row[column];
      std::swap(prev, out);
    }
  }
}

}  // namespace mm
