// A synthesised clip an animator can use as it is (beyond the paper, whose synthesis gives the blended tensor
// values on the reference timeline at the model's 30 Hz): blended timing, a blended skeleton, the blend's foot
// contacts, and any frame rate.
//
// - Cell weights: the product of the per-mode weights of its labels (MorphModel::synthesize's weights).
// - Timing (kBlended): each cell's warp (MorphModel::cellWarpTimes: its own frame at each timeline frame) in
//   seconds, blended with the cell weights (renormalised over the cells that have a warp), made increasing
//   (extrapolation never runs time backwards: at least kMinTimingRate of real time per timeline step), so a
//   halfway blend of a 2.0 s and a 3.0 s take lasts 2.5 s with its events in between (registration curves, Kovar
//   and Gleicher 2003). kReference: the timeline as it is, the reference take's timing.
// - Output frames: every 1/fps seconds of that timing, the timeline clip sampled there (slerp of 3-dof joints,
//   align/warp.h); fps 0 is the data set's source rate (120 Hz for HDM05 and CMU).
// - Skeleton: with a natural mode named "actor", each bone's length the actor-weighted mean of the actors' own
//   (directions of the reference skeleton; never below kMinBoneShare of the reference's under extrapolation), the
//   root translation scaled by the blended leg length over the weighted mean leg length (1 when interpolating).
// - Contacts: per foot point and timeline frame the vote of the cells' contacts with their weights clamped to
//   [0, 1] (extrapolation clamps the vote), in contact at half the weight or more, one-frame gaps and blips
//   removed, then carried to the output frames; pinY: where the sources' points stood, weighted.
// - Footplants (plantFeet): each contact span pinned at pinY with two-bone IK, corrections faded over 0.1 s
//   (physics/foot_plant.h); joints above the hips untouched.
// A model file of version 2 or older has no warps, contacts or bone lengths: the clip then keeps the reference
// timing and skeleton and has no contacts, and `notes` says so.
#pragma once

#include <Eigen/Core>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/morph/morph_model.h"
#include "core/physics/foot_skating.h"

namespace mm {

enum class SynthesisTiming { kReference, kBlended };

inline constexpr double kMinTimingRate = 0.1;  // of the timeline's own rate, under extrapolated timing
inline constexpr double kMinBoneShare = 0.1;   // of the reference bone length, under extrapolated lengths

struct ClipSynthesisOptions {
  SynthesisTiming timing = SynthesisTiming::kBlended;
  double fps = 0.0;  // 0: the data set's source rate
  bool blendSkeleton = true;
  bool plantFeet = true;  // footplant cleanup at the voted contacts (physics/foot_plant.h)
};

struct SynthesizedClip {
  Skeleton skeleton;               // the blended skeleton (the reference's channels and names)
  Motion motion;                   // at the output rate
  ContactMask contacts;            // per foot point of the skeleton (foot_skating.h order), per output frame
  std::vector<double> pinY;        // per foot point: world height where the sources' points stood, metres
  double seconds = 0.0;            // duration: (frames - 1) / fps
  std::vector<std::string> notes;  // what could not be done and why ("no foot contact in the vote", ...)
  // The footplant cleanup (0 spans when it was off or had no contact).
  int plantedSpans = 0;
  double plantResidualCm = 0.0;  // largest distance of a planted point from its pin
  double rootLoweringCm = 0.0;   // largest root lowering a leg needed
};

// Weight of every linear cell: the product of its labels' weights.
std::vector<double> cellWeights(const MorphModel& model, const std::vector<Eigen::VectorXd>& weights);

// Errors: synthesize's (weights of the wrong shape), a non-positive or absurd fps.
Result<SynthesizedClip> synthesizeClip(const MorphModel& model, const std::vector<Eigen::VectorXd>& weights,
                                       const ClipSynthesisOptions& options = {});

}  // namespace mm
