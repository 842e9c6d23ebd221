#include "core/rotations.h"

#include <Eigen/SVD>
#include <cmath>
#include <numbers>

namespace mm {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kTwoPi = 2.0 * std::numbers::pi;
constexpr double kGimbalLock = 1e-12;  // M e_k this close to e_i: a is free (any a then errs by <= this)

double wrapPi(double x) {
  x = std::remainder(x, kTwoPi);  // [-pi, pi]
  return x <= -kPi ? x + kTwoPi : x;
}

Eigen::Vector3d unit(int axis) { return Eigen::Vector3d::Unit(axis); }

// Angle c of a rotation matrix known to be R_k(c).
double angleAbout(int k, const Eigen::Matrix3d& r) {
  const int p = (k + 1) % 3, q = (k + 2) % 3;
  return std::atan2(r(q, p), r(p, p));
}

Eigen::Quaterniond axisQuaternion(int axis, double angle) {
  Eigen::Quaterniond q(std::cos(0.5 * angle), 0.0, 0.0, 0.0);
  q.vec()[axis] = std::sin(0.5 * angle);
  return q;
}

// b, c from a for M = R_i(a) R_j(b) R_k(c).
void innerAngles(const RotationLayout& l, const Eigen::Matrix3d& m, double a, double& b, double& c) {
  const int j = l.axis[1], k = l.axis[2];
  const Eigen::Matrix3d n = Eigen::AngleAxisd(a, unit(l.axis[0])).toRotationMatrix().transpose() * m;
  const Eigen::Vector3d w = n.col(k);  // = R_j(b) e_k
  b = std::atan2(w.dot(unit(j).cross(unit(k))), w[k]);
  const Eigen::Matrix3d p = Eigen::AngleAxisd(b, unit(j)).toRotationMatrix().transpose() * n;
  c = angleAbout(k, p);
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

void threeDof(const RotationLayout& l, const Eigen::Quaterniond& q, const double* previous, double* out) {
  const Eigen::Matrix3d m = q.normalized().toRotationMatrix();
  const int i = l.axis[0], j = l.axis[1], k = l.axis[2];
  const Eigen::Vector3d v = m.col(k);
  const double y = -v.dot(unit(j)), x = v.dot(unit(i).cross(unit(j)));
  double a0;
  if (std::hypot(x, y) < kGimbalLock)
    a0 = previous ? previous[l.column[0]] : 0.0;
  else
    a0 = std::atan2(y, x);
  double best[3] = {0, 0, 0};
  double bestDistance = 0.0;
  for (int candidate = 0; candidate < 2; ++candidate) {
    double ang[3];
    ang[0] = a0 + candidate * kPi;
    innerAngles(l, m, ang[0], ang[1], ang[2]);
    const double d = settle(l, ang, previous);
    if (candidate == 0 || d < bestDistance) {
      bestDistance = d;
      best[0] = ang[0], best[1] = ang[1], best[2] = ang[2];
    }
  }
  for (int s = 0; s < 3; ++s) out[l.column[static_cast<size_t>(s)]] = best[s];
}

void twoDof(const RotationLayout& l, const Eigen::Quaterniond& q, const double* previous, double* out) {
  const int i = l.axis[0], j = l.axis[1], u = 3 - i - j;
  const double s = unit(i).cross(unit(j))[u];
  Eigen::Matrix2d b;
  b << q.w(), q.vec()[j], q.vec()[i], s * q.vec()[u];
  const Eigen::JacobiSVD<Eigen::Matrix2d> svd(b, Eigen::ComputeFullU | Eigen::ComputeFullV);
  const Eigen::Vector2d x = svd.matrixU().col(0), yv = svd.matrixV().col(0);
  double ang[3] = {2.0 * std::atan2(x[1], x[0]), 2.0 * std::atan2(yv[1], yv[0]), 0.0};
  settle(l, ang, previous);
  out[l.column[0]] = ang[0];
  out[l.column[1]] = ang[1];
}

}  // namespace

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
  Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
  for (int s = 0; s < l.count; ++s)
    q = q * axisQuaternion(l.axis[static_cast<size_t>(s)], frame[l.column[static_cast<size_t>(s)]]);
  return q;
}

void quaternionToEuler(const RotationLayout& l, const Eigen::Quaterniond& q, const double* previous,
                       double* frame) {
  switch (l.count) {
    case 3: threeDof(l, q, previous, frame); return;
    case 2: twoDof(l, q, previous, frame); return;
    case 1: {
      double a[3] = {2.0 * std::atan2(q.vec()[l.axis[0]], q.w()), 0.0, 0.0};
      settle(l, a, previous);
      frame[l.column[0]] = a[0];
      return;
    }
    default: return;
  }
}

Eigen::Vector3d logMap(const Eigen::Quaterniond& qIn) {
  const Eigen::Quaterniond q = qIn.w() < 0.0 ? Eigen::Quaterniond(-qIn.coeffs()) : qIn;
  const double s = q.vec().norm();
  if (s < 1e-12) return q.vec();  // atan2(s, w) / s -> 1 for w -> 1
  return q.vec() * (std::atan2(s, q.w()) / s);
}

Eigen::Quaterniond expMap(const Eigen::Vector3d& v) {
  const double t = v.norm();
  if (t < 1e-12) return Eigen::Quaterniond(1.0, v.x(), v.y(), v.z()).normalized();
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

double unwrapNear(double x, double reference) { return x + kTwoPi * std::round((reference - x) / kTwoPi); }

}  // namespace mm
