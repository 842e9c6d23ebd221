// N-mode SVD (Tucker decomposition by HOSVD) of a dense tensor: X ~ core x_0 U0 x_1 U1 ... x_{N-1} U_{N-1}.
//
// Two algorithms, both deterministic:
//  - ST-HOSVD (sequentially truncated, Vannieuwenhoven et al. 2012; the default, as in TuckerMPI and the Tensor
//    Toolbox): for each mode in `modeOrder`, the factor is computed from the current, already projected tensor
//    Y, then Y <- Y x_n U_n^T. The final Y is the core. Error: ||X - T||^2 = sum over modes of the discarded
//    eigenvalues (exactly).
//  - plain truncated HOSVD (De Lathauwer et al. 2000): every factor from X itself, core = X x_n U_n^T for all n.
//    Error: ||X - T||^2 <= sum over modes of the discarded eigenvalues.
//
// Per mode, with Y_(n) the I_n x K unfolding (K = product of the other current dims):
//  - I_n <= K: Gram matrix Y_(n) Y_(n)^T (I_n x I_n, accumulated over storage slices without an unfolding
//    copy; cost I_n^2 K) and Eigen::SelfAdjointEigenSolver (cost I_n^3); eigenvalues clamped at 0.
//  - I_n > K (tall-thin unfolding, e.g. the data mode frames*dofs x cells): thin SVD of the unfolding
//    (Eigen::BDCSVD, ComputeThinU; cost I_n K^2), which avoids an I_n x I_n eigenproblem. A requested rank
//    r > K is served by completing the K left singular vectors to an orthonormal basis (Householder QR);
//    the extra core entries are zero.
// Eigenvalues and singular values are sorted descending. Signs: in every factor column the entry of largest
// magnitude (the first one on ties) is made positive (TuckerMPI's flipSign), so results are reproducible and
// comparable across runs.
//
// Ranks: explicit per mode (1 <= r_n <= I_n), or chosen from a tolerance `tol` so that ||X - T|| / ||X|| <= tol:
// each mode may discard eigenvalues summing to at most tol^2 ||X||^2 / N (TuckerMPI, Tensor Toolbox), the
// smallest such rank is taken. Tolerance 0 means the lossless ranks min(I_n, prod_{m != n} I_m).
//
// Truncating a model (truncateModel) keeps the leading factor columns and the matching leading core block.
// For a plain HOSVD, and for an ST-HOSVD computed at the lossless ranks (whose factors equal the plain HOSVD's,
// because lossless projections leave the other modes' Gram matrices unchanged), this is exactly the truncated
// plain HOSVD at the smaller ranks, and its error obeys the HOSVD bound above. It is NOT the same as running
// ST-HOSVD at the smaller ranks (whose later factors see the truncated projection), which is usually slightly
// more accurate. The table command should compute one lossless model and truncate it per row.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/base/error.h"
#include "core/tensor/tensor.h"

namespace mm {

struct TuckerModel {
  Tensor core;                                  // r_0 x r_1 x ... x r_{N-1}
  std::vector<Eigen::MatrixXd> factors;         // factors[n]: I_n x r_n, orthonormal columns
  std::vector<Eigen::VectorXd> singularValues;  // per mode, length I_n, descending: sqrt of the eigenvalues of the
                                                // Gram matrix the mode's factor came from; zeros past its rank
  double dataNorm = 0.0;                        // ||X||_F of the decomposed tensor

  int order() const { return static_cast<int>(factors.size()); }
  TensorDims dims() const;   // I_n = factors[n].rows()
  TensorDims ranks() const;  // r_n = factors[n].cols() = core.dim(n)
  // Numbers a stored model holds: core entries plus all factor entries (sum I_n r_n).
  Eigen::Index storedNumbers() const;
  Eigen::Index coreEntries() const { return core.size(); }
};

enum class HosvdKind { Sequential, Plain };

struct HosvdOptions {
  TensorDims ranks;            // explicit ranks, one per mode; empty: choose them from `tolerance`
  double tolerance = 0.0;      // with empty ranks: ||X - T|| / ||X|| <= tolerance (0: lossless ranks)
  std::vector<int> modeOrder;  // ST-HOSVD processing order (a permutation of 0..N-1); empty: 0, 1, ..., N-1
  HosvdKind kind = HosvdKind::Sequential;
};

// Errors (as values): ranks of the wrong count or out of 1..I_n, a negative or non-finite tolerance, a mode order
// that is not a permutation, non-finite tensor entries.
Result<TuckerModel> computeHosvd(const Tensor& x, const HosvdOptions& options = {});

// min(I_n, prod_{m != n} I_m) per mode: the largest ranks that can carry information.
TensorDims losslessRanks(const TensorDims& dims);

// Leading columns and core block; ranks must satisfy 1 <= ranks[n] <= model.ranks()[n].
Result<TuckerModel> truncateModel(const TuckerModel& model, const TensorDims& ranks);

// Full reconstruction core x_0 U0 ... x_{N-1} U_{N-1} (dims I_0 x ... x I_{N-1}). Products are applied in the
// order that keeps intermediates smallest (modes with the smallest I_n / r_n first).
Tensor reconstruct(const TuckerModel& model);

// ||X - T||_F / ||X||_F without reconstructing, valid when the core is the projection of X onto the factors
// (every model from computeHosvd, truncateModel of a plain or lossless model, and hooi): sqrt(1 - ||G||^2/||X||^2).
// Cancellation limits its accuracy to about 1e-8 absolute (sqrt of round-off): use it for tables, not near 0.
double projectedRelativeError(const TuckerModel& model);

namespace detail {
// Leading left singular subspace of the mode-n unfolding of y (the per-mode step described above), used by
// computeHosvd and hooi. Returns all I_n singular values (descending, zero-padded) and `rank` sign-fixed columns;
// rank == 0 picks the rank from `discardBudget` (sum of discarded squared singular values allowed).
struct ModeFactor {
  Eigen::MatrixXd vectors;         // I_n x rank
  Eigen::VectorXd singularValues;  // I_n
};
ModeFactor leadingSubspace(const Tensor& y, int mode, Eigen::Index rank, double discardBudget);
void fixSigns(Eigen::MatrixXd& columns);
}  // namespace detail

}  // namespace mm
