// Forward kinematics over a built Skeleton (see skeleton.h for the convention).
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <vector>

#include "core/motion/motion.h"
#include "core/motion/skeleton.h"

namespace mm {

// Rotation about x, y or z (axis 0, 1, 2) by `radians`.
Eigen::Matrix3d axisRotation(int axis, double radians);

// M(j) for one joint from its rotation channels in `frame` (a full frame row).
Eigen::Matrix3d channelRotation(const Skeleton& skeleton, int joint, const double* frame);

// rest * axis * M * axis^-1: the joint's rotation relative to its parent.
Eigen::Matrix3d localRotation(const Skeleton& skeleton, int joint, const double* frame);

// Translation channels (tx, ty, tz) of a joint, in the joint's axis frame, and its `l` value (0 if none).
Eigen::Vector3d channelTranslation(const Skeleton& skeleton, int joint, const double* frame);
double channelLength(const Skeleton& skeleton, int joint, const double* frame);

// World rotations and joint origins of one frame.
struct Pose {
  std::vector<Eigen::Matrix3d> rotation;  // world rotation of each joint
  std::vector<Eigen::Vector3d> origin;    // world position of each joint's origin (pivot), metres
  std::vector<Eigen::Vector3d> tip;       // world position of each joint's segment end (= origin if none)
};

// Fills `pose` (resized once; no allocation when already sized).
void computePose(const Skeleton& skeleton, const double* frame, Pose& pose);
Pose computePose(const Skeleton& skeleton, const double* frame);

// computePose of every frame of a clip (one forward-kinematics pass that several features can share).
std::vector<Pose> poseTrack(const Skeleton& skeleton, const Motion& motion);

// Joint origins for every frame: frames x (3 * joints), row = [x0 y0 z0 x1 y1 z1 ...].
Eigen::MatrixXd jointOrigins(const Skeleton& skeleton, const Motion& motion);
// Segment ends (tips) for every frame, same layout.
Eigen::MatrixXd jointTips(const Skeleton& skeleton, const Motion& motion);

// All frames' world positions of origins and of tips with a non-zero segment: the points a viewer draws.
// Returns frames x (3 * points); `names` (optional) receives one label per point.
Eigen::MatrixXd allPoints(const Skeleton& skeleton, const Motion& motion, std::vector<std::string>* names = nullptr);

// The height of the skeleton standing in its rest pose (all channels zero): highest minus lowest point, metres.
double restHeight(const Skeleton& skeleton);

}  // namespace mm
