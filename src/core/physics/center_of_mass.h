// Segment and whole-body centres of mass over a clip, and the root heading frame.
//
// Data flow: Skeleton + Motion -(forward kinematics, one pass)-> BodyTrajectories (every segment's CoM and
// world rotation per frame, root heading) -> whole-body CoM (this file), angular momentum
// (angular_momentum.h), and the features of physics_features.h.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/motion/motion.h"
#include "core/motion/skeleton.h"
#include "core/physics/anthropometry.h"

namespace mm {

struct BodyTrajectories {
  Eigen::MatrixXd segmentCenters;  // frames x (3 * segments), world, metres
  Eigen::MatrixXd rotations;       // frames x (9 * segments): world rotation of each segment's rotation joint,
                                   // column 9 s + 3 r + c holds R(r, c) (frames contiguous)
  Eigen::VectorXd heading;         // root yaw per frame, radians (see headingOf)
  double fps = 120.0;

  int frameCount() const { return static_cast<int>(segmentCenters.rows()); }
  Eigen::Matrix3d rotation(int frame, int segment) const;
};

// One forward-kinematics pass over the clip, several frames at a time (body_batch.h); the same as the per-frame
// poses' within rounding.
BodyTrajectories bodyTrajectories(const BodyModel& body, const Skeleton& skeleton, const Motion& motion);
// The same from already computed poses (poseTrack) of a clip at `fps`.
BodyTrajectories bodyTrajectories(const BodyModel& body, const std::vector<Pose>& poses, double fps);

// Whole-body CoM per frame, frames x 3 (world, metres): sum of m_i c_i / M.
Eigen::MatrixXd centerOfMass(const BodyModel& body, const BodyTrajectories& trajectories);

// Root heading: the angle about +Y of the root's forward axis (ASF +Z turned by the root's world rotation,
// projected on the floor), atan2(f.x, f.z). When the forward axis is (nearly) vertical the previous frame's value
// is kept. Unwrapped over time (no 2 pi jumps).
double headingOf(const Eigen::Matrix3d& rootRotation, double previous);

// Turns rows of 3-vectors (frames x 3k) into the heading frame: v_local = Ry(-heading[f]) * v. A clip turned about
// Y and moved on the floor gives the same local vectors.
Eigen::MatrixXd toHeadingFrame(const Eigen::MatrixXd& vectors, const Eigen::VectorXd& heading);

// cos and sin of the heading per frame, made once for several toHeadingFrame calls.
struct HeadingTurn {
  Eigen::ArrayXd cos, sin;
};
HeadingTurn headingTurn(const Eigen::VectorXd& heading);
Eigen::MatrixXd toHeadingFrame(const Eigen::MatrixXd& vectors, const HeadingTurn& turn);

}  // namespace mm
