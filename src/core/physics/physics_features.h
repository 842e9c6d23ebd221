// The paper's physics-based features (section 3.3) over a clip, in one call:
// whole-body centre of mass, its velocity and acceleration, angular momentum of every segment and of the whole
// body about the CoM, the root heading frame, and the flight phases.
//
// Local ("heading") frame: world vectors turned by Ry(-heading), heading = root yaw per frame (center_of_mass.h),
// so the features do not depend on where the clip starts or which way it faces. Derivatives are taken in the world
// frame and then turned (the pseudo-forces of the turning frame are left out, as in the paper).
//
// For DTW (one row per frame, Eigen::MatrixXd frames x 3):
//   auto acc = mm::comAccelerationFeature(skeleton, motion);    // Result<MatrixXd>: local CoM acceleration, m/s^2
//   auto L   = mm::angularMomentumFeature(skeleton, motion);    // Result<MatrixXd>: local whole-body L, kg m^2/s
// or, for several features of one clip at once (one FK pass), computePhysicsFeatures(...) and its members.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/base/error.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"
#include "core/physics/anthropometry.h"
#include "core/physics/derivative.h"
#include "core/physics/flight.h"

namespace mm {

struct PhysicsOptions {
  BodyOptions body;             // body mass (75 kg) and sex (male)
  SavitzkyGolayOptions filter;  // cubic over 0.1 s
  FlightOptions flight;
  bool segmentMomenta = true;   // fill segmentAngularMomentum (frames x 48)
  bool angularMomentum = true;  // false: leave angularMomentum, localAngularMomentum, segmentAngularMomentum empty
                                // (the CoM features alone cost far less)
};

struct PhysicsFeatures {
  double fps = 120.0;
  Eigen::MatrixXd com;                     // frames x 3, world, m
  Eigen::MatrixXd comVelocity;             // frames x 3, world, m/s
  Eigen::MatrixXd comAcceleration;         // frames x 3, world, m/s^2
  Eigen::VectorXd heading;                 // root yaw, radians, unwrapped
  Eigen::MatrixXd localComVelocity;        // frames x 3, heading frame
  Eigen::MatrixXd localComAcceleration;    // frames x 3, heading frame
  Eigen::MatrixXd angularMomentum;         // frames x 3, whole body about the CoM, world, kg m^2/s
  Eigen::MatrixXd localAngularMomentum;    // frames x 3, heading frame
  Eigen::MatrixXd segmentAngularMomentum;  // frames x (3 * segments), heading frame (see BodyModel::segments)
  std::vector<FrameInterval> flight;       // flight phases from comAcceleration
};

// Errors: skeleton without the CMU/HDM05 bone names, bad mass, motion whose width is not the skeleton's dofs,
// fps not positive.
Result<PhysicsFeatures> computePhysicsFeatures(const Skeleton& skeleton, const Motion& motion,
                                               const PhysicsOptions& options = {});
// The same for an already built body model (no error paths except the motion checks).
Result<PhysicsFeatures> computePhysicsFeatures(const BodyModel& body, const Skeleton& skeleton, const Motion& motion,
                                               const PhysicsOptions& options = {});

// The same from the clip's poses (poseTrack(skeleton, motion)), computed once for several features.
Result<PhysicsFeatures> computePhysicsFeatures(const BodyModel& body, const Skeleton& skeleton, const Motion& motion,
                                               const std::vector<Pose>& poses, const PhysicsOptions& options = {});

// DTW features: frames x 3, heading frame.
Result<Eigen::MatrixXd> comAccelerationFeature(const Skeleton& skeleton, const Motion& motion,
                                               const PhysicsOptions& options = {});
Result<Eigen::MatrixXd> angularMomentumFeature(const Skeleton& skeleton, const Motion& motion,
                                               const PhysicsOptions& options = {});

}  // namespace mm
