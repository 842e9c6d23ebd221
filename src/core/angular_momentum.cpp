#include "core/angular_momentum.h"

#include <cstddef>

#include "core/body_batch.h"

namespace mm {

namespace {

// L_i over all frames for one segment (columns of n frames, three or nine of them from each base pointer):
// spin R J R^T w with J = A diag(I) A^T, plus m (c_i - c) x (v_i - v); added to `body` too.
void segmentMomentum(int n, const double* __restrict rot, const Eigen::Matrix3d& inertia, double mass,
                     const double* __restrict w, const double* __restrict centre, const double* __restrict vel,
                     const double* __restrict com, const double* __restrict comVel, double* __restrict out,
                     double* __restrict body) {
  const std::ptrdiff_t ld = n;
  for (std::ptrdiff_t f = 0; f < n; ++f) {
    double a[3], b[3], r[3], dv[3];
    for (int k = 0; k < 3; ++k)  // R^T w
      a[k] = rot[(0 + k) * ld + f] * w[f] + rot[(3 + k) * ld + f] * w[ld + f] + rot[(6 + k) * ld + f] * w[2 * ld + f];
    for (int k = 0; k < 3; ++k) b[k] = inertia(k, 0) * a[0] + inertia(k, 1) * a[1] + inertia(k, 2) * a[2];
    for (int k = 0; k < 3; ++k) {
      r[k] = centre[k * ld + f] - com[k * ld + f];
      dv[k] = vel[k * ld + f] - comVel[k * ld + f];
    }
    for (int k = 0; k < 3; ++k) {
      const int p = (k + 1) % 3, q = (k + 2) % 3;
      const double spin = rot[(3 * k) * ld + f] * b[0] + rot[(3 * k + 1) * ld + f] * b[1] + rot[(3 * k + 2) * ld + f] * b[2];
      const double l = spin + mass * (r[p] * dv[q] - r[q] * dv[p]);
      out[k * ld + f] = l;
      body[k * ld + f] += l;
    }
  }
}

}  // namespace

Eigen::MatrixXd segmentAngularVelocities(const BodyTrajectories& t, int segments, const SavitzkyGolayOptions& filter) {
  const int n = t.frameCount();
  Eigen::MatrixXd w(n, 3 * segments);
  detail::angularVelocityFrames(t.rotations.data(), n, segments, t.fps, w.data());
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
  for (int s = 0; s < segs; ++s) {
    const BodySegment& seg = body.segments[static_cast<size_t>(s)];
    const Eigen::Matrix3d inertia = seg.axes * seg.inertia.asDiagonal() * seg.axes.transpose();
    segmentMomentum(n, t.rotations.col(9 * s).data(), inertia, seg.mass, omega.col(3 * s).data(),
                    t.segmentCenters.col(3 * s).data(), vel.col(3 * s).data(), com.data(), comVel.data(),
                    out.segments.col(3 * s).data(), out.body.data());
  }
  return out;
}

}  // namespace mm
