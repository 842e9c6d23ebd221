#include "core/rotation_batch.h"

#include <algorithm>

#include "core/rotation_blocks.h"

namespace mm {

namespace detail {

// The widest lane loops this build and CPU have: AVX-512, AVX2, else SSE2 (the x86-64 baseline). All give the
// same bits (rotation_batch_test), so the choice only changes the speed.
const WideBlocks& laneBlocks() {
  static const WideBlocks chosen = [] {
    WideBlocks wide{};
#if defined(__x86_64__) && (defined(__GNUC__) || defined(__clang__))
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
  bool flipped = false;                                // whether q[f - 1] was flipped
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

void eulerToQuaternions(const std::vector<RotationLayout>& layouts, const double* values, std::ptrdiff_t stride,
                        int n, std::vector<QuatSeries>& series) {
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
  const detail::WideBlocks& wide = detail::laneBlocks();
  int f = wide.displacements(q, omega, count, 0);
  // The last frames again in one group ending at `count` (each frame's values do not depend on its group).
  if (f < count && count >= kLastRotationGroup) f = wide.displacements(q, omega, count, count - kLastRotationGroup);
  for (; f < count; ++f) {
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
  const detail::WideBlocks& wide = detail::laneBlocks();
  int i = wide.apply(q, frames, omega, b, taps, out, 0);
  if (i < m && m >= kLastRotationGroup) i = wide.apply(q, frames, omega, b, taps, out, m - kLastRotationGroup);
  for (; i < m; ++i) {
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

// The candidates of every frame of one joint (they do not depend on the previous frame): angles in six rows of
// q.size(), held one per frame.
void fillCandidates(const RotationLayout& l, const QuatSeries& q, double* angles, unsigned char* held) {
  const int n = q.size();
  for (int f = l.count > 0 ? detail::laneBlocks().candidates(l, q, angles, held) : n; f < n; ++f) {
    const size_t i = static_cast<size_t>(f);
    const double in[4] = {q.c(0)[i], q.c(1)[i], q.c(2)[i], q.c(3)[i]};
    double first[3] = {}, second[3] = {};
    held[f] = l.count == 3 ? detail::threeDofCandidates<double>(l, in, first, second)
                           : detail::fewDofAngles<double>(l, in, first);
    for (int s = 0; s < 3; ++s) angles[s * n + f] = first[s], angles[(s + 3) * n + f] = second[s];
  }
}

// Frame f's angles from its candidates and the previous frame's angles.
void chooseFrame(const RotationLayout& l, const QuatSeries& q, const double* angles, const unsigned char* held, int f,
                 const double* previous, double* row) {
  if (!held[f]) return quaternionToEuler(l, q.at(f), previous, row);
  const int n = q.size();
  double first[3], second[3];
  for (int s = 0; s < 3; ++s) first[s] = angles[s * n + f], second[s] = angles[(s + 3) * n + f];
  if (l.count == 3) detail::chooseNearest(l, first, second, previous, row);
  else detail::settleInto(l, first, previous, row);
}

}  // namespace

namespace {

constexpr int kAcrossRows = 7;  // chooseAcross's rows per frame: two candidate triples and held

}  // namespace

void quaternionsToEuler(const std::vector<RotationLayout>& layouts, const std::vector<QuatSeries>& series,
                        const double* seed, double* values, std::ptrdiff_t stride, EulerScratch& c) {
  if (series.empty()) return;
  const int n = series[0].size();
  const size_t per = static_cast<size_t>(n);
  c.angles.resize(6 * per * layouts.size());
  c.held.resize(per * layouts.size());
  std::vector<int> joints;  // the layouts with rotations, one per lane of chooseAcross
  for (size_t r = 0; r < layouts.size(); ++r) {
    if (layouts[r].count == 0) continue;
    fillCandidates(layouts[r], series[r], c.angles.data() + 6 * per * r, c.held.data() + per * r);
    joints.push_back(static_cast<int>(r));
  }
  constexpr int kWidest = 8;
  const int count = static_cast<int>(joints.size());
  const int width = (count + kWidest - 1) / kWidest * kWidest;
  // Each frame's chooseAcross rows are gathered from the joints' candidate rows just before use: row 3 k + s of
  // lane jj reads source[(3 k + s) width + jj][f] (zeros beyond a joint's dofs and in the padding lanes; the
  // first triple again as the second for fewer than three dofs), row 6 held[jj][f].
  c.state.resize((kAcrossRows + 7) * static_cast<size_t>(width));
  c.zeros.assign(per, 0.0);
  c.ones.assign(per, 1);
  c.sources.assign(6 * static_cast<size_t>(width), c.zeros.data());
  c.heldOf.assign(static_cast<size_t>(width), c.ones.data());
  c.pairs.clear();  // (index in chooseAcross's rows, column in a frame row) of every angle
  for (int jj = 0; jj < count; ++jj) {
    const size_t r = static_cast<size_t>(joints[static_cast<size_t>(jj)]);
    const RotationLayout& l = layouts[r];
    const double* angles = c.angles.data() + 6 * per * r;
    for (int k = 0; k < 2; ++k)
      for (int s = 0; s < l.count; ++s)
        c.sources[static_cast<size_t>((3 * k + s) * width + jj)] = angles + ((l.count == 3 ? 3 * k : 0) + s) * n;
    c.heldOf[static_cast<size_t>(jj)] = c.held.data() + per * r;
    for (int s = 0; s < l.count; ++s) c.pairs.push_back({s * width + jj, l.column[static_cast<size_t>(s)]});
  }
  double* cur = c.state.data() + 7 * width;
  auto gatherFrame = [&](int f) {
    for (size_t i = 0; i < c.sources.size(); ++i) cur[i] = c.sources[i][f];
    for (int jj = 0; jj < width; ++jj) cur[6 * width + jj] = c.heldOf[static_cast<size_t>(jj)][f] ? 1.0 : 0.0;
  };
  double* prev = c.state.data();
  double* out = prev + 3 * width;
  double* fix = out + 3 * width;
  auto oneAtATime = [&](int jj, int f, const double* previous, double* row) {
    const size_t r = static_cast<size_t>(joints[static_cast<size_t>(jj)]);
    chooseFrame(layouts[r], series[r], c.angles.data() + 6 * per * r, c.held.data() + per * r, f, previous, row);
  };
  for (int f = 0; f < n; ++f) {
    double* row = values + f * stride;
    const double* previous = f > 0 ? row - stride : seed;
    if (!previous) {  // no reference: every joint one at a time (wrapped into [-pi, pi])
      for (int jj = 0; jj < count; ++jj) oneAtATime(jj, f, nullptr, row);
      for (const auto& [at, column] : c.pairs) out[at] = row[column];
      std::swap(prev, out);
      continue;
    }
    if (f == 0)
      for (const auto& [at, column] : c.pairs) prev[at] = seed[column];
    gatherFrame(f);
    const bool any = detail::laneBlocks().across(cur, prev, out, fix, width);
    for (const auto& [at, column] : c.pairs) row[column] = out[at];
    if (any) {
      for (int jj = 0; jj < count; ++jj) {
        if (fix[jj] == 0.0) continue;
        oneAtATime(jj, f, previous, row);
        const RotationLayout& l = layouts[static_cast<size_t>(joints[static_cast<size_t>(jj)])];
        for (int s = 0; s < l.count; ++s) out[s * width + jj] = row[l.column[static_cast<size_t>(s)]];
      }
    }
    std::swap(prev, out);  // the reference of the next frame
  }
}

}  // namespace mm
