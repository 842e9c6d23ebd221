#include "core/morph/morph_completion.h"

#include <algorithm>

#include "core/morph/detail/morph_model_data.h"
#include "core/tensor/tensor_completion.h"

namespace mm {

std::vector<int> defaultCompletionRanks(const TensorDims& dims) {
  std::vector<int> r;
  for (size_t k = 0; k < dims.size(); ++k) r.push_back(k >= 2 && k + 1 == dims.size() ? 1 : static_cast<int>(dims[k]));
  return r;
}

Result<std::vector<int>> resolveCompletionRanks(const CompletionSettings& s, const TensorDims& dims) {
  if (s.ranks.empty()) return defaultCompletionRanks(dims);
  const size_t natural = dims.size() - 2;
  std::vector<int> r;
  if (s.ranks.size() == natural) {
    r = {static_cast<int>(dims[0]), static_cast<int>(dims[1])};
    r.insert(r.end(), s.ranks.begin(), s.ranks.end());
  } else if (s.ranks.size() == dims.size()) {
    r = s.ranks;
  } else {
    return makeError("completion ranks: expected " + std::to_string(natural) + " (one per natural mode) or " +
                     std::to_string(dims.size()) + " (frames, dofs, natural modes), got " +
                     std::to_string(s.ranks.size()));
  }
  for (size_t k = 0; k < r.size(); ++k) {
    if (r[k] < 1) return makeError("completion ranks: every rank must be at least 1");
    r[k] = std::min(r[k], static_cast<int>(dims[k]));
  }
  return r;
}

void fillMissingCells(Tensor& data, const Manifest& m, const std::vector<bool>& observed) {
  const Eigen::Index block = data.dim(0) * data.dim(1);
  const size_t cells = observed.size();
  auto cellBlock = [&](size_t i) {
    return Eigen::Map<Eigen::VectorXd>(data.data() + static_cast<Eigen::Index>(i) * block, block);
  };
  const size_t actors = m.modes.empty() ? 1 : m.modes[0].labels.size();
  std::vector<Eigen::VectorXd> actorSum(actors, Eigen::VectorXd::Zero(block));
  std::vector<int> actorCount(actors, 0);
  Eigen::VectorXd all = Eigen::VectorXd::Zero(block);
  int allCount = 0;
  for (size_t i = 0; i < cells; ++i) {
    if (!observed[i]) continue;
    const size_t a = i % actors;  // first natural mode fastest
    actorSum[a] += cellBlock(i);
    ++actorCount[a];
    all += cellBlock(i);
    ++allCount;
  }
  for (size_t i = 0; i < cells; ++i) {
    if (observed[i]) continue;
    const size_t a = i % actors;
    if (actorCount[a] > 0) cellBlock(i) = actorSum[a] / actorCount[a];
    else if (allCount > 0) cellBlock(i) = all / allCount;
    else cellBlock(i).setZero();
  }
}

Result<CompletionReport> completeMissingCells(Tensor& data, const Manifest& m, const std::vector<bool>& observed,
                                              const CompletionSettings& settings, const ProgressFn& progress) {
  CompletionReport report;
  const Eigen::Index block = data.dim(0) * data.dim(1);
  if (static_cast<Eigen::Index>(observed.size()) * block != data.size())
    return makeError("completion: the cell mask does not match the data tensor");
  report.missingCells = static_cast<int>(std::count(observed.begin(), observed.end(), false));
  if (report.missingCells == 0) return report;
  auto ranks = resolveCompletionRanks(settings, data.dims());
  if (!ranks) return ranks.error();
  report.ranks = *ranks;
  fillMissingCells(data, m, observed);
  // Optional centring: subtract the mean of the visible cells from every cell, complete, add it back.
  Eigen::VectorXd mean = Eigen::VectorXd::Zero(block);
  if (settings.center) {
    int n = 0;
    for (size_t i = 0; i < observed.size(); ++i)
      if (observed[i]) {
        mean += Eigen::Map<const Eigen::VectorXd>(data.data() + static_cast<Eigen::Index>(i) * block, block);
        ++n;
      }
    mean /= std::max(1, n);
    for (size_t i = 0; i < observed.size(); ++i)
      Eigen::Map<Eigen::VectorXd>(data.data() + static_cast<Eigen::Index>(i) * block, block) -= mean;
  }
  std::vector<bool> entries(static_cast<size_t>(data.size()));
  for (size_t i = 0; i < observed.size(); ++i)
    std::fill_n(entries.begin() + static_cast<std::ptrdiff_t>(i) * block, block, static_cast<bool>(observed[i]));
  CompletionOptions o;
  o.ranks.assign(ranks->begin(), ranks->end());
  o.tolerance = settings.tolerance;
  o.maxIterations = settings.maxIterations;
  auto r = completeTensor(data, entries, o, progress);
  if (!r) return r.error();
  data = std::move(r->completed);
  if (settings.center)
    for (size_t i = 0; i < observed.size(); ++i)
      Eigen::Map<Eigen::VectorXd>(data.data() + static_cast<Eigen::Index>(i) * block, block) += mean;
  report.iterations = r->iterations;
  report.converged = r->converged;
  report.lastChange = r->lastChange;
  report.residual = r->residual;
  return report;
}

// MorphModel accessors of the completion (declared in morph_model.h).
bool MorphModel::cellEstimated(int cell) const {
  const auto& e = data().estimated;
  return cell >= 0 && static_cast<size_t>(cell) < e.size() && e[static_cast<size_t>(cell)];
}

int MorphModel::estimatedCellCount() const {
  return static_cast<int>(std::count(data().estimated.begin(), data().estimated.end(), true));
}

const CompletionReport& MorphModel::completion() const { return data().completion; }

}  // namespace mm
