// HOOI (higher-order orthogonal iteration, Tucker ALS; De Lathauwer et al. 2000, Kolda & Bader 2009 Fig. 4.4):
// refines a truncated Tucker model at fixed ranks, which the paper's plain N-mode SVD lacks.
//
// One sweep: for n = 0..N-1, Y = X x_{m != n} U_m^T (the other modes projected, smallest first), then U_n =
// the r_n leading left singular vectors of Y_(n) (same per-mode step and sign convention as computeHosvd).
// After the sweep, core = Y x_{N-1} U_{N-1}^T. fit = 1 - ||X - T|| / ||X|| with ||X - T||^2 = ||X||^2 - ||core||^2
// (orthonormal factors, projected core). In exact arithmetic the fit never decreases; the loop stops when the
// relative fit change |fit_k - fit_{k-1}| / max(|fit_k|, 1e-300) < fitChangeTolerance, or after maxIterations
// sweeps, or when the model is already exact (error^2 below 1e-28 of ||X||^2).
#pragma once

#include <vector>

#include "core/base/error.h"
#include "core/tensor/hosvd.h"
#include "core/tensor/tensor.h"

namespace mm {

struct HooiOptions {
  int maxIterations = 50;
  double fitChangeTolerance = 1e-10;
};

struct HooiReport {
  std::vector<double> fit;  // fit[0]: the initial factors (core re-projected); fit[k]: after sweep k
  int iterations = 0;       // sweeps run
  bool converged = false;   // stopped by the fit-change test (or exactness), not by maxIterations
};

// `initial` supplies the ranks and starting factors (usually computeHosvd at the wanted ranks); its core is
// ignored. Errors: factor shapes that do not match x, maxIterations < 1, a negative tolerance.
// The result's singularValues are those of the last sweep's projected unfoldings.
Result<TuckerModel> refineHooi(const Tensor& x, const TuckerModel& initial, const HooiOptions& options = {},
                               HooiReport* report = nullptr);

}  // namespace mm
