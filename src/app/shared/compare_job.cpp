#include "app/shared/compare_job.h"

#include <string>

#include "core/morph/morph_decomposition.h"
#include "core/tensor/decomposition.h"

namespace mm::app {

Status compareModel(MorphModel& model, const CompareSettings& settings, const ProgressFn& progress,
                    CompareResults& out) {
  auto st = studyDecompositions(model, settings.study, progress);
  if (!st) return st.error();
  out.studies.push_back(std::move(*st));
  auto b = studyBlends(model, "lossless", settings.blend);
  if (!b) return b.error();
  // The same blends from a HOOI model at the blend-size budget.
  const long long budget =
      static_cast<long long>(settings.blendSize * static_cast<double>(out.studies.back().rawNumbers));
  const TensorDims r = ranksForBudget(model.decomposition(), budget);
  std::vector<int> ranks;
  std::string label = "hooi ";
  for (size_t k = 0; k < r.size(); ++k) {
    ranks.push_back(static_cast<int>(r[k]));
    if (k) label += " x ";
    label += std::to_string(r[k]);
  }
  if (Status s = applyDecomposition(model, ranks, {DecompositionMethod::kHooi, settings.study.hooi}); !s) return s;
  if (Status s = addBlendRows(*b, model, label); !s) return s;
  out.blends.push_back(std::move(*b));
  return okStatus();
}

}  // namespace mm::app
