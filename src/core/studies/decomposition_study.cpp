#include "core/studies/decomposition_study.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>

#include "core/studies/detail/table_text.h"
#include "core/studies/error_table.h"
#include "core/tensor/pca.h"

namespace mm {

using detail::toInts;

namespace {

// Errors of PCA with k components over every observed cell (as the table command computes them).
ModelErrors pcaErrorsAt(const MorphModel& model, const PcaModel& full, int k) {
  auto p = truncatePca(full, k);
  if (!p) return {};
  return pcaErrors(model, reconstructPca(*p));
}

long long pcaStoredAt(long long samples, long long dofs, long long k) { return k * dofs + samples * k + dofs; }

// Evaluates a method at points of the rank path, each once.
class PathEvaluator {
 public:
  PathEvaluator(const MorphModel& d, const Tensor& x, const TuckerModel& lossless, const std::vector<TensorDims>& path,
                DecompositionOptions o)
      : d_(d), x_(x), lossless_(lossless), path_(path), options_(std::move(o)) {}

  Result<MethodErrors> at(size_t i) {
    if (auto it = cache_.find(i); it != cache_.end()) return it->second;
    HooiReport rep;
    auto t = decomposeAt(x_, lossless_, path_[i], options_, &rep);
    if (!t) return t.error();
    MethodErrors e;
    e.errors = d_.errorsOf(*t);
    e.relativeError = projectedRelativeError(*t);
    e.hooiSweeps = rep.iterations;
    cache_[i] = e;
    return e;
  }

  // The last path index whose E <= target (E grows along the path; index 0 is lossless).
  Result<size_t> lastReaching(double target) {
    size_t lo = 0, hi = path_.size();
    while (hi - lo > 1) {
      const size_t mid = lo + (hi - lo) / 2;
      auto e = at(mid);
      if (!e) return e.error();
      if (e->errors.meanDegrees <= target) lo = mid;
      else hi = mid;
    }
    return lo;
  }

 private:
  const MorphModel& d_;
  const Tensor& x_;
  const TuckerModel& lossless_;
  const std::vector<TensorDims>& path_;
  DecompositionOptions options_;
  std::map<size_t, MethodErrors> cache_;
};

// The state the steps of one study share: the tensor, its lossless plain HOSVD and rank path, an evaluator per
// method along the path, and PCA of the same data with every component.
struct DecompositionStudyRun {
  DecompositionStudyRun(const MorphModel& m, const StudyOptions& o, const ProgressFn& p)
      : model(m), options(o), progress(p) {}

  const MorphModel& model;
  const StudyOptions& options;
  const ProgressFn& progress;
  DataSetStudy st;
  Tensor x;                             // in the manifest's arrangement
  std::optional<TuckerModel> lossless;  // of x
  std::vector<TensorDims> path;         // rankPath of lossless
  std::vector<PathEvaluator> eval;      // hosvd, st-hosvd, hooi
  std::optional<PcaModel> pca;
  int dofs = 0;
  long long samples = 0;
  std::map<int, double> pcaCache;  // E of PCA by components

  void report(double f, const std::string& s) const {
    if (progress) progress(f, s);
  }

  void describeSet() {
    const Manifest& man = model.manifest();
    st.name = man.name;
    st.representation = toString(man.representation);
    for (const ManifestCell& c : man.cells) st.cellsKey += c.motion.generic_string() + ";";
    st.frames = model.frameCount();
    st.channels = model.skeleton().dofCount();
    st.tensorDofs = model.dofCount();
    st.cells = model.cellCount();
    st.rawNumbers = static_cast<long long>(st.frames) * st.channels * st.cells;
  }

  Status decomposeLossless() {
    x = model.arrangedTensor(model.manifest().arrangement);
    HosvdOptions h;
    h.ranks = losslessRanks(x.dims());
    h.kind = HosvdKind::Plain;
    auto full = computeHosvd(x, h);
    if (!full) return full.error();
    lossless.emplace(std::move(*full));
    st.losslessRanks = toInts(lossless->ranks());
    st.losslessStored = lossless->storedNumbers();
    path = rankPath(*lossless);
    for (DecompositionMethod m :
         {DecompositionMethod::kHosvd, DecompositionMethod::kStHosvd, DecompositionMethod::kHooi})
      eval.emplace_back(model, x, *lossless, path, DecompositionOptions{m, options.hooi});
    return okStatus();
  }

  Status computeFullPca() {
    const Eigen::MatrixXd pcaData = pcaDataMatrix(model.dataTensor());
    dofs = static_cast<int>(pcaData.cols());
    samples = pcaData.rows();
    auto p = computePca(pcaData, dofs);
    if (!p) return p.error();
    pca.emplace(std::move(*p));
    return okStatus();
  }

  // The first path index within the budget, else the last (the smallest model on the path).
  size_t firstPathIndexWithin(long long budget) const {
    for (size_t i = 0; i < path.size(); ++i)
      if (storedNumbersAt(x.dims(), path[i]) <= budget) return i;
    return path.size() - 1;
  }

  // 1. Equal stored size.
  Status addEqualSizeRows() {
    for (size_t s = 0; s < options.sizeFractions.size(); ++s) {
      report(0.1 + 0.4 * double(s) / double(options.sizeFractions.size()), "equal stored size");
      SizeRow row;
      row.fraction = options.sizeFractions[s];
      row.budget = static_cast<long long>(std::floor(row.fraction * static_cast<double>(st.rawNumbers)));
      const size_t index = firstPathIndexWithin(row.budget);
      row.ranks = toInts(path[index]);
      row.stored = storedNumbersAt(x.dims(), path[index]);
      for (int m = 0; m < 3; ++m) {
        auto e = eval[static_cast<size_t>(m)].at(index);
        if (!e) return e.error();
        row.method[m] = *e;
      }
      const long long k = std::min<long long>(dofs, (row.budget - dofs) / (dofs + samples));
      if (k >= 1) {
        row.pcaComponents = static_cast<int>(k);
        row.pcaStored = pcaStoredAt(samples, dofs, k);
        row.pca = pcaErrorsAt(model, *pca, row.pcaComponents);
      }
      st.sizes.push_back(std::move(row));
    }
    return okStatus();
  }

  double pcaMeanDegrees(int k) {
    auto it = pcaCache.find(k);
    if (it != pcaCache.end()) return it->second;
    return pcaCache[k] = pcaErrorsAt(model, *pca, k).meanDegrees;
  }

  // Fewest components with E <= target (E falls with k; k = dofs is lossless).
  void setFewestPcaComponents(TargetRow& row) {
    int lo = 0, hi = dofs;  // E(hi) <= target; lo: not known to reach
    if (pcaMeanDegrees(dofs) <= row.targetDegrees) {
      while (hi - lo > 1) {
        const int mid = (lo + hi) / 2;
        if (pcaMeanDegrees(mid) <= row.targetDegrees) hi = mid;
        else lo = mid;
      }
      row.pcaComponents = hi;
      row.pcaStored = pcaStoredAt(samples, dofs, hi);
      row.pcaReached = pcaMeanDegrees(hi);
    }
  }

  // 2. Equal error.
  Status addEqualErrorRows() {
    for (size_t t = 0; t < options.targetDegrees.size(); ++t) {
      report(0.5 + 0.5 * double(t) / double(options.targetDegrees.size()), "equal error");
      TargetRow row;
      row.targetDegrees = options.targetDegrees[t];
      for (int m = 0; m < 3; ++m) {
        auto i = eval[static_cast<size_t>(m)].lastReaching(row.targetDegrees);
        if (!i) return i.error();
        row.stored[m] = storedNumbersAt(x.dims(), path[*i]);
        row.ranks[m] = toInts(path[*i]);
        row.reached[m] = eval[static_cast<size_t>(m)].at(*i)->errors.meanDegrees;
      }
      setFewestPcaComponents(row);
      st.targets.push_back(std::move(row));
    }
    return okStatus();
  }
};

}  // namespace

Result<DataSetStudy> studyDecompositions(const MorphModel& model, const StudyOptions& options,
                                         const ProgressFn& progress) {
  if (!model.hasClips() || model.dataTensor().size() == 0)
    return makeError("the decomposition study needs the aligned clips: build the model from its manifest");
  DecompositionStudyRun run(model, options, progress);
  run.describeSet();
  if (Status s = run.decomposeLossless(); !s) return s.error();
  run.report(0.05, "PCA");
  if (Status s = run.computeFullPca(); !s) return s.error();
  if (Status s = run.addEqualSizeRows(); !s) return s.error();
  if (Status s = run.addEqualErrorRows(); !s) return s.error();
  run.report(1.0, "done");
  return std::move(run.st);
}

}  // namespace mm
