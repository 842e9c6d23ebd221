// The scalar maths that the lane kernels share, written once over T = double (one frame) or T = a lane vector
// (lanes.h): rounding, sine and cosine, atan2, quaternion product, normalisation and the series of the log and exp
// maps, each in the order of operations of the library function it replaces, so that every width gives the same
// bits. Used by the rotation kernels (motion/detail) and the body kernels (physics/detail). Internal to the core.
#pragma once

#include <type_traits>

#include "core/simd/lanes.h"

namespace mm::detail {

inline constexpr double kTwoPiAngle = 2.0 * 3.14159265358979323846;  // 2 pi
inline constexpr double kInvTwoPiAngle = 1.0 / kTwoPiAngle;  // a product, not a division: it only picks the multiple
inline constexpr double kTwoTo51 = 2251799813685248.0;       // roundHalfAwayKernel's range

inline namespace MODEMORPH_LANES_ISA {  // see lanes.h

// std::round (halves away from zero) without the library call or a data-dependent branch: the round-to-even of
// the 1.5 * 2^52 sum, moved away from zero at exact halves, then given the sign of x (-0.0 for (-0.5, -0]).
// For |x| < kTwoTo51 (the callers check).
template <class T>
MODEMORPH_LANES_TARGET inline T roundHalfAwayKernel(T x) {
  const T t = (x + kRoundMagic) - kRoundMagic;
  const T d = x - t;  // exact
  const T up = select((d == 0.5) & (x > 0.0), T{} + 1.0, T{});
  const T down = select((d == -0.5) & (x < 0.0), T{} + 1.0, T{});
  const T r = t + (up - down);
  return flipSigns(flipSigns(r, signBits(r)), signBits(x));  // |r| with x's sign
}

// sin x and cos x for |x| < 1e6: x = k pi/2 + r, |r| <= pi/4, pi/2 split in a 33-bit head (k * head is exact)
// and a tail (fdlibm's pio2_1, _1t); then fdlibm's minimax kernels (k_sin.c, k_cos.c: degree 13 and 14, errors
// below one unit in the last place on [-pi/4, pi/4]).
template <class T>
MODEMORPH_LANES_TARGET inline void sinCosKernel(T x, T& s, T& c) {
  constexpr double kTwoOverPi = 0.63661977236758134308;
  constexpr double kPio2Head = 1.57079632673412561417e+00;
  constexpr double kPio2Tail = 6.07710050650619224932e-11;
  constexpr double S1 = -1.66666666666666324348e-01, S2 = 8.33333333332248946124e-03, S3 = -1.98412698298579493134e-04,
                   S4 = 2.75573137070700676789e-06, S5 = -2.50507602534068634195e-08, S6 = 1.58969099521155010221e-10;
  constexpr double C1 = 4.16666666666666019037e-02, C2 = -1.38888888888741095749e-03, C3 = 2.48015872894767294178e-05,
                   C4 = -2.75573143513906633035e-07, C5 = 2.08757232129817482790e-09, C6 = -1.13596475577881948265e-11;
  std::conditional_t<std::is_same_v<T, double>, long long, MaskOf<T>> quadrant{};
  const T k = roundNearest(x * kTwoOverPi, quadrant);
  const T r = (x - k * kPio2Head) - k * kPio2Tail;
  const T z = r * r, w = z * z;
  const T sr = r + (z * r) * (S1 + z * (S2 + z * (S3 + z * (S4 + z * (S5 + z * S6)))));
  const T cz = z * (C1 + z * (C2 + z * C3)) + w * w * (C4 + z * (C5 + z * C6));
  const T hz = 0.5 * z, one = 1.0 - hz;
  const T cr = one + (((1.0 - one) - hz) + z * cz);
  // Quadrant 0: (sr, cr); 1: (cr, -sr); 2: (-sr, -cr); 3: (-cr, sr).
  if constexpr (std::is_same_v<T, double>) {
    switch (quadrant) {
      case 0:
        s = sr, c = cr;
        return;
      case 1:
        s = cr, c = -sr;
        return;
      case 2:
        s = -sr, c = -cr;
        return;
      default:
        s = -cr, c = sr;
        return;
    }
  } else {  // the same with SSE2 integer operations only (no 64-bit compares): masks and sign bits from the bits
    const MaskOf<T> odd = MaskOf<T>{} - (quadrant & 1);
    s = flipSigns(select(odd, cr, sr), (quadrant & 2) << 62);
    c = flipSigns(select(odd, sr, cr), ((quadrant + 1) & 2) << 62);
  }
}

// a * b in the order of operations of Eigen's SSE2 quaternion product (Geometry_SIMD.h), so that the results are
// those of Eigen::Quaterniond's operator* on x86-64.
template <class T>
MODEMORPH_LANES_TARGET inline void productKernel(const T a[4], const T b[4], T out[4]) {
  const T aw = a[0], ax = a[1], ay = a[2], az = a[3], bw = b[0], bx = b[1], by = b[2], bz = b[3];
  out[1] = (aw * bx + ay * bz) - (az * by - ax * bw);
  out[2] = (aw * by + ay * bw) + (az * bx - ax * bz);
  out[3] = (aw * bz - ay * bx) + (az * bw + ax * by);
  out[0] = (aw * bw - ay * by) - (az * bz + ax * bx);
}

// Whether logSeriesKernel applies: the shorter arc's w > 0.9 and |v| < 0.1 w.
template <class T>
MODEMORPH_LANES_TARGET inline auto logSeriesApplies(const T q[4]) {
  const auto flip = q[0] < 0.0;
  const T w = negateWhere(flip, q[0]);
  const T s2 = (q[1] * q[1] + q[2] * q[2]) + q[3] * q[3];
  return (w > 0.9) & (s2 < 0.01 * w * w);
}

// logMap(q) where logSeriesApplies(q): atan(x)/x = sum (-1)^n x^2n / (2n+1) for x = |v|/w < 0.1, 9 terms.
template <class T>
MODEMORPH_LANES_TARGET inline void logSeriesKernel(const T q[4], T v[3]) {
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
MODEMORPH_LANES_TARGET inline auto expSeriesApplies(const T v[3]) {
  return ((v[0] * v[0] + v[1] * v[1]) + v[2] * v[2]) < 0.01;
}

// expMap(v) where expSeriesApplies(v): Taylor series of cos t and sin(t)/t to t^12.
template <class T>
MODEMORPH_LANES_TARGET inline void expSeriesKernel(const T v[3], T q[4]) {
  const T t2 = (v[0] * v[0] + v[1] * v[1]) + v[2] * v[2];
  q[0] = 1.0 - t2 * (1.0 / 2) *
                   (1.0 - t2 * (1.0 / 12) *
                              (1.0 - t2 * (1.0 / 30) *
                                         (1.0 - t2 * (1.0 / 56) * (1.0 - t2 * (1.0 / 90) * (1.0 - t2 * (1.0 / 132))))));
  const T sc =
      1.0 - t2 * (1.0 / 6) *
                (1.0 - t2 * (1.0 / 20) *
                           (1.0 - t2 * (1.0 / 42) *
                                      (1.0 - t2 * (1.0 / 72) * (1.0 - t2 * (1.0 / 110) * (1.0 - t2 * (1.0 / 156))))));
  q[1] = sc * v[0], q[2] = sc * v[1], q[3] = sc * v[2];
}

// q / |q| in the order of Eigen's SSE2 Vector4d normalized() over the coefficients (x, y, z, w): the squared norm
// as (x^2 + z^2) + (y^2 + w^2), then each coefficient divided by its square root. q must not be zero.
template <class T>
MODEMORPH_LANES_TARGET inline void normalizeKernel(T q[4]) {
  const T n = sqrt((q[1] * q[1] + q[3] * q[3]) + (q[2] * q[2] + q[0] * q[0]));
  for (int i = 0; i < 4; ++i) q[i] = q[i] / n;
}

// atan2(y, x) as fdlibm computes it (e_atan2.c, s_atan.c: the reduction of |y/x| to [0, 7/16) through four
// breakpoints, a degree-22 odd polynomial, error below one unit in the last place), for the usual case: x and y
// finite and not both zero (atan2Regular). Without branches, so that four frames take it at once.
template <class T>
MODEMORPH_LANES_TARGET inline auto atan2Regular(T y, T x) {
  const T t = y / x;
  return (t == t) & ((x - x) == 0.0) & ((y - y) == 0.0);
}

template <class T>
MODEMORPH_LANES_TARGET inline T atan2Kernel(T y, T x) {
  constexpr double kAt[] = {3.33333333333329318027e-01,  -1.99999999998764832476e-01, 1.42857142725034663711e-01,
                            -1.11111104054623557880e-01, 9.09088713343650656196e-02,  -7.69187620504482999495e-02,
                            6.66107313738753120669e-02,  -5.83357013379057348645e-02, 4.97687799461593236017e-02,
                            -3.65315727442169155270e-02, 1.62858201153657823623e-02};
  constexpr double kAtanHi[] = {4.63647609000806093515e-01, 7.85398163397448278999e-01, 9.82793723247329054082e-01,
                                1.57079632679489655800e+00};
  constexpr double kAtanLo[] = {2.26987774529616870924e-17, 3.06161699786838301793e-17, 1.39033110312309984516e-17,
                                6.12323399573676603587e-17};
  constexpr double kPi = 3.1415926535897931160E+00, kPiLo = 1.2246467991473531772E-16;
  const auto xNegative = x < 0.0;
  const auto ySign = signBits(y);                                    // -0.0 included, so that atan2(-0, x) = -0 or -pi
  const T ax = flipSigns(x, signBits(x)), ay = flipSigns(y, ySign);  // |x| (also for -0.0), |y|
  const T a = ay / ax;                                               // |y / x|, in [0, inf]
  // The interval of a: below 7/16 (a itself), 11/16, 19/16, 39/16, beyond; the reduced argument r = num / den.
  const auto i0 = a < 0.4375, i1 = a < 0.6875, i2 = a < 1.1875, i3 = a < 2.4375;
  const T num = select(i0, a, select(i1, 2.0 * a - 1.0, select(i2, a - 1.0, select(i3, a - 1.5, T{} - 1.0))));
  const T den = select(i0, T{} + 1.0, select(i1, 2.0 + a, select(i2, a + 1.0, select(i3, 1.0 + 1.5 * a, a))));
  const T r = num / den;
  const T z = r * r, w = z * z;
  const T s1 = z * (kAt[0] + w * (kAt[2] + w * (kAt[4] + w * (kAt[6] + w * (kAt[8] + w * kAt[10])))));
  const T s2 = w * (kAt[1] + w * (kAt[3] + w * (kAt[5] + w * (kAt[7] + w * kAt[9]))));
  const T hi =
      select(i1, T{} + kAtanHi[0], select(i2, T{} + kAtanHi[1], select(i3, T{} + kAtanHi[2], T{} + kAtanHi[3])));
  const T lo =
      select(i1, T{} + kAtanLo[0], select(i2, T{} + kAtanLo[1], select(i3, T{} + kAtanLo[2], T{} + kAtanLo[3])));
  const T at = select(i0, r - r * (s1 + s2), hi - ((r * (s1 + s2) - lo) - r));  // atan(|y / x|)
  // x < 0: pi - atan; then the sign of y (pi - (z - pi_lo) and (z - pi_lo) - pi are negatives of each other).
  return flipSigns(select(xNegative, kPi - (at - kPiLo), at), ySign);
}

// The rotation matrix of a unit quaternion, in the order of operations of Eigen's toRotationMatrix; m[row][col].
template <class T>
MODEMORPH_LANES_TARGET inline void rotationMatrixKernel(const T q[4], T m[3][3]) {
  const T tx = 2.0 * q[1], ty = 2.0 * q[2], tz = 2.0 * q[3];
  const T twx = tx * q[0], twy = ty * q[0], twz = tz * q[0];
  const T txx = tx * q[1], txy = ty * q[1], txz = tz * q[1];
  const T tyy = ty * q[2], tyz = tz * q[2], tzz = tz * q[3];
  m[0][0] = 1.0 - (tyy + tzz), m[0][1] = txy - twz, m[0][2] = txz + twy;
  m[1][0] = txy + twz, m[1][1] = 1.0 - (txx + tzz), m[1][2] = tyz - twx;
  m[2][0] = txz - twy, m[2][1] = tyz + twx, m[2][2] = 1.0 - (txx + tyy);
}

}  // namespace MODEMORPH_LANES_ISA
}  // namespace mm::detail
