// The lane loops of rotation_batch.h over whole blocks of frames, as templates over the lane vector V (lanes.h):
// instantiated for SSE2 in rotation_batch.cpp and for AVX2 / AVX-512 in rotation_batch_avx2.cpp / _avx512.cpp,
// which are compiled for those. Each returns the first frame it did not do; the caller does the rest one frame at a
// time, with the scalar instances of the same kernels. Internal to the core (mm::detail).
#pragma once

#include "core/motion/detail/euler_blocks.h"  // candidateBlocks, chooseAcross
#include "core/motion/detail/rotation_kernels.h"
#include "core/motion/rotation_batch.h"

namespace mm::detail {

// The lane loops compiled for AVX2 and AVX-512 (false where this build or CPU has none: then nothing is done).
struct WideBlocks {
  int (*euler)(const RotationLayout&, const double*, std::ptrdiff_t, int, double* const[4]);
  int (*displacements)(const QuatSeries&, VectorSeries&, int, int);
  int (*apply)(const QuatSeries&, const std::vector<int>&, const VectorSeries&, const std::vector<double>&,
               const std::vector<std::vector<int>>&, QuatSeries&, int);
  void (*candidates)(const std::vector<RotationLayout>&, const double* const*, EulerScratch&);
  bool (*across)(const double*, const double*, const double*, double*, double*, int, int);
};
bool avx2Blocks(WideBlocks& out);
bool avx512Blocks(WideBlocks& out);

inline namespace MODEMORPH_LANES_ISA {  // see lanes.h

// The loop for one layout whose count and axes are known when compiling (Count, A0-A2), everything inlined
// (flatten): the axes' indexing folded away, the same operations on the values. The columns come from `columns`.
template <LaneVector V, int Count, int A0, int A1, int A2>
MODEMORPH_LANES_TARGET __attribute__((flatten)) int eulerBlocksFixed(const RotationLayout& columns,
                                                                     const double* values, std::ptrdiff_t stride, int n,
                                                                     double* const q[4]) {
  constexpr RotationLayout l{Count, {A0, A1, A2}, {}};
  constexpr int N = kLanesOf<V>;
  int f = 0;
  for (; f + N <= n; f += N) {
    const double* row = values + f * stride;
    V a[3] = {};
    bool inRange = true;
    for (int s = 0; s < Count; ++s) {
      a[s] = gather<V>(row + columns.column[static_cast<size_t>(s)], stride);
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
MODEMORPH_LANES_TARGET int eulerBlocks(const RotationLayout& l, const double* values, std::ptrdiff_t stride, int n,
                                       double* const q[4]) {
  if (l.count == 3) {
    switch (9 * l.axis[0] + 3 * l.axis[1] + l.axis[2]) {
#define MODEMORPH_EULER_THREE(i, j, k) \
  case 9 * i + 3 * j + k:              \
    return eulerBlocksFixed<V, 3, i, j, k>(l, values, stride, n, q);
      MODEMORPH_EULER_THREE(0, 1, 0)
      MODEMORPH_EULER_THREE(0, 1, 2) MODEMORPH_EULER_THREE(0, 2, 0) MODEMORPH_EULER_THREE(0, 2, 1)
          MODEMORPH_EULER_THREE(1, 0, 1) MODEMORPH_EULER_THREE(1, 0, 2) MODEMORPH_EULER_THREE(1, 2, 0)
              MODEMORPH_EULER_THREE(1, 2, 1) MODEMORPH_EULER_THREE(2, 0, 1) MODEMORPH_EULER_THREE(2, 0, 2)
                  MODEMORPH_EULER_THREE(2, 1, 0) MODEMORPH_EULER_THREE(2, 1, 2)
#undef MODEMORPH_EULER_THREE
                      default
          : return 0;  // rotationLayout refuses equal successive axes (the caller converts one at a time)
    }
  }
  if (l.count == 2) {
    switch (3 * l.axis[0] + l.axis[1]) {
      case 1:
        return eulerBlocksFixed<V, 2, 0, 1, 0>(l, values, stride, n, q);
      case 2:
        return eulerBlocksFixed<V, 2, 0, 2, 0>(l, values, stride, n, q);
      case 3:
        return eulerBlocksFixed<V, 2, 1, 0, 0>(l, values, stride, n, q);
      case 5:
        return eulerBlocksFixed<V, 2, 1, 2, 0>(l, values, stride, n, q);
      case 6:
        return eulerBlocksFixed<V, 2, 2, 0, 0>(l, values, stride, n, q);
      case 7:
        return eulerBlocksFixed<V, 2, 2, 1, 0>(l, values, stride, n, q);
      default:
        return 0;
    }
  }
  if (l.count == 1) {
    switch (l.axis[0]) {
      case 0:
        return eulerBlocksFixed<V, 1, 0, 0, 0>(l, values, stride, n, q);
      case 1:
        return eulerBlocksFixed<V, 1, 1, 0, 0>(l, values, stride, n, q);
      default:
        return eulerBlocksFixed<V, 1, 2, 0, 0>(l, values, stride, n, q);
    }
  }
  return 0;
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
      for (int k = 0; k < 3; ++k)
        t[k] = t[k] + b[j] * gather<V>(omega[static_cast<size_t>(k)].data(), taps[j].data() + i);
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

}  // namespace MODEMORPH_LANES_ISA
}  // namespace mm::detail
