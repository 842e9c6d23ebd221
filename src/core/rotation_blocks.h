// The lane loops of rotation_batch.h over whole blocks of frames, as templates over the lane vector V (lanes.h):
// instantiated for SSE2 in rotation_batch.cpp and for AVX2 / AVX-512 in rotation_batch_avx2.cpp / _avx512.cpp,
// which are compiled for those. Each returns the first frame it did not do; the caller does the rest one frame at a
// time, with the scalar instances of the same kernels. Internal to the core (mm::detail).
#pragma once

#include "core/rotation_batch.h"
#include "core/rotation_kernels.h"

namespace mm::detail {

// The same four loops compiled for AVX2 and AVX-512 (false where this build or CPU has none: then nothing is done).
struct WideBlocks {
  int (*euler)(const RotationLayout&, const double*, std::ptrdiff_t, int, double* const[4]);
  int (*displacements)(const QuatSeries&, VectorSeries&, int, int);
  int (*apply)(const QuatSeries&, const std::vector<int>&, const VectorSeries&, const std::vector<double>&,
               const std::vector<std::vector<int>>&, QuatSeries&, int);
  int (*candidates)(const RotationLayout&, const QuatSeries&, double*, unsigned char*);
  bool (*across)(const double*, const double*, double*, double*, int);
};
bool avx2Blocks(WideBlocks& out);
bool avx512Blocks(WideBlocks& out);

inline namespace MODEMORPH_LANES_ISA {  // see lanes.h


template <LaneVector V>
MODEMORPH_LANES_TARGET int eulerBlocks(const RotationLayout& l, const double* values, std::ptrdiff_t stride, int n,
                                       double* const q[4]) {
  constexpr int N = kLanesOf<V>;
  int f = 0;
  for (; f + N <= n; f += N) {
    const double* row = values + f * stride;
    V a[3];
    bool inRange = true;
    for (int s = 0; s < l.count; ++s) {
      a[s] = gather<V>(row + l.column[static_cast<size_t>(s)], stride);
      const V h = 0.5 * a[s];
      inRange &= all((h < 1e6) & (h > -1e6));  // sinCos's own range (beyond it: the library)
    }
    if (!inRange) break;
    V out[4];
    eulerQuaternionKernel<V>(l, a, out);
    for (int i = 0; i < 4; ++i) store<V>(q[i] + f, out[i]);
  }
  return f;
}

template <LaneVector V>
MODEMORPH_LANES_TARGET int displacementBlocks(const QuatSeries& q, VectorSeries& omega, int count, int from) {
  constexpr int N = kLanesOf<V>;
  int f = from;
  for (; f + N <= count; f += N) {
    V a[4], b[4], d[4], v[3];
    for (int i = 0; i < 4; ++i) {
      a[i] = load<V>(q.c(i) + f);
      b[i] = load<V>(q.c(i) + f + 1);
    }
    for (int i = 1; i < 4; ++i) a[i] = -a[i];  // the conjugate
    productKernel<V>(a, b, d);
    if (all(logSeriesApplies<V>(d))) {
      logSeriesKernel<V>(d, v);
      for (int i = 0; i < 3; ++i) store<V>(omega[static_cast<size_t>(i)].data() + f, v[i]);
      continue;
    }
    for (int lane = 0; lane < N; ++lane) {
      const Eigen::Vector3d o = logMap(Eigen::Quaterniond(d[0][lane], d[1][lane], d[2][lane], d[3][lane]));
      for (int i = 0; i < 3; ++i) omega[static_cast<size_t>(i)][static_cast<size_t>(f + lane)] = o[i];
    }
  }
  return f;
}

template <LaneVector V>
MODEMORPH_LANES_TARGET int applyBlocks(const QuatSeries& q, const std::vector<int>& frames, const VectorSeries& omega,
                                       const std::vector<double>& b, const std::vector<std::vector<int>>& taps,
                                       QuatSeries& out, int from) {
  constexpr int N = kLanesOf<V>;
  const int m = static_cast<int>(frames.size());
  int i = from;
  for (; i + N <= m; i += N) {
    V a[4], e[4] = {}, r[4], t[3] = {};
    for (int k = 0; k < 4; ++k) a[k] = gather<V>(q.c(k), frames.data() + i);
    for (size_t j = 0; j < taps.size(); ++j)
      for (int k = 0; k < 3; ++k) t[k] = t[k] + b[j] * gather<V>(omega[static_cast<size_t>(k)].data(), taps[j].data() + i);
    if (all(expSeriesApplies<V>(t))) {
      expSeriesKernel<V>(t, e);
    } else {
      for (int lane = 0; lane < N; ++lane) {
        const Eigen::Quaterniond x = expMap(Eigen::Vector3d(t[0][lane], t[1][lane], t[2][lane]));
        e[0][lane] = x.w(), e[1][lane] = x.x(), e[2][lane] = x.y(), e[3][lane] = x.z();
      }
    }
    productKernel<V>(a, e, r);
    normalizeKernel<V>(r);
    for (int k = 0; k < 4; ++k) store<V>(out.c(k) + i, r[k]);
  }
  return i;
}

template <LaneVector V>
// angles: six rows of q.size() (candidate s of frame f at s * q.size() + f); held: one per frame.
MODEMORPH_LANES_TARGET int candidateBlocks(const RotationLayout& l, const QuatSeries& q, double* angles,
                                           unsigned char* held) {
  constexpr int N = kLanesOf<V>;
  const int n = q.size();
  int f = 0;
  for (; f + N <= n; f += N) {
    V in[4], first[3], second[3];
    for (int i = 0; i < 4; ++i) in[i] = load<V>(q.c(i) + f);
    if (l.count < 3) {
      const auto ok = fewDofAngles<V>(l, in, first);
      for (int s = 0; s < 2; ++s) store<V>(angles + s * n + f, first[s]);
      for (int lane = 0; lane < N; ++lane) held[f + lane] = ok[lane] != 0;
      continue;
    }
    const auto ok = threeDofCandidates<V>(l, in, first, second);
    for (int s = 0; s < 3; ++s) {
      store<V>(angles + s * n + f, first[s]);
      store<V>(angles + (s + 3) * n + f, second[s]);
    }
    for (int lane = 0; lane < N; ++lane) held[f + lane] = ok[lane] != 0;
  }
  return f;
}

// One frame of quaternionsToEuler's choice for many joints at once, one joint per lane (`joints`, a multiple of
// the width, values per row): cand holds rows 0-2 the first candidate triple, 3-5 the second (a copy of the first
// for fewer than three dofs, zeros beyond a joint's dofs), 6 held (1 or 0); prev the previous frame's angles
// (rows 0-2). chooseNearest's and settleInto's arithmetic: each angle moved next to the previous one, then the
// nearer triple, into out (rows 0-2). fix[j] becomes 1 where the one-frame path must decide (not held, or beyond
// the arithmetic's range); returns whether any did.
template <class V>
MODEMORPH_LANES_TARGET bool chooseAcross(const double* cand, const double* prev, double* out, double* fix, int joints) {
  constexpr int N = kWidth<V>;
  bool any = false;
  for (int j = 0; j < joints; j += N) {
    V moved[2][3], d[2] = {};
    auto usual = V{} == V{};
    for (int k = 0; k < 2; ++k)
      for (int s = 0; s < 3; ++s) {
        const V ref = loadAt<V>(prev + s * joints + j);
        const V a = loadAt<V>(cand + (3 * k + s) * joints + j);
        const V v = (ref - a) * kInvTwoPiAngle;
        usual = usual & (v < kTwoTo51) & (v > -kTwoTo51);
        moved[k][s] = a + kTwoPiAngle * roundHalfAwayKernel<V>(v);
        const V e = moved[k][s] - ref;
        d[k] = d[k] + e * e;
      }
    const auto second = d[1] < d[0];
    for (int s = 0; s < 3; ++s) storeAt<V>(out + s * joints + j, select(second, moved[1][s], moved[0][s]));
    const auto ok = usual & (loadAt<V>(cand + 6 * joints + j) != 0.0);
    storeAt<V>(fix + j, select(ok, V{}, V{} + 1.0));
    any = any || !all(ok);
  }
  return any;
}

}  // namespace MODEMORPH_LANES_ISA
}  // namespace mm::detail
