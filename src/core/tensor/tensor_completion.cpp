#include "core/tensor/tensor_completion.h"

#include <cmath>

#include "core/tensor/hosvd.h"

namespace mm {

Tensor lowRankReconstruction(const Tensor& x, const TensorDims& ranks) {
  std::vector<int> truncated;
  for (int n = 0; n < x.order(); ++n)
    if (ranks[static_cast<size_t>(n)] < x.dim(n)) truncated.push_back(n);
  if (truncated.empty()) return x;
  // ST-HOSVD over the truncated modes: factor from the current projection, then project.
  std::vector<Eigen::MatrixXd> factors;
  Tensor y = x;
  Tensor next;
  for (int n : truncated) {
    detail::ModeFactor f = detail::leadingSubspace(y, n, ranks[static_cast<size_t>(n)], 0.0);
    modeProductInto(y, n, f.vectors, true, next);
    std::swap(y, next);
    factors.push_back(std::move(f.vectors));
  }
  for (size_t k = truncated.size(); k-- > 0;) {
    modeProductInto(y, truncated[k], factors[k], false, next);
    std::swap(y, next);
  }
  return y;
}

Result<CompletionResult> completeTensor(const Tensor& initial, const std::vector<bool>& observed,
                                        const CompletionOptions& options, const ProgressFn& progress) {
  const Eigen::Index n = initial.size();
  if (static_cast<Eigen::Index>(observed.size()) != n)
    return makeError("completion: the observation mask has " + std::to_string(observed.size()) +
                     " entries, the tensor " + std::to_string(n));
  if (options.ranks.size() != static_cast<size_t>(initial.order()))
    return makeError("completion: expected " + std::to_string(initial.order()) + " ranks, got " +
                     std::to_string(options.ranks.size()));
  for (int k = 0; k < initial.order(); ++k)
    if (options.ranks[static_cast<size_t>(k)] < 1 || options.ranks[static_cast<size_t>(k)] > initial.dim(k))
      return makeError("completion: rank " + std::to_string(options.ranks[static_cast<size_t>(k)]) + " of mode " +
                       std::to_string(k) + " is outside 1.." + std::to_string(initial.dim(k)));
  if (!(options.tolerance > 0.0) || options.maxIterations < 1)
    return makeError("completion: the tolerance must be positive and the iteration cap at least 1");
  if (!initial.values().allFinite()) return makeError("completion: the initial tensor has non-finite entries");

  std::vector<Eigen::Index> missing;
  for (Eigen::Index i = 0; i < n; ++i)
    if (!observed[static_cast<size_t>(i)]) missing.push_back(i);
  const auto m = static_cast<Eigen::Index>(missing.size());

  CompletionResult r;
  r.completed = initial;
  Eigen::VectorXd previous(m), current(m);
  for (Eigen::Index j = 0; j < m; ++j) previous[j] = initial.values()[missing[static_cast<size_t>(j)]];
  Tensor rec;
  for (int it = 1; it <= options.maxIterations; ++it) {
    rec = lowRankReconstruction(r.completed, options.ranks);
    for (Eigen::Index j = 0; j < m; ++j) current[j] = rec.values()[missing[static_cast<size_t>(j)]];
    const double base = previous.norm();
    r.lastChange = m == 0 ? 0.0 : (current - previous).norm() / (base > 0.0 ? base : 1.0);
    for (Eigen::Index j = 0; j < m; ++j) r.completed.values()[missing[static_cast<size_t>(j)]] = current[j];
    std::swap(previous, current);
    r.iterations = it;
    if (progress && (it % 10 == 0 || it == 1))
      progress(std::min(1.0, double(it) / options.maxIterations), "completion round " + std::to_string(it));
    if (r.lastChange < options.tolerance) {
      r.converged = true;
      break;
    }
  }
  // Residual of the final model on the observed entries.
  double num = 0.0, den = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!observed[static_cast<size_t>(i)]) continue;
    const double d = initial.values()[i] - rec.values()[i];
    num += d * d;
    den += initial.values()[i] * initial.values()[i];
  }
  r.residual = den > 0.0 ? std::sqrt(num / den) : 0.0;
  if (!r.completed.values().allFinite()) return makeError("completion: the iteration diverged (non-finite entries)");
  return r;
}

}  // namespace mm
