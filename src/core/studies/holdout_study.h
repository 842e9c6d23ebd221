// The honest check of sparse-data completion: hide cells that exist, estimate them by low-rank tensor completion
// (core/morph/morph_completion.h), and compare each hidden cell with its real clip (preprocessed and aligned to the
// reference, exactly as the model holds it), beside two simple estimates:
//  - the baseline: the mean (in the data tensor's values: Euler degrees on the reference's branch, or the scaled
//    quaternion components; decoded the same way, quaternions renormalised) of the visible cells that share every
//    label with the hidden cell except the last natural mode: for actor x style x repetition, the same actor's
//    other takes of the same style. When none is visible, the visible cells that share the labels of the middle
//    modes (the same style, every actor); failing that, every visible cell. The basis used is reported per cell.
//  - the first guess of the completion (the mean of the same actor's visible cells, every style).
// Errors per hidden cell: the paper's E (mean absolute rotation-DOF difference, degrees) and the mean and maximum
// joint-position error (cm) over all frames, on the cell's own skeleton.
//
// The model is built once (alignment is the expensive part); each trial copies its data tensor, hides cells,
// completes and measures. Trials: hide == 1 and fraction == 0: every visible cell except the reference in turn
// (or the first maxCells of them); groups: each actor+style group's visible cells at once, in turn (then the
// baseline falls back to the same style's other actors); otherwise `trials` random draws (seeded, reproducible) of
// round(fraction * visible cells) or `hide` cells, never the reference, redrawn until every label keeps a visible cell.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/base/progress.h"
#include "core/dataset/manifest.h"
#include "core/morph/morph_model.h"

namespace mm {

struct HoldoutOptions {
  int hide = 1;           // cells hidden at once
  double fraction = 0.0;  // > 0: hide this share of the visible cells at once (overrides hide)
  int trials = 5;         // random draws when more than one cell is hidden
  int maxCells = 0;       // one cell at a time: at most this many (the first in linear order; 0: all)
  bool groups = false;    // hide every take of one group (all labels but the last mode: one actor's
                          // style) at once, each group in turn (groups holding the reference skipped)
  std::uint64_t seed = 1;
  CompletionSettings completion;  // ranks, tolerance, iteration cap
};

struct HoldoutCell {
  int trial = 0;
  int cell = 0;       // linear cell index
  std::string label;  // "actor=bd, style=grabHighR, repetition=2"
  ModelErrors completed, baseline, firstGuess;
  int baselineClips = 0;      // clips averaged by the baseline
  std::string baselineBasis;  // "same actor+style" / "same style" / "all"
};

struct HoldoutTrial {
  int hidden = 0;
  int iterations = 0;
  bool converged = false;
  double residual = 0.0;  // completion fit on the visible entries
};

struct HoldoutSummary {
  ModelErrors completed, baseline, firstGuess;  // means over every hidden cell of every trial
  double medianCompletedDegrees = 0.0, medianBaselineDegrees = 0.0;
  int completionBetterDegrees = 0;  // hidden cells where completion's E < the baseline's
  int completionBetterCm = 0;
  int cells = 0;
};

struct HoldoutReport {
  std::string dataSet;
  std::string representation;
  int frames = 0, dofs = 0, cells = 0, visibleCells = 0;
  std::vector<int> ranks;  // completion ranks (frames, dofs, natural modes)
  double tolerance = 0.0;
  int maxIterations = 0;
  std::string design;  // "each cell in turn" / "5 draws of 4 cells (10 %)"
  std::vector<HoldoutTrial> trials;
  std::vector<HoldoutCell> hidden;
  HoldoutSummary summary;
  double seconds = 0.0;  // wall time of the trials (not the build)
};

// On a model built from its manifest (it needs the aligned clips). Cells the manifest left empty stay hidden too.
Result<HoldoutReport> runHoldoutStudy(const MorphModel& model, const HoldoutOptions& options,
                                      const ProgressFn& progress = {}, const CancelToken* cancel = nullptr);
// Builds the model, then runs the study.
Result<HoldoutReport> runHoldoutStudy(const Manifest& manifest, const HoldoutOptions& options,
                                      const ProgressFn& progress = {}, const CancelToken* cancel = nullptr);

// Markdown: settings, the baseline's definition, a summary table and one row per hidden cell. CSV: one line per
// hidden cell.
std::string holdoutMarkdown(const HoldoutReport& report);
std::string holdoutCsv(const HoldoutReport& report);

}  // namespace mm
