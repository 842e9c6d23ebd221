// Synthesis quality of one data set: joint flips (physics/joint_flips.h) and foot skating (physics/foot_skating.h) of
// the original clips beside synthesised blends, from the model as built (lossless) and, optionally, from a truncated
// model.
//
// Foot skating is measured twice. Own contacts: the detector (foot_skating.h) on the clip itself; but a blend whose
// feet bob up and down by a few cm (blended angles do not keep a foot on the floor) has few such frames, and so few
// slide samples. Inherited contacts: all clips share the reference's timeline, so a blend's foot point should stand
// in frame f when the cells it blends stand there: weighting each cell by |product of its labels' weights|, the
// point is in contact when cells holding at least half of that weight are; the blend's slide is measured at those
// frames (its own vertical motion ignored). For the originals both are the same.
// The originals are the model's aligned clips (preprocessed, time-warped onto the reference: what the model
// reproduces). The blends, from the mode names and labels of any manifest (the other modes held at the reference
// cell's labels unless said otherwise):
//   "mean"                       every mode uniform;
//   "halfway <a> / <b>"          the first two labels of the style mode (the mode named "style", else the first
//                                natural mode with two labels or more), 0.5 each;
//   "extrapolated <a> 1.5 / <b> -0.5" and the mirror one;
//   "halfway actors <a> / <b>"   and "extrapolated actors 1.5 / -0.5", when the actor mode has two labels or more.
// A blend's flips are frames where a joint jumps by more than the threshold and more than that joint ever jumps in
// the originals. Every blend is also synthesised as `synth` writes it (clip_synthesis.h), and its slide measured at
// the contacts its cells vote for, before and after the footplant cleanup.
#pragma once

#include <string>
#include <vector>

#include "core/morph/morph_model.h"
#include "core/physics/foot_skating.h"
#include "core/physics/joint_flips.h"

namespace mm {

struct BlendStudyOptions {
  double flipDegrees = kFlipDegreesPerFrame;
  FootSkatingOptions skating;
};

struct BlendRow {
  std::string blend;    // "originals (40 clips)", "mean", "halfway grabHighR / depositFloorR", ...
  std::string weights;  // per mode, e.g. "actor=bd style=grabHighR:0.5,depositFloorR:0.5 repetition=1"
  std::string model;    // "lossless" or e.g. "hooi 10 x 20 x 5 x 2 x 4"
  int clips = 1;
  int frames = 0;  // all clips together
  int flipFrames = 0;
  int contactFrames = 0;  // foot-point frames in contact, summed over points (and clips)
  double maxJumpDegrees = 0.0;
  std::string maxJumpJoint;
  SlideStats slide;                // own contacts (the detector on this clip), pooled over every foot point (and clip)
  int inheritedContactFrames = 0;  // contacts of the source clips (see below), summed over points
  SlideStats inheritedSlide;       // the slide at those frames
  SlideStats worstPoint;           // the foot point with the largest mean slide
  std::string worstPointName;
  // The clip as `synth` writes it (morph/clip_synthesis.h: blended timing and skeleton, the source rate) at its
  // voted contacts, without and with the footplant cleanup. Blends only (usable = false for the originals).
  bool usable = false;
  double usableFps = 0.0;
  int votedContactFrames = 0;  // summed over the foot points
  SlideStats unplantedSlide, plantedSlide;
  double plantedHeightErrorCm = 0.0;  // largest |height - pin height| of a point over its voted contact frames
};

struct BlendStudy {
  std::string name, representation;
  double flipDegrees = kFlipDegreesPerFrame;
  FootSkatingOptions skating;
  std::vector<double> allowedJump;        // per joint: its largest jump in the originals, degrees
  std::vector<ContactMask> cellContacts;  // per cell: the detector's contact frames of its original
  std::vector<BlendRow> rows;             // originals first, then the blends of every model
};

// The blend weights described above for a model's modes and reference cell: (name, weights text, vectors).
struct BlendSpec {
  std::string name, weights;
  std::vector<Eigen::VectorXd> vectors;
};
std::vector<BlendSpec> standardBlends(const MorphModel& model);

// `model` must be built from its manifest (it has the originals); its current truncation synthesises the blends,
// labelled `modelLabel` (e.g. "lossless").
Result<BlendStudy> studyBlends(const MorphModel& model, const std::string& modelLabel,
                               const BlendStudyOptions& options = {});
// Adds the blends of another model of the same set (e.g. after applyDecomposition), labelled `modelLabel`.
Status addBlendRows(BlendStudy& study, const MorphModel& model, const std::string& modelLabel);

std::string blendStudyMarkdown(const std::vector<BlendStudy>& studies);
std::string blendStudyCsv(const std::vector<BlendStudy>& studies);

}  // namespace mm
