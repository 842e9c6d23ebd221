#include "core/angular_momentum.h"

#include <Eigen/Geometry>

namespace mm {

namespace {
// Rotation vector (axis * angle) of a rotation matrix.
Eigen::Vector3d logMap(const Eigen::Matrix3d& r) {
  const Eigen::AngleAxisd aa(r);
  return aa.axis() * aa.angle();
}
}  // namespace

Eigen::MatrixXd segmentAngularVelocities(const BodyTrajectories& t, int segments, const SavitzkyGolayOptions& filter) {
  const int n = t.frameCount();
  Eigen::MatrixXd w = Eigen::MatrixXd::Zero(n, 3 * segments);
  if (n < 2) return w;
  const double dt = 1.0 / t.fps;
  auto rot = [&](int f, int s) -> const Eigen::Matrix3d& {
    return t.rotations[static_cast<size_t>(f) * static_cast<size_t>(segments) + static_cast<size_t>(s)];
  };
  for (int f = 0; f < n; ++f) {
    const int a = f == 0 ? 0 : f - 1;
    const int b = f == n - 1 ? n - 1 : f + 1;
    const double span = (b - a) * dt;
    for (int s = 0; s < segments; ++s)
      w.block<1, 3>(f, 3 * s) = (logMap(rot(b, s) * rot(a, s).transpose()) / span).transpose();
  }
  return savitzkyGolay(w, t.fps, 0, filter);
}

AngularMomentum angularMomentum(const BodyModel& body, const BodyTrajectories& t, const SavitzkyGolayOptions& filter) {
  const int n = t.frameCount();
  const int segs = body.segmentCount();
  const Eigen::MatrixXd omega = segmentAngularVelocities(t, segs, filter);
  const Eigen::MatrixXd vel = savitzkyGolay(t.segmentCenters, t.fps, 1, filter);
  const Eigen::MatrixXd com = centerOfMass(body, t);
  Eigen::MatrixXd comVel = Eigen::MatrixXd::Zero(n, 3);
  for (int s = 0; s < segs; ++s) comVel += body.segments[static_cast<size_t>(s)].mass * vel.middleCols(3 * s, 3);
  comVel /= body.totalMass;

  AngularMomentum out;
  out.segments.resize(n, 3 * segs);
  out.body = Eigen::MatrixXd::Zero(n, 3);
  for (int f = 0; f < n; ++f) {
    const Eigen::Vector3d c = com.row(f).transpose();
    const Eigen::Vector3d v = comVel.row(f).transpose();
    for (int s = 0; s < segs; ++s) {
      const BodySegment& seg = body.segments[static_cast<size_t>(s)];
      const Eigen::Matrix3d axes =
          t.rotations[static_cast<size_t>(f) * static_cast<size_t>(segs) + static_cast<size_t>(s)] * seg.axes;
      const Eigen::Vector3d w = omega.block<1, 3>(f, 3 * s).transpose();
      const Eigen::Vector3d spin = axes * seg.inertia.cwiseProduct(axes.transpose() * w);
      const Eigen::Vector3d r = t.segmentCenters.block<1, 3>(f, 3 * s).transpose() - c;
      const Eigen::Vector3d dv = vel.block<1, 3>(f, 3 * s).transpose() - v;
      const Eigen::Vector3d l = spin + seg.mass * r.cross(dv);
      out.segments.block<1, 3>(f, 3 * s) = l.transpose();
      out.body.row(f) += l.transpose();
    }
  }
  return out;
}

}  // namespace mm
