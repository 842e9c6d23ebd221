// Choosing how a truncated Tucker model of a data tensor is computed, and at which ranks.
//
// Methods, all at the same ranks (so the same stored size: core plus factors):
//  - hosvd:    the leading block of the lossless plain HOSVD (De Lathauwer 2000): every factor from X itself. This
//              is what truncating a built model (MorphModel::setRanks, the table command) gives.
//  - st-hosvd: sequentially truncated HOSVD computed AT the ranks (modes in order 0..N-1): later factors see the
//              already truncated projection. Error^2 = sum of the discarded eigenvalues, usually a little better.
//  - hooi:     st-hosvd at the ranks, then refined by HOOI (Tucker ALS, hooi.h) with the given options.
// At the lossless ranks all three are exact.
//
// Rank choice at a stored-size budget (rankPath / ranksForBudget): starting from the lossless ranks, repeatedly
// drop the one component (of any mode) whose squared singular value per stored number saved is smallest, until the
// model fits. The singular values are those of the lossless plain HOSVD (each mode's unfolding of X), so the path is
// the same for every method and depends on the data only; it ends at all ranks 1.
#pragma once

#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/tensor/hooi.h"
#include "core/tensor/hosvd.h"
#include "core/tensor/tensor.h"

namespace mm {

enum class DecompositionMethod { kHosvd, kStHosvd, kHooi };

const char* toString(DecompositionMethod m);  // "hosvd", "st-hosvd", "hooi"
// Accepts exactly those names; the error lists them.
Result<DecompositionMethod> parseDecompositionMethod(const std::string& name);

struct DecompositionOptions {
  DecompositionMethod method = DecompositionMethod::kStHosvd;
  HooiOptions hooi;  // used by kHooi only
};

// The model of `x` at `ranks` by the chosen method. `lossless` must be the lossless plain HOSVD of x (or any
// lossless computeHosvd of x; only read by kHosvd). `report` (optional) receives the HOOI sweeps (kHooi only).
// Errors: ranks of the wrong count or outside 1..lossless rank of their mode, and those of computeHosvd/refineHooi.
Result<TuckerModel> decomposeAt(const Tensor& x, const TuckerModel& lossless, const TensorDims& ranks,
                                const DecompositionOptions& options, HooiReport* report = nullptr);

// Stored numbers (core + factors) of a model of dims `dims` at `ranks`.
long long storedNumbersAt(const TensorDims& dims, const TensorDims& ranks);

// The greedy path described above: path[0] = the lossless ranks, each next entry one component less, last all 1.
std::vector<TensorDims> rankPath(const TuckerModel& lossless);
// The first (largest) ranks on rankPath whose stored numbers are <= budget; all ranks 1 if none fits.
TensorDims ranksForBudget(const TuckerModel& lossless, long long budget);

}  // namespace mm
