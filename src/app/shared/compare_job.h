// The work of `modemorph compare` for one model, shared with the report's decomposition section: the
// decomposition study (equal size, equal error, against PCA) and the blend study (flips, foot skating) of the
// lossless model and of a HOOI model at a stored-size budget. The model is truncated by the last step.
#pragma once

#include <vector>

#include "core/morph/morph_model.h"
#include "core/studies/blend_study.h"
#include "core/studies/decomposition_study.h"

namespace mm::app {

struct CompareSettings {
  StudyOptions study;
  BlendStudyOptions blend;
  double blendSize = 0.05;  // budget of the HOOI model whose blends are measured too (share of the raw numbers)
};

struct CompareResults {
  std::vector<DataSetStudy> studies;
  std::vector<BlendStudy> blends;
};

// Appends one study and one blend study. Errors are internal failures (the model was built from a manifest).
Status compareModel(MorphModel& model, const CompareSettings& settings, const ProgressFn& progress,
                    CompareResults& out);

}  // namespace mm::app
