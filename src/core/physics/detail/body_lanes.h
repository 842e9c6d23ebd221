// The lane loops of body_batch.h, as templates over V = double or a lane vector (lanes.h): instantiated for SSE2
// in body_batch.cpp and for AVX-512 in body_batch_avx512.cpp. Each returns the first frame it did not do; the
// caller does the rest with V = double. Internal to the core (mm::detail).
#pragma once

#include <cstddef>

#include "core/motion/rotations.h"
#include "core/physics/detail/body_batch.h"
#include "core/simd/lane_math.h"
#include "core/simd/lanes.h"

namespace mm::detail {
inline namespace MODEMORPH_LANES_ISA {  // see lanes.h

// sinCos of every lane, the library's beyond the kernel's range (as mm::sinCos).
template <class V>
MODEMORPH_LANES_TARGET inline void sinCosLanes(V x, V& s, V& c) {
  if constexpr (kIsLanes<V>) {
    if (all((x < 1e6) & (x > -1e6))) return sinCosKernel<V>(x, s, c);
    double sl[kLanesOf<V>], cl[kLanesOf<V>];
    for (int k = 0; k < kLanesOf<V>; ++k) mm::sinCos(x[k], sl[k], cl[k]);
    s = load<V>(sl), c = load<V>(cl);
  } else {
    mm::sinCos(x, s, c);
  }
}

// Masks of V = double (bool, or int from &) and of lanes alike.
template <class V, class M>
MODEMORPH_LANES_TARGET inline bool laneOf(M m, int k) {
  if constexpr (kIsLanes<V>) return m[k] != 0;
  else return (static_cast<void>(k), m != 0);
}
template <class V, class M>
MODEMORPH_LANES_TARGET inline bool allLanes(M m) {
  if constexpr (kIsLanes<V>) return all(m);
  else return m != 0;
}
template <class V, class M>
MODEMORPH_LANES_TARGET inline bool anyLane(M m) {
  for (int k = 0; k < kWidth<V>; ++k)
    if (laneOf<V>(m, k)) return true;
  return false;
}

// The posed joints of N frames (rows of `rows`, `stride` apart) into scratch: joint i at scratch + i * 15 N, its
// W = R C (BatchJoint) at rows 3 r + c, the origin at rows 9-11, the tip at rows 12-14 (N values each). The
// rotation channels M are applied as axis rotations on the columns of W, as poseJoint does.
template <class V>
MODEMORPH_LANES_TARGET void poseKernel(const BodyBatchPlan& plan, const double* rows, std::ptrdiff_t stride,
                                       double* scratch) {
  constexpr int N = kWidth<V>;
  for (const int i : plan.posed) {
    const BatchJoint& j = plan.joints[static_cast<size_t>(i)];
    V local[3], w[3][3], origin[3];
    for (int r = 0; r < 3; ++r) local[r] = V{} + j.offset[r];
    if (j.translated) {
      V t[3];
      for (int a = 0; a < 3; ++a) {
        const int col = j.plan.translationColumn[static_cast<size_t>(a)];
        t[a] = col >= 0 ? gatherAt<V>(rows + col, stride) : V{};
      }
      for (int r = 0; r < 3; ++r)
        local[r] += j.translation(r, 0) * t[0] + j.translation(r, 1) * t[1] + j.translation(r, 2) * t[2];
    }
    if (j.parent < 0) {
      for (int r = 0; r < 3; ++r) {
        origin[r] = local[r];
        for (int c = 0; c < 3; ++c) w[r][c] = V{} + j.fromParent(r, c);
      }
    } else {
      const double* p = scratch + static_cast<std::ptrdiff_t>(j.parent) * kJointScratch * N;
      if (j.parentLengthColumn >= 0) {
        const V lp = gatherAt<V>(rows + j.parentLengthColumn, stride);
        for (int r = 0; r < 3; ++r) local[r] += j.parentDir[r] * lp;
      }
      V pw[3][3];
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) pw[r][c] = loadAt<V>(p + (3 * r + c) * N);
      for (int r = 0; r < 3; ++r) {
        for (int c = 0; c < 3; ++c)
          w[r][c] = pw[r][0] * j.fromParent(0, c) + pw[r][1] * j.fromParent(1, c) + pw[r][2] * j.fromParent(2, c);
        origin[r] = loadAt<V>(p + (9 + r) * N) + (pw[r][0] * local[0] + pw[r][1] * local[1] + pw[r][2] * local[2]);
      }
    }
    for (int k = 0; k < j.plan.rotations; ++k) {
      const int axis = j.plan.rotationAxis[static_cast<size_t>(k)], a = (axis + 1) % 3, b = (axis + 2) % 3;
      V sn{}, cs{};
      sinCosLanes<V>(gatherAt<V>(rows + j.plan.rotationColumn[static_cast<size_t>(k)], stride), sn, cs);
      for (int r = 0; r < 3; ++r) {
        const V cp = w[r][a], cq = w[r][b];
        w[r][a] = cs * cp + sn * cq;
        w[r][b] = cs * cq - sn * cp;
      }
    }
    double* out = scratch + static_cast<std::ptrdiff_t>(i) * kJointScratch * N;
    for (int r = 0; r < 3; ++r)
      for (int c = 0; c < 3; ++c) storeAt<V>(out + (3 * r + c) * N, w[r][c]);
    V tv[3];
    if (j.plan.lengthColumn >= 0) {
      const V l = gatherAt<V>(rows + j.plan.lengthColumn, stride);
      for (int r = 0; r < 3; ++r) tv[r] = j.tip[r] + j.tipDir[r] * l;
    } else {
      for (int r = 0; r < 3; ++r) tv[r] = V{} + j.tip[r];
    }
    for (int r = 0; r < 3; ++r) {
      storeAt<V>(out + (9 + r) * N, origin[r]);
      storeAt<V>(out + (12 + r) * N, origin[r] + (w[r][0] * tv[0] + w[r][1] * tv[1] + w[r][2] * tv[2]));
    }
  }
}

template <class V>
MODEMORPH_LANES_TARGET inline V pointAt(const BatchPoint& q, const double* scratch, int coord) {
  constexpr int N = kWidth<V>;
  const V a = loadAt<V>(scratch + (static_cast<std::ptrdiff_t>(q.a) * kJointScratch + (q.aTip ? 12 : 9) + coord) * N);
  if (q.b < 0) return a;
  const V b = loadAt<V>(scratch + (static_cast<std::ptrdiff_t>(q.b) * kJointScratch + (q.bTip ? 12 : 9) + coord) * N);
  return 0.5 * (a + b);
}

// Segment centres, rotations and the raw root heading of the N frames from f in scratch.
template <class V>
MODEMORPH_LANES_TARGET void segmentKernel(const BodyBatchPlan& plan, const double* scratch, const BodyColumns& out,
                                          std::ptrdiff_t f) {
  constexpr int N = kWidth<V>;
  for (size_t s = 0; s < plan.segments.size(); ++s) {
    const BatchSegment& seg = plan.segments[s];
    for (int k = 0; k < 3; ++k) {
      const V o = pointAt<V>(seg.origin, scratch, k), e = pointAt<V>(seg.end, scratch, k);
      storeAt<V>(out.centers + (3 * static_cast<std::ptrdiff_t>(s) + k) * out.frames + f,
                 o + seg.comFraction * (e - o));
    }
    const double* wj = scratch + static_cast<std::ptrdiff_t>(seg.rotationJoint) * kJointScratch * N;
    const Eigen::Matrix3d& axisT = plan.joints[static_cast<size_t>(seg.rotationJoint)].axisT;
    for (int r = 0; r < 3; ++r) {
      const V w0 = loadAt<V>(wj + (3 * r) * N), w1 = loadAt<V>(wj + (3 * r + 1) * N),
              w2 = loadAt<V>(wj + (3 * r + 2) * N);
      for (int c = 0; c < 3; ++c)  // R = W C^T
        storeAt<V>(out.rotations + (9 * static_cast<std::ptrdiff_t>(s) + 3 * r + c) * out.frames + f,
                   w0 * axisT(0, c) + w1 * axisT(1, c) + w2 * axisT(2, c));
    }
  }
  // The root's forward axis R e_z = (R02, R12, R22) on the floor, R = W C^T.
  const Eigen::Matrix3d& rootT = plan.joints[0].axisT;
  V fx{}, fz{};
  for (int k = 0; k < 3; ++k) {
    fx += loadAt<V>(scratch + k * N) * rootT(k, 2);
    fz += loadAt<V>(scratch + (6 + k) * N) * rootT(k, 2);
  }
  storeAt<V>(out.heading + f, atan2Kernel<V>(fx, fz));
  storeAt<V>(out.forward + f, fx * fx + fz * fz);
}

template <class V>
MODEMORPH_LANES_TARGET int bodyBlocks(const BodyBatchPlan& plan, const double* values, std::ptrdiff_t stride, int from,
                                      int to, const BodyColumns& out, double* scratch) {
  constexpr int N = kWidth<V>;
  int f = from;
  for (; f + N <= to; f += N) {
    poseKernel<V>(plan, values + static_cast<std::ptrdiff_t>(f) * stride, stride, scratch);
    segmentKernel<V>(plan, scratch, out, f);
  }
  return f;
}

// Frames [f, f + N) of segment s of angularVelocityFrames from R(b) R(a)^T with a = f - back and b = f + ahead
// (the interior: 1, 1; the first frame: 0, 1; the last: 1, 0) and rate = 1 / ((b - a) dt). Where the relative
// rotation turns by less than 120 degrees (trace > 0, the first case of Eigen's matrix -> quaternion)
// log R = 2 atan2(|v|, w) v / |v| for the quaternion (w, v) of R, as Eigen's AngleAxis (by the series of
// logSeriesKernel for turns below 11 degrees); omegaAt (Eigen) for the other frames.
template <class V>
MODEMORPH_LANES_TARGET void omegaGroup(const double* rotations, int frames, int s, double fps, double* omega, int f,
                                       int back, int ahead, double rate) {
  constexpr int N = kWidth<V>;
  const double* col = rotations + 9 * static_cast<std::ptrdiff_t>(s) * frames;
  V ra[3][3], rb[3][3], m[3][3];
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) {
      ra[r][c] = loadAt<V>(col + (3 * r + c) * frames + f - back);
      rb[r][c] = loadAt<V>(col + (3 * r + c) * frames + f + ahead);
    }
  for (int r = 0; r < 3; ++r)  // R(b) R(a)^T
    for (int c = 0; c < 3; ++c) m[r][c] = rb[r][0] * ra[c][0] + rb[r][1] * ra[c][1] + rb[r][2] * ra[c][2];
  const V trace = m[0][0] + m[1][1] + m[2][2];
  const auto regular = trace > 0.0;
  const V t = sqrt(select(regular, trace, V{}) + 1.0);
  const V w = 0.5 * t, h = 0.5 / t;
  const V v[3] = {(m[2][1] - m[1][2]) * h, (m[0][2] - m[2][0]) * h, (m[1][0] - m[0][1]) * h};
  const V q[4] = {w, v[0], v[1], v[2]};
  // Turns below 11 degrees by the series (no atan2), the others by atan2; each frame by its own test, so that
  // a frame's bits do not depend on its neighbours in the lanes.
  const auto series = logSeriesApplies<V>(q);
  V scale{}, half[3] = {};
  if (!allLanes<V>(series)) {
    const V n = sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    const auto moving = n > 0.0;
    const V safe = select(moving, n, V{} + 1.0);
    scale = select(moving, 2.0 * atan2Kernel<V>(n, w) / safe, V{});
  }
  if (anyLane<V>(series)) logSeriesKernel<V>(q, half);
  for (int k = 0; k < 3; ++k)
    storeAt<V>(omega + (3 * static_cast<std::ptrdiff_t>(s) + k) * frames + f,
               select(series, 2.0 * half[k] * rate, v[k] * scale * rate));
  if (!allLanes<V>(regular))
    for (int k = 0; k < N; ++k)
      if (!laneOf<V>(regular, k)) omegaAt(rotations, frames, s, fps, omega, f + k);
}

// Interior frames [from, frames - 1) of angularVelocityFrames, N at a time; returns the first frame not done.
template <class V>
MODEMORPH_LANES_TARGET int omegaBlocks(const double* rotations, int frames, int segments, double fps, double* omega,
                                       int from) {
  constexpr int N = kWidth<V>;
  const double rate = 1.0 / (2.0 * (1.0 / fps));  // 1 / ((b - a) dt), as omegaAt
  int f = from;
  for (; f + N <= frames - 1; f += N)
    for (int s = 0; s < segments; ++s) omegaGroup<V>(rotations, frames, s, fps, omega, f, 1, 1, rate);
  return f;
}

// out[i] = sum_k w[k] in[i - half + k] (k ascending) for i in [from, to), N at a time; returns the first i not done.
template <class V>
MODEMORPH_LANES_TARGET int convolveBlocks(const double* in, double* out, int from, int to, const double* w,
                                          int window) {
  constexpr int N = kWidth<V>;
  const int half = window / 2;
  int i = from;
  for (; i + N <= to; i += N) {
    const double* x = in + i - half;
    V acc = w[0] * loadAt<V>(x);
    for (int k = 1; k < window; ++k) acc += w[k] * loadAt<V>(x + k);
    storeAt<V>(out + i, acc);
  }
  return i;
}

// L_i of frames [from, to) for one segment, N at a time (angular_momentum.cpp: columns of n frames, three or nine
// from each base pointer): spin R J R^T w plus m (c_i - c) x (v_i - v), also added to `body`; returns the first
// frame not done.
template <class V>
MODEMORPH_LANES_TARGET int momentumBlocks(const SegmentColumns& c, int from, int to) {
  constexpr int N = kWidth<V>;
  const std::ptrdiff_t ld = c.frames;
  int f = from;
  for (; f + N <= to; f += N) {
    V rot[9], w[3], a[3], b[3], r[3], dv[3];
    for (int k = 0; k < 9; ++k) rot[k] = loadAt<V>(c.rotation + k * ld + f);
    for (int k = 0; k < 3; ++k) w[k] = loadAt<V>(c.omega + k * ld + f);
    for (int k = 0; k < 3; ++k) a[k] = rot[k] * w[0] + rot[3 + k] * w[1] + rot[6 + k] * w[2];  // R^T w
    for (int k = 0; k < 3; ++k)
      b[k] = c.inertia[3 * k] * a[0] + c.inertia[3 * k + 1] * a[1] + c.inertia[3 * k + 2] * a[2];
    for (int k = 0; k < 3; ++k) {
      r[k] = loadAt<V>(c.centre + k * ld + f) - loadAt<V>(c.com + k * ld + f);
      dv[k] = loadAt<V>(c.velocity + k * ld + f) - loadAt<V>(c.comVelocity + k * ld + f);
    }
    for (int k = 0; k < 3; ++k) {
      const int p = (k + 1) % 3, q = (k + 2) % 3;
      const V spin = rot[3 * k] * b[0] + rot[3 * k + 1] * b[1] + rot[3 * k + 2] * b[2];
      const V l = spin + c.mass * (r[p] * dv[q] - r[q] * dv[p]);
      storeAt<V>(c.out + k * ld + f, l);
      storeAt<V>(c.body + k * ld + f, loadAt<V>(c.body + k * ld + f) + l);
    }
  }
  return f;
}

}  // namespace MODEMORPH_LANES_ISA
}  // namespace mm::detail
