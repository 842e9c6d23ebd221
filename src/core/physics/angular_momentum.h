// Angular momentum of the body segments and of the whole body about its centre of mass (world frame;
// physics_features.h turns it into the root heading frame).
//
// For segment i with mass m_i, CoM c_i, velocity v_i, world principal axes A_i (BodyModel::segmentAxes), principal
// moments I_i and angular velocity w_i; body CoM c and velocity v:
//   L_i = A_i diag(I_i) A_i^T w_i  +  m_i (c_i - c) x (v_i - v)       (spin about its own CoM + orbital term)
//   L   = sum_i L_i                                                    (whole body about its CoM), kg m^2 / s.
// w_i comes from successive world rotations: w(f) = log(R(f+1) R(f-1)^T) / (2 dt) (one-sided at the two ends),
// then smoothed by the Savitzky-Golay filter (degree 0 derivative) of the same window as the velocities, which
// keeps a constant spin exact. Velocities are Savitzky-Golay first derivatives (derivative.h).
#pragma once

#include <Eigen/Core>

#include "core/physics/anthropometry.h"
#include "core/physics/center_of_mass.h"
#include "core/physics/derivative.h"

namespace mm {

// World angular velocity of each segment, frames x (3 * segments), rad/s.
Eigen::MatrixXd segmentAngularVelocities(const BodyTrajectories& trajectories, int segments,
                                         const SavitzkyGolayOptions& filter = {});

struct AngularMomentum {
  Eigen::MatrixXd segments;  // frames x (3 * segments): L_i about the body CoM, world, kg m^2/s
  Eigen::MatrixXd body;      // frames x 3: L about the body CoM, world, kg m^2/s
};

AngularMomentum angularMomentum(const BodyModel& body, const BodyTrajectories& trajectories,
                                const SavitzkyGolayOptions& filter = {});

// The same with the body's centre of mass given (centerOfMass(body, trajectories), frames x 3).
AngularMomentum angularMomentum(const BodyModel& body, const BodyTrajectories& trajectories, const Eigen::MatrixXd& com,
                                const SavitzkyGolayOptions& filter);

}  // namespace mm
