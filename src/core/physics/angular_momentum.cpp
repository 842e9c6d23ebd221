#include "core/physics/angular_momentum.h"

#include <cstddef>

#include "core/physics/detail/body_batch.h"

namespace mm {

Eigen::MatrixXd segmentAngularVelocities(const BodyTrajectories& t, int segments, const SavitzkyGolayOptions& filter) {
  const int n = t.frameCount();
  Eigen::MatrixXd w(n, 3 * segments);
  detail::angularVelocityFrames(t.rotations.data(), n, segments, t.fps, w.data());
  return savitzkyGolay(w, t.fps, 0, filter);
}

AngularMomentum angularMomentum(const BodyModel& body, const BodyTrajectories& t, const SavitzkyGolayOptions& filter) {
  return angularMomentum(body, t, centerOfMass(body, t), filter);
}

AngularMomentum angularMomentum(const BodyModel& body, const BodyTrajectories& t, const Eigen::MatrixXd& com,
                                const SavitzkyGolayOptions& filter) {
  const int n = t.frameCount();
  const int segs = body.segmentCount();
  const Eigen::MatrixXd omega = segmentAngularVelocities(t, segs, filter);
  const Eigen::MatrixXd vel = savitzkyGolay(t.segmentCenters, t.fps, 1, filter);
  Eigen::MatrixXd comVel = Eigen::MatrixXd::Zero(n, 3);
  for (int s = 0; s < segs; ++s) comVel += body.segments[static_cast<size_t>(s)].mass * vel.middleCols(3 * s, 3);
  comVel /= body.totalMass;

  AngularMomentum out;
  out.segments.resize(n, 3 * segs);
  out.body = Eigen::MatrixXd::Zero(n, 3);
  for (int s = 0; s < segs; ++s) {
    const BodySegment& seg = body.segments[static_cast<size_t>(s)];
    const Eigen::Matrix3d inertia = seg.axes * seg.inertia.asDiagonal() * seg.axes.transpose();
    detail::SegmentColumns c{t.rotations.col(9 * s).data(),
                             omega.col(3 * s).data(),
                             t.segmentCenters.col(3 * s).data(),
                             vel.col(3 * s).data(),
                             com.data(),
                             comVel.data(),
                             out.segments.col(3 * s).data(),
                             out.body.data(),
                             {},
                             seg.mass,
                             n};
    for (int i = 0; i < 3; ++i)
      for (int k = 0; k < 3; ++k) c.inertia[3 * i + k] = inertia(i, k);
    detail::segmentMomentum(c);
  }
  return out;
}

}  // namespace mm
