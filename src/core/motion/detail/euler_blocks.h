// The lane loops of quaternionsToEuler (rotation_batch.h, EulerScratch): the candidates of a block of frames with
// frames in lanes, transposed by shuffles, and the choice of one frame with joints in lanes. Templates over the lane
// vector V (lanes.h), instantiated through rotation_blocks.h's WideBlocks table for SSE2, AVX2 and AVX-512; every
// width gives the bits of the one-frame quaternionToEuler. Internal to the core (mm::detail).
#pragma once

#include <cstddef>
#include <cstring>
#include <utility>
#include <vector>

#include "core/motion/detail/rotation_kernels.h"
#include "core/motion/rotation_batch.h"

namespace mm::detail {
inline namespace MODEMORPH_LANES_ISA {  // see lanes.h

// threeDofCandidates for one order of axes known when compiling (i, j, k), everything it calls inlined (flatten):
// the axes' indexing and signs folded away, the same operations on the values.
template <LaneVector V, int I, int J, int K>
MODEMORPH_LANES_TARGET __attribute__((flatten)) MaskOf<V> threeDofFixed(const V* in, V* first, V* second) {
  constexpr RotationLayout l{3, {I, J, K}, {}};
  return threeDofCandidates<V>(l, in, first, second);
}
template <LaneVector V>
using ThreeDofFn = MaskOf<V> (*)(const V*, V*, V*);
// The instance for l's axes (successive axes distinct: 12 orders).
template <LaneVector V>
MODEMORPH_LANES_TARGET ThreeDofFn<V> threeDofFor(const RotationLayout& l) {
  switch (9 * l.axis[0] + 3 * l.axis[1] + l.axis[2]) {
#define MODEMORPH_THREE_DOF(i, j, k) \
  case 9 * i + 3 * j + k:            \
    return &threeDofFixed<V, i, j, k>;
    MODEMORPH_THREE_DOF(0, 1, 0)
    MODEMORPH_THREE_DOF(0, 1, 2) MODEMORPH_THREE_DOF(0, 2, 0) MODEMORPH_THREE_DOF(0, 2, 1) MODEMORPH_THREE_DOF(1, 0, 1)
        MODEMORPH_THREE_DOF(1, 0, 2) MODEMORPH_THREE_DOF(1, 2, 0) MODEMORPH_THREE_DOF(1, 2, 1)
            MODEMORPH_THREE_DOF(2, 0, 1) MODEMORPH_THREE_DOF(2, 0, 2) MODEMORPH_THREE_DOF(2, 1, 0)
                MODEMORPH_THREE_DOF(2, 1, 2)
#undef MODEMORPH_THREE_DOF
                    default : return nullptr;  // rotationLayout refuses equal successive axes
  }
}

// fewDofAngles the same way: one axis (j unused) or two.
template <LaneVector V, int Count, int I, int J>
MODEMORPH_LANES_TARGET __attribute__((flatten)) MaskOf<V> fewDofFixed(const V* in, V* angles) {
  constexpr RotationLayout l{Count, {I, J, 0}, {}};
  return fewDofAngles<V>(l, in, angles);
}
template <LaneVector V>
using FewDofFn = MaskOf<V> (*)(const V*, V*);
template <LaneVector V>
MODEMORPH_LANES_TARGET FewDofFn<V> fewDofFor(const RotationLayout& l) {
  if (l.count == 1) {
    switch (l.axis[0]) {
      case 0:
        return &fewDofFixed<V, 1, 0, 0>;
      case 1:
        return &fewDofFixed<V, 1, 1, 0>;
      default:
        return &fewDofFixed<V, 1, 2, 0>;
    }
  }
  switch (3 * l.axis[0] + l.axis[1]) {
    case 1:
      return &fewDofFixed<V, 2, 0, 1>;
    case 2:
      return &fewDofFixed<V, 2, 0, 2>;
    case 3:
      return &fewDofFixed<V, 2, 1, 0>;
    case 5:
      return &fewDofFixed<V, 2, 1, 2>;
    case 6:
      return &fewDofFixed<V, 2, 2, 0>;
    case 7:
      return &fewDofFixed<V, 2, 2, 1>;
    default:
      return nullptr;  // rotationLayout refuses equal successive axes
  }
}

// r[i] lane t <- r[t] lane i: an N x N transpose (N = kLanesOf<V>), by shuffles.
template <LaneVector V>
MODEMORPH_LANES_TARGET inline void transposeLanes(V* r) {
  if constexpr (kLanesOf<V> == 2) {
    const V a = __builtin_shufflevector(r[0], r[1], 0, 2), b = __builtin_shufflevector(r[0], r[1], 1, 3);
    r[0] = a, r[1] = b;
  } else if constexpr (kLanesOf<V> == 4) {
    const V t0 = __builtin_shufflevector(r[0], r[1], 0, 4, 2, 6), t1 = __builtin_shufflevector(r[0], r[1], 1, 5, 3, 7);
    const V t2 = __builtin_shufflevector(r[2], r[3], 0, 4, 2, 6), t3 = __builtin_shufflevector(r[2], r[3], 1, 5, 3, 7);
    r[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5), r[1] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
    r[2] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7), r[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
  } else {
    V t[8], u[8];
    for (int i = 0; i < 8; i += 2) {  // 2 x 2 blocks
      t[i] = __builtin_shufflevector(r[i], r[i + 1], 0, 8, 2, 10, 4, 12, 6, 14);
      t[i + 1] = __builtin_shufflevector(r[i], r[i + 1], 1, 9, 3, 11, 5, 13, 7, 15);
    }
    for (int i = 0; i < 8; i += 4)  // 4 x 4 blocks of pairs
      for (int k = 0; k < 2; ++k) {
        u[i + k] = __builtin_shufflevector(t[i + k], t[i + k + 2], 0, 1, 8, 9, 4, 5, 12, 13);
        u[i + k + 2] = __builtin_shufflevector(t[i + k], t[i + k + 2], 2, 3, 10, 11, 6, 7, 14, 15);
      }
    for (int k = 0; k < 4; ++k) {  // halves
      r[k] = __builtin_shufflevector(u[k], u[k + 4], 0, 1, 2, 3, 8, 9, 10, 11);
      r[k + 4] = __builtin_shufflevector(u[k], u[k + 4], 4, 5, 6, 7, 12, 13, 14, 15);
    }
  }
}

// quaternionsToEuler's candidates of one block of kEulerBlock frames (rows[t]: the frame's first quaternion, that
// of layout r at rows[t] + 4 r) for every joint of the plan in `c`: into c.staging with frames in lanes, then
// transposed into c.block (one row of c.columns() per frame). Candidates that do not hold are NaN. The padding
// columns of c.staging must hold zeros.
template <LaneVector V>
MODEMORPH_LANES_TARGET void candidateBlocks(const std::vector<RotationLayout>& layouts, const double* const* rows,
                                            EulerScratch& c) {
  constexpr int N = kLanesOf<V>;
  constexpr double kNaN = __builtin_nan("");
  constexpr int B = kEulerBlock;
  // The quaternions transposed first (c.quats: one column of B frames per value), by N x N shuffles; the last
  // columns one by one where the row's count of values is not a multiple of N.
  const int width = 4 * static_cast<int>(layouts.size());
  double* const quats = c.quats.data();
  int col = 0;
  for (; col + N <= width; col += N)
    for (int t = 0; t < B; t += N) {
      V v[N];
      for (int i = 0; i < N; ++i) v[i] = load<V>(rows[t + i] + col);
      transposeLanes<V>(v);
      for (int i = 0; i < N; ++i) store<V>(quats + static_cast<size_t>(col + i) * B + t, v[i]);
    }
  for (; col < width; ++col)
    for (int t = 0; t < B; ++t) quats[static_cast<size_t>(col) * B + static_cast<size_t>(t)] = rows[t][col];
  double* const staging = c.staging.data();
  const int w3 = c.threeWidth;
  for (size_t jj = 0; jj < c.three.size(); ++jj) {
    const int r = c.three[jj];
    const RotationLayout& l = layouts[static_cast<size_t>(r)];
    const ThreeDofFn<V> fixed = threeDofFor<V>(l);
    for (int t = 0; t < B; t += N) {
      V in[4], first[3], second[3];
      for (int i = 0; i < 4; ++i) in[i] = load<V>(quats + static_cast<size_t>(4 * r + i) * B + t);
      const auto ok = fixed ? fixed(in, first, second) : threeDofCandidates<V>(l, in, first, second);
      first[0] = select(ok, first[0], V{} + kNaN);
      for (int s = 0; s < 3; ++s)  // (the second triple follows from the first: chooseAcross)
        store<V>(staging + (static_cast<size_t>(s * w3) + jj) * B + static_cast<size_t>(t), first[s]);
    }
  }
  for (size_t k = 0; k < c.few.size(); ++k) {
    const int r = c.few[k];
    const RotationLayout& l = layouts[static_cast<size_t>(r)];
    double* const at = staging + static_cast<size_t>(3 * w3 + c.fewLane[k]) * B;
    const FewDofFn<V> fixed = fewDofFor<V>(l);
    for (int t = 0; t < B; t += N) {
      V in[4], ang[2];
      for (int i = 0; i < 4; ++i) in[i] = load<V>(quats + static_cast<size_t>(4 * r + i) * B + t);
      const auto ok = fixed ? fixed(in, ang) : fewDofAngles<V>(l, in, ang);
      for (int s = 0; s < l.count; ++s) store<V>(at + s * B + t, select(ok, ang[s], V{} + kNaN));
    }
  }
  const int columns = c.columns();
  double* const block = c.block.data();
  for (col = 0; col < columns; col += N)
    for (int t = 0; t < B; t += N) {
      V v[N];
      for (int i = 0; i < N; ++i) v[i] = load<V>(staging + static_cast<size_t>(col + i) * B + static_cast<size_t>(t));
      transposeLanes<V>(v);
      for (int i = 0; i < N; ++i)
        store<V>(block + static_cast<size_t>(t + i) * static_cast<size_t>(columns) + col, v[i]);
    }
}

#if defined(MODEMORPH_LANES_AVX2) || defined(MODEMORPH_LANES_AVX512)
// x rounded toward zero (one instruction per AVX half).
MODEMORPH_LANES_TARGET inline Lanes4 truncateLanes(Lanes4 x) {
  return _mm256_round_pd(x, _MM_FROUND_TO_ZERO | _MM_FROUND_NO_EXC);
}
#endif
#if defined(MODEMORPH_LANES_AVX512)
MODEMORPH_LANES_TARGET inline Lanes8 truncateLanes(Lanes8 x) {  // by halves in registers (no masked intrinsic)
  const Lanes4 lo = truncateLanes(Lanes4(__builtin_shufflevector(x, x, 0, 1, 2, 3)));
  const Lanes4 hi = truncateLanes(Lanes4(__builtin_shufflevector(x, x, 4, 5, 6, 7)));
  return __builtin_shufflevector(lo, hi, 0, 1, 2, 3, 4, 5, 6, 7);
}
#endif

// roundHalfAwayKernel's result (|x| < kTwoTo51): exactly the same integer and sign, from the truncation where the
// instruction set has one (t = trunc x, one more away from zero when |x - t| >= 1/2, exact; -0.0 for (-1/2, -0]
// as there), else that kernel.
template <LaneVector V>
MODEMORPH_LANES_TARGET inline V roundHalfAwayLanes(V x) {
#if defined(MODEMORPH_LANES_AVX2) || defined(MODEMORPH_LANES_AVX512)
  if constexpr (kLanesOf < V >> 2) {
    const V t = truncateLanes(x);
    const V f = x - t;
    const auto away = flipSigns(f, signBits(f)) >= 0.5;
    return select(away, t + flipSigns(V{} + 1.0, signBits(x)), t);
  }
#endif
  return roundHalfAwayKernel<V>(x);
}

// chooseAcross for the 3-dof lanes [j, j + kLanesOf<V>); returns whether all of them are usual.
template <LaneVector V>
MODEMORPH_LANES_TARGET inline bool chooseThree(const double* cand, const double* prev, const double* proper,
                                               double* out, double* fix, int w, int j) {
  constexpr double kPi = 3.14159265358979323846;  // threeDofCandidates' pi
  V a[2][3], moved[2][3], d[2] = {};
  for (int s = 0; s < 3; ++s) a[0][s] = load<V>(cand + s * w + j);
  a[1][0] = a[0][0] + kPi;
  a[1][1] = select(reinterpret_cast<MaskOf<V>>(load<V>(proper + j)), -a[0][1], kPi - a[0][1]);
  a[1][2] = a[0][2] + kPi;
  auto usual = V{} == V{};
  for (int k = 0; k < 2; ++k)
    for (int s = 0; s < 3; ++s) {
      const V ref = load<V>(prev + s * w + j);
      const V v = (ref - a[k][s]) * kInvTwoPiAngle;
      usual = usual & (v < kTwoTo51) & (v > -kTwoTo51);
      moved[k][s] = a[k][s] + kTwoPiAngle * roundHalfAwayLanes<V>(v);
      const V e = moved[k][s] - ref;
      d[k] = d[k] + e * e;
    }
  const auto second = d[1] < d[0];
  for (int s = 0; s < 3; ++s) store<V>(out + s * w + j, select(second, moved[1][s], moved[0][s]));
  store<V>(fix + j, select(usual, V{}, V{} + 1.0));
  return all(usual);
}

// chooseAcross for the angle lanes [j, j + kLanesOf<V>) of the 1- and 2-dof joints (at 3 w in cand, prev, out; at
// w in fix); returns whether all of them are usual.
template <LaneVector V>
MODEMORPH_LANES_TARGET inline bool chooseFew(const double* cand, const double* prev, double* out, double* fix, int w,
                                             int j) {
  const V ref = load<V>(prev + 3 * w + j);
  const V a = load<V>(cand + 3 * w + j);
  const V v = (ref - a) * kInvTwoPiAngle;
  const auto usual = (v < kTwoTo51) & (v > -kTwoTo51);
  store<V>(out + 3 * w + j, a + kTwoPiAngle * roundHalfAwayLanes<V>(v));
  store<V>(fix + w + j, select(usual, V{}, V{} + 1.0));
  return all(usual);
}

// One frame of quaternionsToEuler's choice, joints in lanes: cand is the frame's row of c.block (rows 0-2 the
// first candidate triples of the 3-dof joints, threeWidth each, then fewWidth angles of the 1- and 2-dof joints;
// both widths multiples of 4), prev the previous frame's angles in the same layout; proper (threeWidth) all bits
// set for the joints whose outer and inner axes are the same. The second triples as threeDofCandidates makes them
// from the first; then chooseNearest's and settleInto's arithmetic: each angle moved next to the previous one, for
// 3 dofs the nearer triple, into out (the layout of prev). fix[lane] (threeWidth, then fewWidth) becomes 1 where
// the one-frame path must decide (a NaN candidate: not held; or beyond the arithmetic's range); returns whether
// any did. At eight lanes, a last group of four takes half a register.
template <LaneVector V>
MODEMORPH_LANES_TARGET bool chooseAcross(const double* cand, const double* prev, const double* proper, double* out,
                                         double* fix, int threeWidth, int fewWidth) {
  constexpr int N = kLanesOf<V>;
  const int w = threeWidth;
  bool usual = true;
  int j = 0;
  for (; j + N <= w; j += N) usual &= chooseThree<V>(cand, prev, proper, out, fix, w, j);
  if constexpr (N > 4)
    if (j < w) usual &= chooseThree<Lanes4>(cand, prev, proper, out, fix, w, j);
  for (j = 0; j + N <= fewWidth; j += N) usual &= chooseFew<V>(cand, prev, out, fix, w, j);
  if constexpr (N > 4)
    if (j < fewWidth) usual &= chooseFew<Lanes4>(cand, prev, out, fix, w, j);
  return !usual;
}

}  // namespace MODEMORPH_LANES_ISA
}  // namespace mm::detail
