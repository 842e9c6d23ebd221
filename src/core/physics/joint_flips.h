// Joint flips: frames where a joint's rotation jumps between consecutive frames by more than a real joint turns in
// one frame. Blends of Euler angles can flip (an angle wrapping by 360 degrees, or the other of the two Euler
// solutions of a pose); quaternion blends should not.
//
// The jump of joint j at frame t >= 1 is the geodesic angle between its local rotations (localRotation: relative to
// its parent, the root's relative to the world) at t-1 and t: acos((trace(R_{t-1}^T R_t) - 1) / 2), in degrees.
// A frame is a flip frame when some joint jumps by more than `thresholdDegrees` AND by more than `allowed[j]` (the
// largest jump of that joint in the original clips, when given): a jump the originals themselves make is no flip.
#pragma once

#include <string>
#include <vector>

#include "core/motion/motion.h"
#include "core/motion/skeleton.h"

namespace mm {

inline constexpr double kFlipDegreesPerFrame = 45.0;  // at 30 Hz: 1350 degrees/s (fast real arm swings reach 30)

struct JointJumps {
  int frames = 0;
  int flipFrames = 0;           // frames over the threshold (and the allowed jump)
  double maxJumpDegrees = 0.0;  // largest jump of any joint
  std::string maxJoint;         // where it happened
  int maxFrame = -1;
  std::vector<double> perJointMax;  // largest jump of every joint, degrees
};

// `allowed` (optional): per joint, jumps up to this are never flips (e.g. the originals' perJointMax).
JointJumps measureJointJumps(const Skeleton& skeleton, const Motion& motion, double thresholdDegrees,
                             const std::vector<double>* allowed = nullptr);

}  // namespace mm
