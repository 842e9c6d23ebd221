// Time warping a clip onto a reference clip's timeline along a DTW path (paper section 3: every clip of a class
// is aligned to one reference before the tensor is built).
//
// For reference frame r the other clip's time is the mean of the frames matched with r along the path (a
// fractional frame index); the times are then made monotone non-decreasing. The other clip is sampled at these
// times: translations and `l` dofs linearly, the rotation of each joint with 3 rotation channels by slerp of the
// quaternions of its channel rotation M (rotations.h), converted back to the joint's channels (the solution nearest
// the linearly interpolated angles, so angles stay continuous); joints with 1 or 2 rotation channels linearly
// (exact for 1 dof; keeps 2-dof joints on the rotations their channels can express).
// The result has the reference's frame count and frame rate.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/align/dtw.h"
#include "core/base/error.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"

namespace mm {

// Which side of the path (i = first sequence, j = second) is the reference.
enum class Reference { kFirst, kSecond };

// Fractional frames of the other sequence, one per reference frame; the path must be valid for
// (referenceFrames, otherFrames) in the order given by `reference`.
Result<std::vector<double>> warpTimes(const WarpPath& path, int firstFrames, int secondFrames,
                                      Reference reference = Reference::kFirst);

// Warp times smoothed by a moving average of 2 halfWidth + 1 frames (the window shrinks symmetrically at the ends,
// so the first and last times stay): a DTW path is a staircase of whole frames, a recorded motion's timing is
// smooth, and the average removes the half-frame stairs (tests/core/morph/known_warp_test.cpp). The result stays
// non-decreasing. halfWidth 0 leaves the times as they are.
std::vector<double> smoothWarpTimes(const std::vector<double>& times, int halfWidth);

// The clip sampled at fractional frames `times` (each in [0, frames-1]); fps of the result = `fps`.
Result<Motion> sampleMotion(const Skeleton& skeleton, const Motion& motion, const std::vector<double>& times,
                            double fps);

// warpTimes + sampleMotion: `other` on the reference's timeline. `reference` says which side of the path the
// reference clip (referenceFrames frames at referenceFps) is on.
Result<Motion> warpToReference(const Skeleton& skeleton, const Motion& other, const WarpPath& path, int referenceFrames,
                               double referenceFps, Reference reference = Reference::kFirst);

}  // namespace mm
