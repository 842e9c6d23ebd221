#include "core/center_of_mass.h"

#include <cmath>
#include <numbers>

#include "core/kinematics.h"

namespace mm {

BodyTrajectories bodyTrajectories(const BodyModel& body, const Skeleton& skeleton, const Motion& motion) {
  return bodyTrajectories(body, poseTrack(skeleton, motion), motion.fps);
}

BodyTrajectories bodyTrajectories(const BodyModel& body, const std::vector<Pose>& poses, double fps) {
  const int frames = static_cast<int>(poses.size());
  const int segs = body.segmentCount();
  BodyTrajectories t;
  t.fps = fps;
  t.segmentCenters.resize(frames, 3 * segs);
  t.rotations.resize(static_cast<size_t>(frames) * static_cast<size_t>(segs));
  t.heading.resize(frames);
  double previous = 0.0;
  for (int f = 0; f < frames; ++f) {
    const Pose& pose = poses[static_cast<size_t>(f)];
    for (int s = 0; s < segs; ++s) {
      t.segmentCenters.block<1, 3>(f, 3 * s) = body.segmentCenter(s, pose).transpose();
      const int j = body.segments[static_cast<size_t>(s)].rotationJoint;
      t.rotations[static_cast<size_t>(f) * static_cast<size_t>(segs) + static_cast<size_t>(s)] =
          pose.rotation[static_cast<size_t>(j)];
    }
    previous = headingOf(pose.rotation[0], previous);
    t.heading[f] = previous;
  }
  return t;
}

Eigen::MatrixXd centerOfMass(const BodyModel& body, const BodyTrajectories& trajectories) {
  const int frames = trajectories.frameCount();
  Eigen::MatrixXd com = Eigen::MatrixXd::Zero(frames, 3);
  for (int s = 0; s < body.segmentCount(); ++s)
    com += body.segments[static_cast<size_t>(s)].mass * trajectories.segmentCenters.middleCols(3 * s, 3);
  return com / body.totalMass;
}

double headingOf(const Eigen::Matrix3d& rootRotation, double previous) {
  const Eigen::Vector3d f = rootRotation * Eigen::Vector3d::UnitZ();
  if (std::hypot(f.x(), f.z()) < 1e-6) return previous;
  double h = std::atan2(f.x(), f.z());
  // Unwrap: the representative of h nearest to the previous heading.
  const double twoPi = 2.0 * std::numbers::pi;
  h += twoPi * std::round((previous - h) / twoPi);
  return h;
}

Eigen::MatrixXd toHeadingFrame(const Eigen::MatrixXd& vectors, const Eigen::VectorXd& heading) {
  Eigen::MatrixXd out(vectors.rows(), vectors.cols());
  for (Eigen::Index f = 0; f < vectors.rows(); ++f) {
    // Ry(-h): x' = cos h x - sin h z, z' = sin h x + cos h z.
    const double c = std::cos(heading[f]), s = std::sin(heading[f]);
    for (Eigen::Index k = 0; k + 2 < vectors.cols(); k += 3) {
      const double x = vectors(f, k), y = vectors(f, k + 1), z = vectors(f, k + 2);
      out(f, k) = c * x - s * z;
      out(f, k + 1) = y;
      out(f, k + 2) = s * x + c * z;
    }
  }
  return out;
}

}  // namespace mm
