#include "core/tensor/hooi.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace mm {

using Eigen::MatrixXd;

namespace {

// X projected onto every factor except `skip` (-1: all), the modes that shrink most first.
Tensor projectExcept(const Tensor& x, const std::vector<MatrixXd>& factors, int skip) {
  std::vector<int> modes;
  for (int m = 0; m < x.order(); ++m)
    if (m != skip) modes.push_back(m);
  std::stable_sort(modes.begin(), modes.end(), [&](int a, int b) {
    return static_cast<double>(factors[static_cast<size_t>(a)].cols()) / static_cast<double>(x.dim(a)) <
           static_cast<double>(factors[static_cast<size_t>(b)].cols()) / static_cast<double>(x.dim(b));
  });
  if (modes.empty()) return x;
  Tensor work[2];
  modeProductInto(x, modes[0], factors[static_cast<size_t>(modes[0])], true, work[0]);
  for (size_t k = 1; k < modes.size(); ++k)
    modeProductInto(work[(k - 1) % 2], modes[k], factors[static_cast<size_t>(modes[k])], true, work[k % 2]);
  return std::move(work[(modes.size() - 1) % 2]);
}

double fitOf(const Tensor& core, double normX) {
  if (normX == 0.0) return 1.0;
  const double g = core.norm() / normX;
  return 1.0 - std::sqrt(std::max(0.0, 1.0 - g * g));
}

}  // namespace

Result<TuckerModel> refineHooi(const Tensor& x, const TuckerModel& initial, const HooiOptions& options,
                               HooiReport* report) {
  if (initial.order() != x.order())
    return makeError("HOOI: the initial model has " + std::to_string(initial.order()) + " modes, the tensor " +
                     std::to_string(x.order()));
  for (int m = 0; m < x.order(); ++m) {
    const MatrixXd& f = initial.factors[static_cast<size_t>(m)];
    if (f.rows() != x.dim(m) || f.cols() < 1 || f.cols() > x.dim(m))
      return makeError("HOOI: factor " + std::to_string(m) + " is " + std::to_string(f.rows()) + "x" +
                       std::to_string(f.cols()) + ", the tensor mode has size " + std::to_string(x.dim(m)));
  }
  if (options.maxIterations < 1) return makeError("HOOI: maxIterations must be at least 1");
  if (!(options.fitChangeTolerance >= 0.0)) return makeError("HOOI: the fit-change tolerance must be >= 0");
  if (!x.values().allFinite()) return makeError("HOOI: the tensor holds non-finite values");

  HooiReport local;
  HooiReport& rep = report ? *report : local;
  rep = HooiReport{};
  TuckerModel model;
  model.dataNorm = x.norm();
  model.factors = initial.factors;
  model.singularValues = initial.singularValues;
  model.core = projectExcept(x, model.factors, -1);
  double fit = fitOf(model.core, model.dataNorm);
  rep.fit.push_back(fit);
  const int n = x.order();
  model.singularValues.resize(static_cast<size_t>(n));
  for (int it = 0; it < options.maxIterations; ++it) {
    const double error2 = 1.0 - std::pow(model.core.norm() / std::max(model.dataNorm, 1e-300), 2);
    if (error2 < 1e-28) {
      rep.converged = true;
      break;
    }
    Tensor y;
    for (int m = 0; m < n; ++m) {
      y = projectExcept(x, model.factors, m);
      detail::ModeFactor f = detail::leadingSubspace(y, m, model.factors[static_cast<size_t>(m)].cols(), 0.0);
      model.factors[static_cast<size_t>(m)] = std::move(f.vectors);
      model.singularValues[static_cast<size_t>(m)] = std::move(f.singularValues);
    }
    model.core = modeProductTransposed(y, n - 1, model.factors[static_cast<size_t>(n - 1)]);
    const double next = fitOf(model.core, model.dataNorm);
    rep.fit.push_back(next);
    rep.iterations = it + 1;
    const double change = std::abs(next - fit) / std::max(std::abs(next), 1e-300);
    fit = next;
    if (change < options.fitChangeTolerance) {
      rep.converged = true;
      break;
    }
  }
  return model;
}

}  // namespace mm
