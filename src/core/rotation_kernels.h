// The arithmetic of the rotation conversions and maps, written once over T = double (one frame) or T = Lanes (two
// frames): rotations.cpp uses the scalar instances, rotation_batch.cpp the two-frame ones, with the same bits.
// Quaternions are (w, x, y, z) in q[0..3]. Internal to the core (mm::detail).
#pragma once

#include <type_traits>

#include "core/lanes.h"
#include "core/rotations.h"

namespace mm::detail {

// sin x and cos x for |x| < 1e6: x = k pi/2 + r, |r| <= pi/4, pi/2 split in a 33-bit head (k * head is exact)
// and a tail (fdlibm's pio2_1, _1t); Taylor series to r^17 (sin) and r^16 (cos): remainders below 1e-17.
template <class T>
inline void sinCosKernel(T x, T& s, T& c) {
  constexpr double kTwoOverPi = 0.63661977236758134308;
  constexpr double kPio2Head = 1.57079632673412561417e+00;
  constexpr double kPio2Tail = 6.07710050650619224932e-11;
  std::conditional_t<std::is_same_v<T, double>, long long, LaneMask> quadrant{};
  const T k = roundNearest(x * kTwoOverPi, quadrant);
  const T r = (x - k * kPio2Head) - k * kPio2Tail;
  const T r2 = r * r;
  const T sr = r + r * r2 * (-1.0 / 6 + r2 * (1.0 / 120 + r2 * (-1.0 / 5040 + r2 * (1.0 / 362880 +
               r2 * (-1.0 / 39916800 + r2 * (1.0 / 6227020800 + r2 * (-1.0 / 1307674368000 +
               r2 * (1.0 / 355687428096000))))))));
  const T cr = 1.0 + r2 * (-0.5 + r2 * (1.0 / 24 + r2 * (-1.0 / 720 + r2 * (1.0 / 40320 +
               r2 * (-1.0 / 3628800 + r2 * (1.0 / 479001600 + r2 * (-1.0 / 87178291200 +
               r2 * (1.0 / 20922789888000))))))));
  // Quadrant 0: (sr, cr); 1: (cr, -sr); 2: (-sr, -cr); 3: (-cr, sr).
  if constexpr (std::is_same_v<T, double>) {
    switch (quadrant) {
      case 0: s = sr, c = cr; return;
      case 1: s = cr, c = -sr; return;
      case 2: s = -sr, c = -cr; return;
      default: s = -cr, c = sr; return;
    }
  } else {  // the same with SSE2 integer operations only (no 64-bit compares): masks and sign bits from the bits
    const LaneMask odd = LaneMask{} - (quadrant & 1);
    s = flipSigns(select(odd, cr, sr), (quadrant & 2) << 62);
    c = flipSigns(select(odd, sr, cr), ((quadrant + 1) & 2) << 62);
  }
}

// M as a quaternion from the angles a[s] of the layout's rotations (outermost first), as eulerToQuaternion.
template <class T>
inline void eulerQuaternionKernel(const RotationLayout& l, const T* a, T q[4]) {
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

// a * b in the order of operations of Eigen's SSE2 quaternion product (Geometry_SIMD.h), so that the results are
// those of Eigen::Quaterniond's operator* on x86-64.
template <class T>
inline void productKernel(const T a[4], const T b[4], T out[4]) {
  const T aw = a[0], ax = a[1], ay = a[2], az = a[3], bw = b[0], bx = b[1], by = b[2], bz = b[3];
  out[1] = (aw * bx + ay * bz) - (az * by - ax * bw);
  out[2] = (aw * by + ay * bw) + (az * bx - ax * bz);
  out[3] = (aw * bz - ay * bx) + (az * bw + ax * by);
  out[0] = (aw * bw - ay * by) - (az * bz + ax * bx);
}

// Whether logSeriesKernel applies: the shorter arc's w > 0.9 and |v| < 0.1 w.
template <class T>
inline auto logSeriesApplies(const T q[4]) {
  const auto flip = q[0] < 0.0;
  const T w = negateWhere(flip, q[0]);
  const T s2 = (q[1] * q[1] + q[2] * q[2]) + q[3] * q[3];
  return (w > 0.9) & (s2 < 0.01 * w * w);
}

// logMap(q) where logSeriesApplies(q): atan(x)/x = sum (-1)^n x^2n / (2n+1) for x = |v|/w < 0.1, 9 terms.
template <class T>
inline void logSeriesKernel(const T q[4], T v[3]) {
  const auto flip = q[0] < 0.0;
  const T w = negateWhere(flip, q[0]);
  const T x = negateWhere(flip, q[1]), y = negateWhere(flip, q[2]), z = negateWhere(flip, q[3]);
  const T s2 = (x * x + y * y) + z * z;
  const T x2 = s2 / (w * w);
  T f = T{} + 1.0 / 17.0;
  f = 1.0 / 15 - x2 * f;
  f = 1.0 / 13 - x2 * f;
  f = 1.0 / 11 - x2 * f;
  f = 1.0 / 9 - x2 * f;
  f = 1.0 / 7 - x2 * f;
  f = 1.0 / 5 - x2 * f;
  f = 1.0 / 3 - x2 * f;
  f = 1.0 - x2 * f;
  const T g = f / w;
  v[0] = x * g, v[1] = y * g, v[2] = z * g;
}

// Whether expSeriesKernel applies: |v| < 0.1.
template <class T>
inline auto expSeriesApplies(const T v[3]) {
  return ((v[0] * v[0] + v[1] * v[1]) + v[2] * v[2]) < 0.01;
}

// expMap(v) where expSeriesApplies(v): Taylor series of cos t and sin(t)/t to t^12.
template <class T>
inline void expSeriesKernel(const T v[3], T q[4]) {
  const T t2 = (v[0] * v[0] + v[1] * v[1]) + v[2] * v[2];
  q[0] = 1.0 - t2 * (1.0 / 2) * (1.0 - t2 * (1.0 / 12) * (1.0 - t2 * (1.0 / 30) * (1.0 - t2 * (1.0 / 56) *
         (1.0 - t2 * (1.0 / 90) * (1.0 - t2 * (1.0 / 132))))));
  const T sc = 1.0 - t2 * (1.0 / 6) * (1.0 - t2 * (1.0 / 20) * (1.0 - t2 * (1.0 / 42) * (1.0 - t2 * (1.0 / 72) *
               (1.0 - t2 * (1.0 / 110) * (1.0 - t2 * (1.0 / 156))))));
  q[1] = sc * v[0], q[2] = sc * v[1], q[3] = sc * v[2];
}

// q / |q| in the order of Eigen's SSE2 Vector4d normalized() over the coefficients (x, y, z, w): the squared norm
// as (x^2 + z^2) + (y^2 + w^2), then each coefficient divided by its square root. q must not be zero.
template <class T>
inline void normalizeKernel(T q[4]) {
  const T n = sqrt((q[1] * q[1] + q[3] * q[3]) + (q[2] * q[2] + q[0] * q[0]));
  for (int i = 0; i < 4; ++i) q[i] = q[i] / n;
}

}  // namespace mm::detail
