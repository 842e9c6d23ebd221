#include "core/motion/rotations.h"

#include <cmath>
#include <numbers>

#include "core/motion/detail/rotation_kernels.h"

namespace mm {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = detail::kTwoPiAngle;
constexpr double kInvTwoPi = detail::kInvTwoPiAngle;
using detail::kTwoTo51;
using detail::roundHalfAwayKernel;

double roundHalfAway(double x) {
  if (!(std::abs(x) < kTwoTo51)) return std::round(x);  // 2^51 and up, NaN: the sum would not do
  return roundHalfAwayKernel<double>(x);
}

double wrapPi(double x) {
  x = std::remainder(x, kTwoPi);  // [-pi, pi]
  return x <= -kPi ? x + kTwoPi : x;
}

using detail::crossSign;
using detail::kGimbalLock;
using detail::Lanes;

void rotateBack(int axis, double c, double s, Eigen::Vector3d& v) { detail::rotateBack<double>(axis, c, s, v.data()); }

Eigen::Quaterniond axisQuaternion(int axis, double angle) {
  double s, c;
  sinCos(0.5 * angle, s, c);
  Eigen::Quaterniond q(c, 0.0, 0.0, 0.0);
  q.vec()[axis] = s;
  return q;
}

// Moves each angle next to the previous frame's (or wraps it) and returns the squared distance.
double settle(const RotationLayout& l, double* angles, const double* previous) {
  double d = 0.0;
  for (int s = 0; s < l.count; ++s) {
    const double ref = previous ? previous[l.column[static_cast<size_t>(s)]] : 0.0;
    angles[s] = previous ? unwrapNear(angles[s], ref) : wrapPi(angles[s]);
    d += (angles[s] - ref) * (angles[s] - ref);
  }
  return d;
}

}  // namespace

void detail::chooseNearest(const RotationLayout& l, double* first, double* second, const double* previous,
                           double* out) {
  if (previous) {  // both triples at once, (first[s], second[s]) side by side: settle's operations in each lane
    Lanes d{}, moved[3];
    bool usual = true;
    for (int s = 0; s < 3; ++s) {
      const double ref = previous[l.column[static_cast<size_t>(s)]];
      const Lanes a = {first[s], second[s]};
      const Lanes v = (ref - a) * kInvTwoPi;
      usual &= all((v < kTwoTo51) & (v > -kTwoTo51));
      moved[s] = a + kTwoPi * roundHalfAwayKernel<Lanes>(v);
      const Lanes e = moved[s] - ref;
      d = d + e * e;
    }
    if (usual) {
      const int best = d[1] < d[0] ? 1 : 0;
      for (int s = 0; s < 3; ++s) out[l.column[static_cast<size_t>(s)]] = moved[s][best];
      return;
    }
  }
  const double d1 = settle(l, first, previous);
  const double d2 = settle(l, second, previous);
  const double* best = d2 < d1 ? second : first;
  for (int s = 0; s < 3; ++s) out[l.column[static_cast<size_t>(s)]] = best[s];
}

void detail::settleInto(const RotationLayout& l, double* angles, const double* previous, double* out) {
  if (previous && l.count == 2) {  // both angles at once: settle's operations in each lane
    const Lanes a = {angles[0], angles[1]}, ref = {previous[l.column[0]], previous[l.column[1]]};
    const Lanes v = (ref - a) * kInvTwoPi;
    if (all((v < kTwoTo51) & (v > -kTwoTo51))) {
      const Lanes moved = a + kTwoPi * roundHalfAwayKernel<Lanes>(v);
      out[l.column[0]] = moved[0], out[l.column[1]] = moved[1];
      return;
    }
  }
  settle(l, angles, previous);
  for (int s = 0; s < l.count; ++s) out[l.column[static_cast<size_t>(s)]] = angles[s];
}

namespace {

// threeDof where threeDofCandidates does not hold: a is free near gimbal lock (the previous frame's, or 0), or q
// is not finite (then NaN out, as std::atan2 gives).
void threeDofAtLock(const RotationLayout& l, const Eigen::Quaterniond& q, const double* previous, double* out) {
  const Eigen::Matrix3d m = q.normalized().toRotationMatrix();
  const int i = l.axis[0], j = l.axis[1], k = l.axis[2];
  const Eigen::Vector3d v = m.col(k);
  const double y = -v[j], x = crossSign(i, j) * v[3 - i - j];
  const double h = std::sqrt(x * x + y * y);
  double a, ca, sa;
  if (h < kGimbalLock) {
    a = previous ? previous[l.column[0]] : 0.0;
    ca = std::cos(a), sa = std::sin(a);
  } else {
    a = std::atan2(y, x), ca = x / h, sa = y / h;
  }
  Eigen::Vector3d w = v;
  rotateBack(i, ca, sa, w);
  const double bs = crossSign(j, k) * w[3 - j - k], bc = w[k];
  const double b = std::atan2(bs, bc), bn = std::sqrt(bs * bs + bc * bc);
  const int p = (k + 1) % 3, pq = (k + 2) % 3;
  Eigen::Vector3d e = m.col(p);
  rotateBack(i, ca, sa, e);
  rotateBack(j, bc / bn, bs / bn, e);
  const double c = std::atan2(e[pq], e[p]);
  double first[3] = {a, b, c};
  double second[3] = {a + kPi, i == k ? -b : kPi - b, c + kPi};
  detail::chooseNearest(l, first, second, previous, out);
}

void threeDof(const RotationLayout& l, const Eigen::Quaterniond& q, const double* previous, double* out) {
  const double in[4] = {q.w(), q.x(), q.y(), q.z()};
  double first[3], second[3];
  if (detail::threeDofCandidates<double>(l, in, first, second)) detail::chooseNearest(l, first, second, previous, out);
  else threeDofAtLock(l, q, previous, out);
}

// The library's angles where fewDofAngles does not hold (an atan2 of two zeros: the library's 0).
void fewDofByLibrary(const RotationLayout& l, const Eigen::Quaterniond& q, const double* previous, double* out) {
  double ang[3] = {0.0, 0.0, 0.0};
  if (l.count == 1) {
    ang[0] = 2.0 * std::atan2(q.vec()[l.axis[0]], q.w());
  } else {
    const int i = l.axis[0], j = l.axis[1], u = 3 - i - j;
    const double s = crossSign(i, j);
    const double b00 = q.w(), b01 = q.vec()[j], b10 = q.vec()[i], b11 = s * q.vec()[u];
    const double p = b00 * b00 + b10 * b10, r = b00 * b01 + b10 * b11, t = b01 * b01 + b11 * b11;
    const double phi = 0.5 * std::atan2(2.0 * r, p - t);
    const double cp = std::cos(phi), sp = std::sin(phi);
    ang[0] = 2.0 * std::atan2(b10 * cp + b11 * sp, b00 * cp + b01 * sp), ang[1] = 2.0 * phi;
  }
  detail::settleInto(l, ang, previous, out);
}

void fewDof(const RotationLayout& l, const Eigen::Quaterniond& q, const double* previous, double* out) {
  const double in[4] = {q.w(), q.x(), q.y(), q.z()};
  double ang[3] = {0.0, 0.0, 0.0};
  if (detail::fewDofAngles<double>(l, in, ang)) detail::settleInto(l, ang, previous, out);
  else fewDofByLibrary(l, q, previous, out);
}

}  // namespace

void sinCos(double x, double& s, double& c) {
  if (!(std::abs(x) < 1e6)) {  // large or not finite: the library (NaN stays NaN)
    s = std::sin(x), c = std::cos(x);
    return;
  }
  detail::sinCosKernel<double>(x, s, c);
}

Result<RotationLayout> rotationLayout(const Skeleton& skeleton, int joint) {
  const Joint& jt = skeleton.joints[static_cast<size_t>(joint)];
  RotationLayout l;
  for (size_t k = 0; k < jt.channels.size(); ++k) {
    if (!isRotation(jt.channels[k])) continue;
    if (l.count == 3) return makeError("joint '" + jt.name + "' has more than three rotation channels");
    l.axis[static_cast<size_t>(l.count)] = channelAxis(jt.channels[k]);
    l.column[static_cast<size_t>(l.count)] = jt.firstDof + static_cast<int>(k);
    ++l.count;
  }
  if (skeleton.convention == EulerConvention::kFirstInnermost) {
    for (int s = 0; s < l.count / 2; ++s) {
      std::swap(l.axis[static_cast<size_t>(s)], l.axis[static_cast<size_t>(l.count - 1 - s)]);
      std::swap(l.column[static_cast<size_t>(s)], l.column[static_cast<size_t>(l.count - 1 - s)]);
    }
  }
  for (int s = 1; s < l.count; ++s)
    if (l.axis[static_cast<size_t>(s)] == l.axis[static_cast<size_t>(s - 1)])
      return makeError("joint '" + jt.name + "': two successive rotation channels about the same axis " +
                       "(expected distinct neighbouring axes, e.g. rx ry rz)");
  return l;
}

Eigen::Quaterniond eulerToQuaternion(const RotationLayout& l, const double* frame) {
  if (l.count == 0) return Eigen::Quaterniond::Identity();
  Eigen::Quaterniond q = axisQuaternion(l.axis[0], frame[l.column[0]]);
  for (int s = 1; s < l.count; ++s) {
    // q <- q * (c, sn e_k): the product with an axis quaternion, its zero terms left out.
    const int k = l.axis[static_cast<size_t>(s)], p = (k + 1) % 3, r = (k + 2) % 3;
    double sn, c;
    sinCos(0.5 * frame[l.column[static_cast<size_t>(s)]], sn, c);
    const double w = q.w(), vk = q.vec()[k], vp = q.vec()[p], vr = q.vec()[r];
    q.w() = w * c - sn * vk;
    q.vec()[k] = vk * c + sn * w;
    q.vec()[p] = vp * c + sn * vr;
    q.vec()[r] = vr * c - sn * vp;
  }
  return q;
}

void quaternionToEuler(const RotationLayout& l, const Eigen::Quaterniond& q, const double* previous, double* frame) {
  switch (l.count) {
    case 3:
      threeDof(l, q, previous, frame);
      return;
    case 2:
    case 1:
      fewDof(l, q, previous, frame);
      return;
    default:
      return;
  }
}

Eigen::Vector3d logMap(const Eigen::Quaterniond& qIn) {
  const double in[4] = {qIn.w(), qIn.x(), qIn.y(), qIn.z()};
  if (detail::logSeriesApplies<double>(in)) {
    Eigen::Vector3d v;
    detail::logSeriesKernel<double>(in, v.data());
    return v;
  }
  const Eigen::Quaterniond q = qIn.w() < 0.0 ? Eigen::Quaterniond(-qIn.coeffs()) : qIn;
  const double s = std::sqrt(q.vec().squaredNorm());
  return q.vec() * (std::atan2(s, q.w()) / s);
}

Eigen::Quaterniond expMap(const Eigen::Vector3d& v) {
  if (detail::expSeriesApplies<double>(v.data())) {
    double q[4];
    detail::expSeriesKernel<double>(v.data(), q);
    return Eigen::Quaterniond(q[0], q[1], q[2], q[3]);
  }
  const double t = std::sqrt(v.squaredNorm());
  const Eigen::Vector3d s = v * (std::sin(t) / t);
  return Eigen::Quaterniond(std::cos(t), s.x(), s.y(), s.z());
}

Eigen::Quaterniond slerpShortest(const Eigen::Quaterniond& a, const Eigen::Quaterniond& bIn, double t) {
  if (t <= 0.0) return a;
  const Eigen::Quaterniond b = a.dot(bIn) < 0.0 ? Eigen::Quaterniond(-bIn.coeffs()) : bIn;
  if (t >= 1.0) return b;
  const Eigen::Quaterniond step = expMap(t * logMap(a.conjugate() * b));
  return (a * step).normalized();
}

double rotationAngle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return 2.0 * logMap(a.conjugate() * b).norm();
}

double unwrapNear(double x, double reference) { return x + kTwoPi * roundHalfAway((reference - x) * kInvTwoPi); }

}  // namespace mm
