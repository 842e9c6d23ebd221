// Kinematic frame features in the motion-aligned local frame (the root-heading frame).
//
// For frame t with root world rotation R0(t), the heading yaw(t) is the angle about +Y of R0(t) * (0,0,1)
// projected on the floor (center_of_mass.h headingOf, unwrapped; the physics features use the same frame).
// A world vector v is expressed locally as Ry(-yaw(t)) * v; a world point p as Ry(-yaw(t)) * (p - floor(t)) with
// floor(t) = (root.x, 0, root.z). Velocities and accelerations are differentiated in world space with the
// Savitzky-Golay filter of derivative.h (cubic over 0.1 s; m/s and m/s^2) and then expressed in frame t's heading
// frame, so they carry no pseudo-forces from the turning frame.
// Hands are the origins of lhand/rhand (wrists), feet the origins of lfoot/rfoot (ankles); BVH names
// (LeftHand, LeftFoot, ...) are accepted too.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/motion/kinematics.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"

namespace mm {

class FeatureExtractor;

// Heading yaw of each frame, radians.
std::vector<double> headingYaw(const Skeleton& skeleton, const Motion& motion);

// Index of the first joint found among `names` (case-insensitive), or an Error naming them.
Result<int> findAnyJoint(const Skeleton& skeleton, const std::vector<std::string>& names);

// World positions of `joints` for every frame: frames x (3 * joints.size()).
RowMatrix worldPositions(const Skeleton& skeleton, const Motion& motion, const std::vector<int>& joints);

// Expresses frames x (3k) world vectors in each frame's heading frame; for points, `floor` (the root's world
// position per frame, x and z in columns 0 and 2) is subtracted first; nullptr for vectors.
RowMatrix toHeadingFrame(const RowMatrix& world, const std::vector<double>& yaw, const RowMatrix* floor);

// hands_* / feet_*: `order` 0 positions, 1 velocities, 2 accelerations; frames x 6 (left xyz, right xyz).
Result<RowMatrix> limbFeature(const Skeleton& skeleton, const Motion& motion, bool hands, int order);
// The same from the clip's poses (kinematics.h poseTrack).
Result<RowMatrix> limbFeature(const Skeleton& skeleton, const Motion& motion, const std::vector<Pose>& poses,
                              bool hands, int order);

// rotations: rotation vector (axis * angle) of every non-root joint's local rotation, and of the root's rotation
// with its heading removed; frames x 3 * (joints with rotation channels).
Result<RowMatrix> rotationFeature(const Skeleton& skeleton, const Motion& motion);

// Registers hands_pos/vel/acc, feet_pos/vel/acc and rotations.
void registerKinematicFeatures(FeatureExtractor& extractor);

}  // namespace mm
