// Normalising a clip's position and heading (the paper's step c): the root is moved so that its floor
// position (x, z) at frame 0 is the origin, height kept, and the whole clip is turned about the vertical
// axis Y, about that point, so that at frame 0 it faces +Z.
//
// Facing at frame 0: from the hips when the skeleton has them, forward = left x up with `left` the
// floor-projected vector from the right to the left hip joint centre (the origins of lfemur/rfemur, or of
// LeftUpLeg/RightUpLeg, LeftHip/RightHip for BVH naming); otherwise the root's world rotation applied to +Z,
// projected on the floor. (CMU and HDM05 skeletons stand facing +Z with the left hip at +X.)
//
// Channels: the root's translation channels (tx ty tz, all three needed) are rewritten as t' = C^T (p' - offset)
// and its rotation as M' = (rest C)^T R_y (rest C) M, carried as a quaternion and turned back into the root's
// own Euler order (rotations.h); angles stay continuous and next to the input's first frame. A root with fewer
// than three rotation dofs gets the closest rotation its dofs can express.
#pragma once

#include <Eigen/Core>

#include "core/base/error.h"
#include "core/motion/motion.h"
#include "core/motion/quat_motion.h"
#include "core/motion/skeleton.h"

namespace mm {

struct NormalizeOptions {
  bool moveToOrigin = true;  // floor position of the root at frame 0 -> (0, 0)
  bool turnToFacing = true;  // heading at frame 0 -> +Z
};

// The floor-projected forward direction (unit, y = 0) of a channel row; (0, 0, 1) when it is vertical.
Eigen::Vector3d facingDirection(const Skeleton& skeleton, const double* frame);

// Applies p -> yaw * p + shift to the whole clip (every frame) through the root's channels.
// Fails when the root lacks tx, ty or tz (for a non-zero shift or turn) or any rotation dof (for a turn).
Status transformRoot(const Skeleton& skeleton, QuatMotion& clip, double yawRadians, const Eigen::Vector3d& shift);

// In place on a QuatMotion (frame 0 is turned back into channels once, to find the hips).
Status normalizeRootAndFacing(const Skeleton& skeleton, QuatMotion& clip, const NormalizeOptions& options = {});

Result<Motion> normalizeRootAndFacing(const Skeleton& skeleton, const Motion& motion,
                                      const NormalizeOptions& options = {});

}  // namespace mm
