// The arithmetic of the rotation conversions and maps, written once over T = double (one frame) or T = a lane vector
// (2, 4 or 8 frames, simd/lanes.h) over the scalar maths of simd/lane_math.h: rotations.cpp uses the scalar
// instances, rotation_batch*.cpp the lane ones, same bits.
// Quaternions are (w, x, y, z) in q[0..3]. Internal to the core (mm::detail).
#pragma once

#include <type_traits>

#include "core/motion/rotations.h"
#include "core/simd/lane_math.h"

namespace mm::detail {

// Of the two angle triples of threeDofCandidates, the one nearest the previous frame's angles (`previous`, a frame
// row, or nullptr: then the one nearest zero), each angle moved next to the previous one or wrapped into
// [-pi, pi]; written to out[l.column[s]]. May change first and second. (rotations.cpp)
void chooseNearest(const RotationLayout& l, double* first, double* second, const double* previous, double* out);
// The angles of fewDofAngles moved next to the previous frame's (or wrapped), written to out[l.column[s]]. May
// change angles.
void settleInto(const RotationLayout& l, double* angles, const double* previous, double* out);

inline namespace MODEMORPH_LANES_ISA {  // see lanes.h

// M as a quaternion from the angles a[s] of the layout's rotations (outermost first), as eulerToQuaternion.
template <class T>
MODEMORPH_LANES_TARGET inline void eulerQuaternionKernel(const RotationLayout& l, const T* a, T q[4]) {
  T s, c;
  sinCosKernel<T>(0.5 * a[0], s, c);
  const T zero{};
  q[0] = c;
  for (int i = 1; i < 4; ++i) q[i] = zero;
  q[1 + l.axis[0]] = s;
  for (int r = 1; r < l.count; ++r) {
    // q <- q * (c, sn e_k): the product with an axis quaternion, its zero terms left out.
    const int k = l.axis[static_cast<size_t>(r)], p = (k + 1) % 3, t = (k + 2) % 3;
    T sn, cs;
    sinCosKernel<T>(0.5 * a[r], sn, cs);
    const T w = q[0], vk = q[1 + k], vp = q[1 + p], vr = q[1 + t];
    q[0] = w * cs - sn * vk;
    q[1 + k] = vk * cs + sn * w;
    q[1 + p] = vp * cs + sn * vr;
    q[1 + t] = vr * cs - sn * vp;
  }
}

// e_a x e_b = crossSign(a, b) e_(3-a-b) for a != b.
MODEMORPH_LANES_TARGET inline double crossSign(int a, int b) { return (b - a + 3) % 3 == 1 ? 1.0 : -1.0; }

// v <- R_axis(-angle) v, given the angle's cosine and sine.
template <class T>
MODEMORPH_LANES_TARGET inline void rotateBack(int axis, T c, T s, T v[3]) {
  const int p = (axis + 1) % 3, q = (axis + 2) % 3;
  const T vp = v[p], vq = v[q];
  v[p] = c * vp + s * vq;
  v[q] = -s * vp + c * vq;
}

inline constexpr double kGimbalLock = 1e-12;  // M e_k this close to e_i: a is free (any a then errs by <= this)

// The two Euler angle triples of a 3-dof joint's quaternion q (see quaternionToEuler). M = R_i(a) R_j(b) R_k(c):
// a from (M e_k) . (R_i(a) e_j) = 0; then R_i(a)^T M e_k = R_j(b) e_k gives b, and R_j(b)^T R_i(a)^T M e_p =
// R_k(c) e_p (p the axis after k) gives c. The other solution is (a + pi, pi - b, c + pi) when i != k and
// (a + pi, -b, c + pi) when i == k. Returns where the result holds: M e_k not within kGimbalLock of the axis e_i
// (there a is free and the caller picks it) and q finite.
template <class T>
MODEMORPH_LANES_TARGET inline auto threeDofCandidates(const RotationLayout& l, const T qIn[4], T first[3],
                                                      T second[3]) {
  constexpr double kPi = 3.14159265358979323846;
  T q[4] = {qIn[0], qIn[1], qIn[2], qIn[3]};
  normalizeKernel<T>(q);
  T m[3][3];
  rotationMatrixKernel<T>(q, m);
  const int i = l.axis[0], j = l.axis[1], k = l.axis[2];
  T v[3] = {m[0][k], m[1][k], m[2][k]};
  const T y = -v[j], x = crossSign(i, j) * v[3 - i - j];
  const T h = sqrt(x * x + y * y);  // components of a unit vector: no overflow
  const T ca = x / h, sa = y / h;
  first[0] = atan2Kernel<T>(y, x);
  rotateBack<T>(i, ca, sa, v);
  const T bs = crossSign(j, k) * v[3 - j - k], bc = v[k];
  first[1] = atan2Kernel<T>(bs, bc);
  const T bn = sqrt(bs * bs + bc * bc);
  const int p = (k + 1) % 3, pq = (k + 2) % 3;
  T e[3] = {m[0][p], m[1][p], m[2][p]};
  rotateBack<T>(i, ca, sa, e);
  rotateBack<T>(j, bc / bn, bs / bn, e);
  first[2] = atan2Kernel<T>(e[pq], e[p]);
  second[0] = first[0] + kPi;
  second[1] = i == k ? -first[1] : kPi - first[1];
  second[2] = first[2] + kPi;
  return h >= kGimbalLock;
}

// The angles of a 1- or 2-dof joint's quaternion (see quaternionToEuler): for 1 dof, twice the angle of (w, q_axis);
// for 2, the top singular pair of B = [[w, q_j], [q_i, s q_u]]: y the top eigenvector of B^T B (angle phi), x ~ B y.
// Returns where the result holds (every atan2 of a usual pair; otherwise the caller takes the library's).
template <class T>
MODEMORPH_LANES_TARGET inline auto fewDofAngles(const RotationLayout& l, const T q[4], T ang[2]) {
  if (l.count == 1) {
    ang[0] = 2.0 * atan2Kernel<T>(q[1 + l.axis[0]], q[0]);
    ang[1] = T{};
    return atan2Regular<T>(q[1 + l.axis[0]], q[0]);
  }
  const int i = l.axis[0], j = l.axis[1], u = 3 - i - j;
  const double sign = crossSign(i, j);
  const T b00 = q[0], b01 = q[1 + j], b10 = q[1 + i], b11 = sign * q[1 + u];
  const T p = b00 * b00 + b10 * b10, r = b00 * b01 + b10 * b11, t = b01 * b01 + b11 * b11;
  const T y1 = 2.0 * r, x1 = p - t;
  const T phi = 0.5 * atan2Kernel<T>(y1, x1);
  T sp, cp;
  sinCosKernel<T>(phi, sp, cp);  // |phi| <= pi / 2
  const T y2 = b10 * cp + b11 * sp, x2 = b00 * cp + b01 * sp;
  ang[0] = 2.0 * atan2Kernel<T>(y2, x2);
  ang[1] = 2.0 * phi;
  return atan2Regular<T>(y1, x1) & atan2Regular<T>(y2, x2);
}

}  // namespace MODEMORPH_LANES_ISA
}  // namespace mm::detail
