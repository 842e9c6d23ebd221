// Low-rank Tucker completion of a tensor with missing entries by alternating imputation (a hard-impute / EM
// scheme for the Tucker model):
//   1. the caller fills the missing entries with a first guess (core/morph/morph_completion.h: per-actor means);
//   2. decompose the filled tensor by ST-HOSVD at the given ranks (truncated);
//   3. replace the missing entries by the reconstruction, keep the observed entries as they are;
//   4. repeat 2-3 until the relative change of the imputed entries, ||m_k - m_{k-1}|| / ||m_{k-1}||, falls below
//      `tolerance`, or after `maxIterations` rounds.
// With an optimal rank-r fit each round could not increase the error on the observed entries (a majorisation
// argument); ST-HOSVD is only quasi-optimal, so monotonic decrease is not guaranteed, and the iteration stops at
// the cap when it does not settle (CompletionResult::converged says which).
//
// Modes whose rank equals their size are not decomposed at all: projecting onto a complete orthonormal basis is
// the identity and leaves the other modes' Gram matrices unchanged, so skipping them gives exactly the ST-HOSVD
// with those modes at full rank (cheap when the large technical modes keep full rank).
#pragma once

#include <vector>

#include "core/base/error.h"
#include "core/base/progress.h"
#include "core/tensor/tensor.h"

namespace mm {

struct CompletionOptions {
  TensorDims ranks;         // one per mode, 1 <= r_n <= I_n
  double tolerance = 1e-5;  // relative change of the imputed entries between rounds
  int maxIterations = 500;
};

struct CompletionResult {
  Tensor completed;         // observed entries unchanged, missing entries from the final reconstruction
  int iterations = 0;       // rounds run
  bool converged = false;   // the change fell below the tolerance before the iteration cap
  double lastChange = 0.0;  // relative change of the imputed entries in the final round
  double residual = 0.0;    // fit on observed entries: ||P_obs(X - T)|| / ||P_obs X|| of the final model
};

// `initial`: the tensor with its missing entries filled by a first guess. `observed[i]` (size == initial.size())
// is true for entries that are data. Errors: wrong sizes or ranks, non-finite entries, no missing entry is fine
// (returns after one round with residual of the plain truncation).
Result<CompletionResult> completeTensor(const Tensor& initial, const std::vector<bool>& observed,
                                        const CompletionOptions& options, const ProgressFn& progress = {});

// The rank-r ST-HOSVD reconstruction used by every round (modes at full rank skipped, see above).
Tensor lowRankReconstruction(const Tensor& x, const TensorDims& ranks);

}  // namespace mm
