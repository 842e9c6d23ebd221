// Putting a clip's Euler angles on the branch nearest a seed frame without leaving the channels.
//
// A joint's rotation channels have more than one set of angles for the same rotation: every angle plus any
// multiple of 2 pi and, for 3 rotation channels with outer axis i, middle j and inner k, the other Euler
// solution (a + pi, pi - b, c + pi) when i != k and (a + pi, -b, c + pi) when i == k (rotations.h). 1- and
// 2-dof joints have only the 2 pi wraps. rebranchMotion picks, frame by frame, the candidate nearest the
// previous frame (sum of squared angle differences; frame 0 against `seed`), with the rule of rotations.h
// quaternionToEuler: each angle wrapped next to the previous one, and the other 3-dof solution only when it
// is strictly nearer. It is toMotion(toQuatMotion(motion), seed) without the two conversions: the same
// poses and the same branch, the angles unchanged up to the multiples of pi added (no round-off of a round
// trip through quaternions). One difference: at gimbal lock (middle angle at +-pi/2 for i != k, 0 or pi for
// i == k, where the two solutions meet in a continuum) the round trip keeps the previous frame's outer
// angle, this keeps the clip's own angles (the same pose).
#pragma once

#include "core/base/error.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"

namespace mm {

// In place; `seed` (a Motion row of the same skeleton, or nullptr) is the "previous frame" of frame 0
// (nullptr: frame 0's angles wrapped to (-pi, pi], the solution with the smaller sum of squares).
// Fails when a joint has no well-defined rotation layout (rotationLayout) or the width does not match.
Status rebranchMotion(const Skeleton& skeleton, Motion& motion, const double* seed);

}  // namespace mm
