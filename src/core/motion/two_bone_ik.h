// Analytic two-bone inverse kinematics for a chain upper -> middle -> end joint (hip -> knee -> ankle), the leg
// solver of footskate cleanup (Kovar, Schreiner and Gleicher 2002).
//
// The points are joint origins (pivots, metres, world frame): a = origin(upper), b = origin(middle),
// c = origin(end). The middle joint turns only about its hinge axis n (world):
//   one rotation channel: the channel's axis, rest(middle) * C(middle) * e_axis in the parent's frame (the ASF
//                         knee's rx, whatever its bone frame C);
//   two or three:         the normal of the current plane of a, b and c, (b - a) x (c - b); with the leg straight
//                         (sine of the bend below kTwoBoneStraightSine) the x axis of the middle joint's bone frame,
//                         rest * C * e_x in the parent's frame (the flexion axis of ASF and BVH knees).
// Turning the knee by an angle t about n gives |c - a|^2 = |u|^2 + |v|^2 + 2 (k + A cos t + B sin t) with
// u = b - a, v = c - b and k, A, B from v's parts along and across n, so the knee angle that puts c at the
// distance d from a is closed form (law of cosines, generalised to a hinge not perpendicular to the bones). Of the
// two solutions the one on the input's side of the straight leg is taken (the knee never folds the other way).
// Then the upper joint turns by the shortest rotation that carries c onto the ray from a through the target.
//
// Reach: the full reach is the largest |c - a| the hinge allows (the bone lengths' sum |u| + |v| when n is
// perpendicular to both bones, as for ASF and BVH knees); the target's distance from a is clamped to
// [the smallest reach, maxExtension * full reach], so the leg is never straighter than that (no knee pop).
// New rotations are written back into the frame's channels with quaternionToEuler (joints with fewer than three
// rotation channels get the closest rotation their channels can hold; the residual says what that cost), with the
// input's angles as the continuity reference. Only the channels of the upper and middle joints change.
// Deterministic: no iteration, no randomness; the same frame and target give the same bits.
#pragma once

#include <Eigen/Core>

#include "core/base/error.h"
#include "core/motion/rotations.h"
#include "core/motion/skeleton.h"

namespace mm {

inline constexpr double kTwoBoneMaxExtension = 0.999;  // default: at most 99.9 % of the full reach
inline constexpr double kTwoBoneStraightSine = 1e-6;   // below this sine of the bend the plane normal is unreliable

// Joint indices and rotation layouts of one chain; make it with twoBoneChain.
struct TwoBoneChain {
  int upper = -1;   // e.g. lfemur / LeftUpLeg
  int middle = -1;  // e.g. ltibia / LeftLeg, the child of upper
  int end = -1;     // e.g. lfoot / LeftFoot, the child of middle
  RotationLayout upperLayout;
  RotationLayout middleLayout;
};

// The chain whose end joint is `end`: its parent (middle) and grandparent (upper). Errors: `end` out of range, too
// few ancestors, the upper joint being the root (turning it would move the whole body), an upper or middle joint
// without rotation channels or with a layout rotationLayout refuses.
Result<TwoBoneChain> twoBoneChain(const Skeleton& skeleton, int end);

struct TwoBoneIkOptions {
  double maxExtension = kTwoBoneMaxExtension;  // share of the full reach, in (0, 1]
};

struct TwoBoneIkResult {
  double residualMetres = 0.0;   // |c - target| after the solve (0 when reached)
  double fullReachMetres = 0.0;  // the largest |c - a| the middle joint's hinge allows
  double reachMetres = 0.0;      // |c - a| asked of the chain: the target's distance after clamping
  bool clamped = false;          // the target was outside [smallest reach, maxExtension * full reach]
};

// The full reach of the chain in `frame` (constant over frames for a one-channel hinge; |u| + |v| otherwise).
double twoBoneFullReach(const Skeleton& skeleton, const TwoBoneChain& chain, const double* frame);

// Turns the chain's upper and middle joints in `frame` (a full frame row, written in place) so that the end joint's
// origin reaches `target` (world, metres), or comes as close as the reach limit allows. Errors: a chain that does
// not fit the skeleton, a non-finite target, maxExtension outside (0, 1]; the frame is unchanged then.
Result<TwoBoneIkResult> solveTwoBoneIk(const Skeleton& skeleton, const TwoBoneChain& chain,
                                       const Eigen::Vector3d& target, double* frame,
                                       const TwoBoneIkOptions& options = {});

// The channel rotation M (as a unit quaternion) that gives `joint` the rotation `local` relative to its parent:
// the inverse of localRotation, M = C^T rest^T local C.
Eigen::Quaterniond channelQuaternionOfLocal(const Skeleton& skeleton, int joint, const Eigen::Matrix3d& local);

}  // namespace mm
