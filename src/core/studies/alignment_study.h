// How well a data set's time alignment lines up the moments that matter: the spread of key events
// (align/key_events.h) over the aligned cells, beside the same spread after linear time normalisation, and the
// reconstruction error E of the data mode truncated to a few ranks, so that alignment choices can be compared by
// what they do to the model as well.
//
// Each variant builds the model of the manifest with another [alignment] (linear; the manifest's own; DTW with each
// candidate feature set, the manifest's algorithm and window), then finds the key events on every observed cell's
// aligned clip (the reference's timeline) and keeps, per style (the natural mode named "style"; all cells when
// there is none), the events every cell of the style has: events differ between styles (a hand that rises to a
// shelf in one lowers to the floor in another). The best variant is the one
// whose events spread least on average, over the events every variant has.
#pragma once

#include <string>
#include <vector>

#include "core/align/key_events.h"
#include "core/base/error.h"
#include "core/base/progress.h"
#include "core/dataset/manifest.h"
#include "core/morph/morph_model.h"

namespace mm {

struct AlignmentVariant {
  std::string name;                 // "linear", or the manifest's: "dtw imdtw com_acc,feet_acc:2,hands_acc"
  std::vector<EventSpread> events;  // "<style>: <event>", those every observed cell of the style has
  double meanSpreadFraction = 0.0;  // mean of their spreads (fractions of the timeline)
  std::vector<int> dataRanks;       // ranks of the data mode (data arrangement) at which E was measured
  std::vector<double> meanDegrees;  // E at those ranks (clamped to the mode's size)
};

struct AlignmentStudy {
  std::string dataSet;
  int cells = 0;  // observed cells
  int referenceFrames = 0;
  std::vector<AlignmentVariant> variants;  // linear, the manifest's alignment when it is not linear, candidates
  int commonEvents = 0;                    // events every variant has: the mean spreads are over these
  int best = 0;                            // the variant with the smallest mean spread
};

// Feature sets worth trying for DTW beside a manifest's own (feature_set.h names): the hands' motion alone,
// hand positions and speeds with the feet's positions, the feet's motion alone, the centre of mass and the feet.
std::vector<std::string> candidateAlignmentFeatures();

// Errors: the model builds' errors; no event common to every observed cell.
// `candidates`: feature sets for more DTW variants (those equal to the manifest's are skipped).
Result<AlignmentStudy> studyAlignment(const Manifest& manifest, const std::vector<int>& dataRanks = {1, 5, 10},
                                      const std::vector<std::string>& candidates = {}, const ProgressFn& progress = {});

// One table per study: the variants as rows, the mean spread, E at the ranks, and the spread of each event.
std::string alignmentStudyMarkdown(const AlignmentStudy& study);

}  // namespace mm
