#include "core/tensor/decomposition.h"

#include <limits>

namespace mm {

const char* toString(DecompositionMethod m) {
  switch (m) {
    case DecompositionMethod::kHosvd:
      return "hosvd";
    case DecompositionMethod::kStHosvd:
      return "st-hosvd";
    case DecompositionMethod::kHooi:
      return "hooi";
  }
  return "?";
}

Result<DecompositionMethod> parseDecompositionMethod(const std::string& name) {
  for (DecompositionMethod m : {DecompositionMethod::kStHosvd, DecompositionMethod::kHosvd, DecompositionMethod::kHooi})
    if (name == toString(m)) return m;
  return makeError("unknown decomposition method '" + name + "'; expected one of: st-hosvd, hosvd, hooi");
}

Result<TuckerModel> decomposeAt(const Tensor& x, const TuckerModel& lossless, const TensorDims& ranks,
                                const DecompositionOptions& options, HooiReport* report) {
  const TensorDims have = lossless.ranks();
  if (static_cast<int>(ranks.size()) != x.order() || have.size() != ranks.size())
    return makeError("decomposition: " + std::to_string(ranks.size()) + " ranks given for a tensor of " +
                     std::to_string(x.order()) + " modes (" + dimsString(x.dims()) + ")");
  for (size_t m = 0; m < ranks.size(); ++m)
    if (ranks[m] < 1 || ranks[m] > have[m])
      return makeError("decomposition: rank " + std::to_string(ranks[m]) + " for mode " + std::to_string(m) +
                       " is outside 1.." + std::to_string(have[m]) + " (the lossless rank of that mode)");
  if (options.method == DecompositionMethod::kHosvd) return truncateModel(lossless, ranks);
  HosvdOptions h;
  h.ranks = ranks;
  h.kind = HosvdKind::Sequential;
  auto st = computeHosvd(x, h);
  if (!st || options.method == DecompositionMethod::kStHosvd) return st;
  return refineHooi(x, *st, options.hooi, report);
}

long long storedNumbersAt(const TensorDims& dims, const TensorDims& ranks) {
  long long core = 1, factors = 0;
  for (size_t n = 0; n < ranks.size(); ++n) {
    core *= ranks[n];
    factors += static_cast<long long>(dims[n]) * ranks[n];
  }
  return core + factors;
}

std::vector<TensorDims> rankPath(const TuckerModel& lossless) {
  const TensorDims dims = lossless.dims();
  TensorDims r = lossless.ranks();
  std::vector<TensorDims> path = {r};
  for (;;) {
    int best = -1;
    double bestCost = std::numeric_limits<double>::infinity();
    const long long now = storedNumbersAt(dims, r);
    for (size_t n = 0; n < r.size(); ++n) {
      if (r[n] <= 1) continue;
      TensorDims s = r;
      --s[n];
      const double saved = static_cast<double>(now - storedNumbersAt(dims, s));
      const Eigen::VectorXd& sv = lossless.singularValues[n];
      const double value = r[n] - 1 < sv.size() ? sv(r[n] - 1) : 0.0;
      const double cost = value * value / saved;
      if (cost < bestCost) {  // strict: ties go to the lowest mode, deterministic
        bestCost = cost;
        best = static_cast<int>(n);
      }
    }
    if (best < 0) break;
    --r[static_cast<size_t>(best)];
    path.push_back(r);
  }
  return path;
}

TensorDims ranksForBudget(const TuckerModel& lossless, long long budget) {
  const TensorDims dims = lossless.dims();
  const std::vector<TensorDims> path = rankPath(lossless);
  for (const TensorDims& r : path)
    if (storedNumbersAt(dims, r) <= budget) return r;
  return path.back();
}

}  // namespace mm
