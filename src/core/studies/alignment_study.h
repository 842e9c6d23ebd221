// How well a data set's time alignment lines up the moments that matter: the spread of key events
// (align/key_events.h) over the aligned cells, for no alignment, linear time normalisation, the paper's alignment,
// the manifest's own and DTW with candidate feature sets on each style's own timeline (per-style take and mean
// template, dataset/manifest.h AlignmentReference), with the reconstruction error E of the data mode truncated
// to a few ranks, so that alignment choices are compared by what they do to the model as well.
//
// Each variant builds the model of the manifest with another [alignment], then finds the key events on every
// observed cell's aligned clip (the reference's timeline) and keeps, per style (the natural mode named "style";
// all cells when there is none), the events every cell of the style has: events differ between styles (a hand
// that rises to a shelf in one lowers to the floor in another). The mean spread of a variant is over the events
// every variant but "none" has (no alignment cuts longer clips at the reference's length, so it may lose late
// events; it is scored on those of the common events it has).
//
// The choice (what `modemorph manifest` writes): of all variants but "none" whose E is at every rank at most
// (1 + kAlignmentErrorSlack) times the paper's alignment's, the one with the least mean spread. The paper's own
// is always among them, and so is linear normalisation unless its E is worse: a set that no warp helps is
// normalised linearly, and an alignment is never chosen that makes the model worse than the paper's.
#pragma once

#include <string>
#include <vector>

#include "core/align/key_events.h"
#include "core/base/error.h"
#include "core/base/progress.h"
#include "core/dataset/manifest.h"
#include "core/morph/morph_model.h"

namespace mm {

// The slope limit of the candidates (align/slope_dtw.h): at most 2 steps in a row off the diagonal, slopes
// 1/3 .. 3. Takes of one style differ in length by far less than 3x, so the limit does not bind on real timing
// differences; it forbids one frame of a take absorbing a long stretch of another (a stall or a jump), and it
// spread the key events less than no limit on the HDM05 reach, kick and classes sets (docs/results.md).
inline constexpr int kChosenAlignmentRun = 2;
// The warp times of the candidates averaged over 5 frames (align/warp.h smoothWarpTimes): on takes with known warps
// this brings every moving frame within 1 frame of the truth (mean 0.15), against 1.46 frames without
// (tests/core/morph/known_warp_test.cpp).
inline constexpr int kChosenAlignmentSmooth = 2;
// A candidate may be chosen only when its E at every rank is within this share of the paper's alignment's.
inline constexpr double kAlignmentErrorSlack = 0.01;

struct AlignmentVariant {
  std::string name;  // "none", "linear", "dtw imdtw com_acc,feet_acc:2,hands_acc", "... per style, max_run 2"
  std::string role;  // "no alignment", "linear", "the paper's", "the manifest's", "candidate"
  AlignmentOptions options;
  std::vector<EventSpread> events;  // "<style>: <event>", those every observed cell of the style has
  double meanSpreadFraction = 0.0;  // mean of their spreads over the common events (fractions of the timeline)
  double meanSpreadFrames = 0.0;    // the same in frames of the timeline
  int scoredEvents = 0;             // common events this variant has
  // How alike the aligned cells' motion is frame by frame: the mean over the observed cells and timeline frames of
  // the paper's distance 1 - <F_c(t), F_s(t)>, with the paper's features (alignment defaults: forward windows of 4
  // frames) of each aligned clip and F_s(t) the normalised mean of its style's cells; the same features for every
  // variant, so that the variants compare (each DTW variant minimised its own features' distance along its path).
  double featureDistance = 0.0;
  std::vector<int> dataRanks;       // ranks of the data mode (data arrangement) at which E was measured
  std::vector<double> meanDegrees;  // E at those ranks (clamped to the mode's size)
};

struct AlignmentStudy {
  std::string dataSet;
  int cells = 0;  // observed cells
  int referenceFrames = 0;
  std::vector<AlignmentVariant> variants;
  int commonEvents = 0;  // events every variant but "none" has: the mean spreads are over these
  int best = 0;          // the variant with the smallest mean spread (not "none")
  int paper = 0;         // the paper's alignment (AlignmentOptions' defaults)
  int chosen = 0;        // what `modemorph manifest` writes (see above)
};

// What to try beside none, linear, the paper's alignment and the manifest's own.
struct AlignmentSearch {
  std::vector<std::string> features;  // feature sets (feature_set.h names) for the candidates
  std::vector<AlignmentReference> references = {AlignmentReference::kTake, AlignmentReference::kStyle,
                                                AlignmentReference::kMean};
  int maxRun = kChosenAlignmentRun;
  bool centreWindow = true;  // windows around each frame (align/feature_distance.h): no bias between speeds
  int smooth = kChosenAlignmentSmooth;
};

// Feature sets worth trying (feature_set.h names): the paper's, the hands' motion alone, hand positions and speeds
// with the feet's positions, the feet's motion alone, the centre of mass and the feet.
std::vector<std::string> candidateAlignmentFeatures();
// The default search: those sets onto the reference take, per style and as mean template, kChosenAlignmentRun.
AlignmentSearch defaultAlignmentSearch();

// Errors: the model builds' errors; no event common to every observed cell of a style.
Result<AlignmentStudy> studyAlignment(const Manifest& manifest, const std::vector<int>& dataRanks = {1, 5, 10},
                                      const AlignmentSearch& search = {}, const ProgressFn& progress = {});

// One table per study: the variants as rows (role, mean spread in fractions and frames, E at the ranks; the
// least spread and the chosen marked), then the spread of each event per variant.
std::string alignmentStudyMarkdown(const AlignmentStudy& study);
// The short form: none, linear, the paper's, the chosen features per style and as mean template, and the choice.
std::string alignmentSummaryMarkdown(const AlignmentStudy& study);

// "none", "linear", "dtw imdtw <features>[, per style|, mean template][, max_run k]".
std::string alignmentName(const AlignmentOptions& a);

}  // namespace mm
