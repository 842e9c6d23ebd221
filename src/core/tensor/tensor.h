// A dense N-way tensor of doubles (order 1..kMaxTensorOrder), stored contiguously with mode 0 fastest
// ("column-major" generalised): the entry (i0, i1, ..., iN-1) sits at i0 + I0*(i1 + I1*(i2 + ...)).
//
// Unfolding follows Kolda & Bader (2009): the mode-n matricisation X_(n) is I_n x prod_{m != n} I_m, and the
// entry (i0..iN-1) goes to row i_n, column sum_{k != n} i_k * J_k with J_k = prod_{m < k, m != n} I_m
// (the remaining indices in their original order, the lowest fastest). For mode 0 this is the storage itself.
//
// Motion tensors in modemorph (built by the data-set code) put the technical modes first:
//   arrangement "frame-dof": dims (frames, dofs, actors, styles, repetitions)
//   arrangement "data":      dims (frames*dofs, actors, styles, repetitions), data index = frame + frames*dof
// so both arrangements share the same memory and differ only by reshaped(): merging modes 0 and 1 of a
// frame-dof tensor gives the data tensor. One cell (one clip) is then a frames x dofs column-major block.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/base/error.h"

namespace mm {

inline constexpr int kMaxTensorOrder = 8;

using TensorDims = std::vector<Eigen::Index>;

class Tensor {
 public:
  Tensor() = default;
  // A zero tensor. Programmer errors (order 0 or > kMaxTensorOrder, a dim < 1) are asserted; input-driven
  // shapes should go through make().
  explicit Tensor(TensorDims dims);
  Tensor(TensorDims dims, Eigen::VectorXd values);

  // Checked construction: 1 <= order <= kMaxTensorOrder, every dim >= 1, no overflow, values.size() == product.
  static Result<Tensor> make(TensorDims dims, Eigen::VectorXd values);

  int order() const { return static_cast<int>(dims_.size()); }
  const TensorDims& dims() const { return dims_; }
  Eigen::Index dim(int mode) const { return dims_[static_cast<size_t>(mode)]; }
  Eigen::Index size() const { return values_.size(); }

  const Eigen::VectorXd& values() const { return values_; }
  Eigen::VectorXd& values() { return values_; }
  const double* data() const { return values_.data(); }
  double* data() { return values_.data(); }

  // Linear offset of a multi-index (index.size() == order()). Bounds are asserted (programmer errors).
  Eigen::Index offset(const std::vector<Eigen::Index>& index) const;
  double operator()(const std::vector<Eigen::Index>& index) const { return values_[offset(index)]; }
  double& operator()(const std::vector<Eigen::Index>& index) { return values_[offset(index)]; }

  // Same values, new dims with the same product (e.g. frame-dof <-> data arrangement). Asserted.
  Tensor reshaped(TensorDims dims) const;

  // Sets new dims; the storage is kept when the entry count is unchanged, else reallocated. Contents are
  // unspecified afterwards (used for workspaces). Dims are asserted like the constructor's.
  void resize(TensorDims dims);

  // Frobenius norm sqrt(sum x^2).
  double norm() const { return values_.norm(); }

 private:
  TensorDims dims_;
  Eigen::VectorXd values_;
};

// Product of all dims; product of the dims other than `mode`; product of dims before / after `mode`.
Eigen::Index dimsProduct(const TensorDims& dims);
Eigen::Index dimsProductExcept(const TensorDims& dims, int mode);
Eigen::Index dimsBefore(const TensorDims& dims, int mode);
Eigen::Index dimsAfter(const TensorDims& dims, int mode);

// Mode-n matricisation (Kolda convention, see above): I_n x prod_{m != n} I_m. Copies.
Eigen::MatrixXd unfold(const Tensor& x, int mode);
// Inverse of unfold: `m` must be dims[mode] x dimsProductExcept(dims, mode). Asserted.
Tensor fold(const Eigen::MatrixXd& m, int mode, const TensorDims& dims);

// Mode-n product Y = X x_n M: M is J x I_n, Y has dims[n] = J and Y_(n) = M * X_(n).
// Computed slice by slice over the storage (no unfolding copies). M.cols() != dims[n] is asserted.
Tensor modeProduct(const Tensor& x, int mode, const Eigen::MatrixXd& m);
// Y = X x_n M^T without forming M^T (projection onto a factor's columns: M is I_n x r).
Tensor modeProductTransposed(const Tensor& x, int mode, const Eigen::MatrixXd& m);

// out = X x_n M (transposeM false) or X x_n M^T (true), reusing out's storage when its entry count already
// matches: the ST-HOSVD and HOOI loops ping-pong two workspaces so equal-size products allocate nothing
// (fresh large buffers cost page faults comparable to the arithmetic). &out == &x is asserted.
void modeProductInto(const Tensor& x, int mode, const Eigen::MatrixXd& m, bool transposeM, Tensor& out);

// x <- X x_n M (transposeM false) or X x_n M^T (true) for a square M (I_n x I_n, asserted), in place: blocks
// of a few 10 KB of the unfolding are multiplied into `scratch` and copied back, so no tensor-sized workspace
// is touched (the lossless ST-HOSVD: every factor square). `scratch` is resized as needed and reused.
void modeProductInPlace(Tensor& x, int mode, const Eigen::MatrixXd& m, bool transposeM, Eigen::VectorXd& scratch);

// Gram matrix of the mode-n unfolding, X_(n) * X_(n)^T (I_n x I_n), accumulated over storage slices in
// blocks of a few 10 KB (Eigen then packs them on the stack, not in fresh heap pages on every call).
Eigen::MatrixXd gram(const Tensor& x, int mode);

// The leading sub-block x(0..r0-1, 0..r1-1, ...): ranks[n] <= dims[n] (asserted).
Tensor leadingBlock(const Tensor& x, const TensorDims& ranks);

// ||a - b||_F and ||a - b||_F / ||a||_F (0 when both are zero). Dims must agree (asserted).
double differenceNorm(const Tensor& a, const Tensor& b);
double relativeError(const Tensor& reference, const Tensor& approximation);

// "81x62x5" for messages.
std::string dimsString(const TensorDims& dims);

}  // namespace mm
