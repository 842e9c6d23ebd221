// Footplant cleanup as Kovar, Schreiner and Gleicher 2002 ("Footskate cleanup for motion capture editing") do it:
// every contact span of a foot point is pinned to one floor position and the leg is solved with analytic two-bone
// IK (motion/two_bone_ik.h), the root lowered where a leg cannot reach.
//
// Foot points and the contact mask are those of foot_skating.h (ankle = origin of lfoot / rfoot, ball = origin of
// ltoes / rtoes, BVH names too; ContactMask rows in FootSkating::points order). The leg of a side is the ankle
// joint's parent (knee: ltibia, LeftLeg) and grandparent (hip: lfemur, LeftUpLeg); the foot turns at the ankle.
//
// Spans and pins. A span is a run of contact frames of one point; runs at most bridgeSeconds apart form one span
// (contact detectors flicker: gaps of a frame or two inside one stance are common). Its pin is the mean
// of the point's x and z over its contact frames, at the height pinHeights[point] (world y, metres). The foot is
// rigid and the two means need not be a foot length apart, so a ball pin whose span overlaps an ankle span of its
// foot is moved horizontally, at its height, to where the foot with the ankle on that pin puts the ball.
// Fades. A span's weight is 1 over it and falls to 0 over fadeFrames = round(fadeSeconds * fps) frames before and
// after it (raised cosine). Outside a span the point is corrected by weight w times the offset it needs at the
// span's nearest end (pin minus its position there; two fades of one point averaged by weight, at most 1 in sum):
// the correction blends the pin with the point's unconstrained trajectory, meeting the pin at the span's ends (an
// absolute blend of pin and unconstrained position would drag a foot that still swings fast before touch-down).
// Targets. Per side and frame, with Wa the ankle's weight and ca, cb the ankle's and the ball's corrections, the
// ankle's wish is ankle + ca + (1 - Wa) cb (a pinned ankle holds; a ball pinned alone carries the foot with it).
// Where the ball is inside a span the ankle target is the wish moved onto the sphere of the foot's length about the
// ball's target, so the foot turns about a pinned ball without its sliding; this hold is 0 where only the ankle is
// inside a span and ramps in time across the frames between (times the ball's weight). The leg is solved for the
// ankle target; then, when the ball has weight Wb > 0, the foot joint turns (within its channels) from the rotation
// it inherits towards its input world rotation turned to aim the ball at its target, by slerp with weight Wb.
// Frames where no point of a side has weight keep that leg's channels exactly.
// Reach. Per leg the allowed hip-ankle distance is the largest one of the input clip, at most maxExtension of the
// leg's full reach (two_bone_ik.h); the IK never goes beyond it. Where a target fixed in the world (a point inside
// its span) is farther, the root is lowered (world -y, through its translation channels; a root without tx, ty, tz
// stays) just enough, the per-frame lowering widened by a running maximum and smoothed by a raised-cosine window,
// both over fadeFrames (so never less than needed). A target out of reach horizontally is not chased by the root.
// Only the root translation and the hip, knee and ankle channels of a side with a weighted point change; every
// other joint (spine, neck, head, arms, toes) keeps its channels bit for bit. Deterministic.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"
#include "core/physics/foot_skating.h"

namespace mm {

inline constexpr double kFootPlantFadeSeconds = 0.1;     // Kovar et al. and engine foot locking blend over ~0.1 s
inline constexpr double kFootPlantMaxExtension = 1.0;    // the input's own largest reach is the limit
inline constexpr double kFootPlantBridgeSeconds = 0.05;  // detector gaps inside one contact (0: none)

struct FootPlantOptions {
  double fadeSeconds = kFootPlantFadeSeconds;      // >= 0; 0: corrections switch on and off at the span ends
  double maxExtension = kFootPlantMaxExtension;    // in (0, 1]: the allowed reach's cap, share of the full reach
  double bridgeSeconds = kFootPlantBridgeSeconds;  // >= 0: contact runs of a point this close form one span
};

// One pinned span of one foot point.
struct FootPin {
  int point = 0;       // index in FootSkating::points order (the mask's row)
  int firstFrame = 0;  // the span's first and last contact frame
  int lastFrame = 0;
  Eigen::Vector3d position = Eigen::Vector3d::Zero();  // world, metres
};

struct FootPlantResult {
  Motion motion;                    // the cleaned clip (the input itself when there is no span)
  int spans = 0;                    // contact spans pinned, over all points
  int fadeFrames = 0;               // frames of each fade at the clip's fps
  int bridgeFrames = 0;             // the longest gap bridged inside a span, frames
  std::vector<FootPin> pins;        // every span (ball pins as fitted), by point, then by frame
  std::vector<std::string> points;  // the foot points' names ("left ankle", ...), the mask's row order
  double maxResidualCm = 0.0;       // largest distance of a point from its pin over its contact frames
  double maxRootLoweringCm = 0.0;   // largest root adjustment (lowering) over the frames
};

// pinHeights: one world y per foot point (metres), or empty for each point's lowest y over the clip. Errors: what
// measureFootSlideAt refuses (no foot joints, fewer than 2 frames, a bad fps, a mask not of one row per foot point
// and one entry per frame), pinHeights of another size or not finite, a negative or non-finite fadeSeconds,
// maxExtension outside (0, 1], a leg without hip and knee above its ankle (twoBoneChain), a ball joint that is
// not below its ankle joint.
Result<FootPlantResult> plantFeet(const Skeleton& skeleton, const Motion& motion, const ContactMask& contacts,
                                  const std::vector<double>& pinHeights = {}, const FootPlantOptions& options = {});

}  // namespace mm
