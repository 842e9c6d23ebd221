#include "core/tensor/tensor.h"

#include <algorithm>
#include <cassert>
#include <limits>
#include <string>
#include <utility>

namespace mm {

using Eigen::Index;
using Eigen::MatrixXd;
using ConstMap = Eigen::Map<const MatrixXd>;
using MutMap = Eigen::Map<MatrixXd>;

Index dimsProduct(const TensorDims& dims) {
  Index p = 1;
  for (Index d : dims) p *= d;
  return p;
}

Index dimsProductExcept(const TensorDims& dims, int mode) {
  Index p = 1;
  for (size_t k = 0; k < dims.size(); ++k)
    if (static_cast<int>(k) != mode) p *= dims[k];
  return p;
}

Index dimsBefore(const TensorDims& dims, int mode) {
  Index p = 1;
  for (int k = 0; k < mode; ++k) p *= dims[static_cast<size_t>(k)];
  return p;
}

Index dimsAfter(const TensorDims& dims, int mode) {
  Index p = 1;
  for (size_t k = static_cast<size_t>(mode) + 1; k < dims.size(); ++k) p *= dims[k];
  return p;
}

std::string dimsString(const TensorDims& dims) {
  std::string s;
  for (size_t k = 0; k < dims.size(); ++k) {
    if (k) s += 'x';
    s += std::to_string(dims[k]);
  }
  return s;
}

Tensor::Tensor(TensorDims dims) : dims_(std::move(dims)) {
  assert(!dims_.empty() && dims_.size() <= static_cast<size_t>(kMaxTensorOrder));
  for ([[maybe_unused]] Index d : dims_) assert(d >= 1);
  values_ = Eigen::VectorXd::Zero(dimsProduct(dims_));
}

Tensor::Tensor(TensorDims dims, Eigen::VectorXd values) : dims_(std::move(dims)), values_(std::move(values)) {
  assert(!dims_.empty() && dims_.size() <= static_cast<size_t>(kMaxTensorOrder));
  assert(values_.size() == dimsProduct(dims_));
}

Result<Tensor> Tensor::make(TensorDims dims, Eigen::VectorXd values) {
  if (dims.empty() || dims.size() > static_cast<size_t>(kMaxTensorOrder))
    return makeError("a tensor needs 1 to " + std::to_string(kMaxTensorOrder) + " modes, got " +
                     std::to_string(dims.size()));
  Index p = 1;
  for (size_t k = 0; k < dims.size(); ++k) {
    if (dims[k] < 1)
      return makeError("tensor mode " + std::to_string(k) + " has size " + std::to_string(dims[k]) +
                       "; every mode needs at least 1 entry");
    if (p > std::numeric_limits<Index>::max() / dims[k])
      return makeError("tensor dims " + dimsString(dims) + " overflow");
    p *= dims[k];
  }
  if (values.size() != p)
    return makeError("tensor dims " + dimsString(dims) + " need " + std::to_string(p) + " values, got " +
                     std::to_string(values.size()));
  return Tensor(std::move(dims), std::move(values));
}

Index Tensor::offset(const std::vector<Index>& index) const {
  assert(index.size() == dims_.size());
  Index off = 0;
  for (size_t k = dims_.size(); k-- > 0;) {
    assert(index[k] >= 0 && index[k] < dims_[k]);
    off = off * dims_[k] + index[k];
  }
  return off;
}

void Tensor::resize(TensorDims dims) {
  assert(!dims.empty() && dims.size() <= static_cast<size_t>(kMaxTensorOrder));
  const Index n = dimsProduct(dims);
  if (values_.size() != n) values_.resize(n);
  dims_ = std::move(dims);
}

Tensor Tensor::reshaped(TensorDims dims) const {
  assert(dimsProduct(dims) == values_.size());
  return Tensor(std::move(dims), values_);
}

// X_(n)(i, l + left*r) = x[l + left*i + left*In*r]: see the header for why this is Kolda's column order.
MatrixXd unfold(const Tensor& x, int mode) {
  const Index left = dimsBefore(x.dims(), mode), in = x.dim(mode), right = dimsAfter(x.dims(), mode);
  MatrixXd m(in, left * right);
  const double* p = x.data();
  for (Index r = 0; r < right; ++r)
    for (Index i = 0; i < in; ++i)
      for (Index l = 0; l < left; ++l) m(i, l + left * r) = p[l + left * (i + in * r)];
  return m;
}

Tensor fold(const MatrixXd& m, int mode, const TensorDims& dims) {
  const Index left = dimsBefore(dims, mode), in = dims[static_cast<size_t>(mode)], right = dimsAfter(dims, mode);
  assert(m.rows() == in && m.cols() == left * right);
  Tensor x(dims);
  double* p = x.data();
  for (Index r = 0; r < right; ++r)
    for (Index i = 0; i < in; ++i)
      for (Index l = 0; l < left; ++l) p[l + left * (i + in * r)] = m(i, l + left * r);
  return x;
}

namespace {

// y = X x_n A where A is J x I_n (a matrix or a transpose expression); y's entries are all overwritten.
template <class Mat>
void modeProductImpl(const Tensor& x, int mode, const Mat& a, Tensor& y) {
  assert(&x != &y);
  const Index left = dimsBefore(x.dims(), mode), in = x.dim(mode), right = dimsAfter(x.dims(), mode);
  assert(a.cols() == in);
  TensorDims dims = x.dims();
  dims[static_cast<size_t>(mode)] = a.rows();
  y.resize(std::move(dims));
  const Index out = a.rows();
  if (left == 1) {
    // Mode 0 (or all earlier modes of size 1): the storage is X_(n) itself, one GEMM.
    MutMap(y.data(), out, right).noalias() = a * ConstMap(x.data(), in, right);
    return;
  }
  // Each storage slice r is a left x I_n column-major matrix S_r; the output slice is S_r * A^T.
  for (Index r = 0; r < right; ++r)
    MutMap(y.data() + r * left * out, left, out).noalias() =
        ConstMap(x.data() + r * left * in, left, in) * a.transpose();
}

}  // namespace

void modeProductInto(const Tensor& x, int mode, const MatrixXd& m, bool transposeM, Tensor& out) {
  if (transposeM) modeProductImpl(x, mode, m.transpose(), out);
  else modeProductImpl(x, mode, m, out);
}

Tensor modeProduct(const Tensor& x, int mode, const MatrixXd& m) {
  Tensor y;
  modeProductImpl(x, mode, m, y);
  return y;
}

Tensor modeProductTransposed(const Tensor& x, int mode, const MatrixXd& m) {
  Tensor y;
  modeProductImpl(x, mode, m.transpose(), y);
  return y;
}

namespace {

// Entries per block of a blocked Gram or in-place product (64 KB): small enough for Eigen's packed copies of
// a block to stay on its stack (EIGEN_STACK_ALLOCATION_LIMIT, 128 KB) and in cache.
constexpr Index kBlockEntries = 8192;

// Columns (or rows) per block of a matrix with `other` rows (or columns).
Index blockStep(Index other) { return std::max<Index>(1, kBlockEntries / std::max<Index>(1, other)); }

template <class Mat>
void modeProductInPlaceImpl(Tensor& x, int mode, const Mat& a, Eigen::VectorXd& scratch) {
  const Index left = dimsBefore(x.dims(), mode), in = x.dim(mode), right = dimsAfter(x.dims(), mode);
  assert(a.rows() == in && a.cols() == in);
  const Index step = blockStep(in);
  if (scratch.size() < step * in) scratch.resize(step * in);
  if (left == 1) {
    // X_(0) is the storage: column blocks of it, A * block.
    MutMap xn(x.data(), in, right);
    for (Index c = 0; c < right; c += step) {
      const Index w = std::min(step, right - c);
      MutMap block(scratch.data(), in, w);
      block.noalias() = a * xn.middleCols(c, w);
      xn.middleCols(c, w) = block;
    }
    return;
  }
  // Storage slice r is a left x I_n matrix S_r; the result is S_r * A^T, computed in row blocks.
  for (Index r = 0; r < right; ++r) {
    MutMap slice(x.data() + r * left * in, left, in);
    for (Index l = 0; l < left; l += step) {
      const Index h = std::min(step, left - l);
      MutMap block(scratch.data(), h, in);
      block.noalias() = slice.middleRows(l, h) * a.transpose();
      slice.middleRows(l, h) = block;
    }
  }
}

}  // namespace

void modeProductInPlace(Tensor& x, int mode, const MatrixXd& m, bool transposeM, Eigen::VectorXd& scratch) {
  if (transposeM) modeProductInPlaceImpl(x, mode, m.transpose(), scratch);
  else modeProductInPlaceImpl(x, mode, m, scratch);
}

MatrixXd gram(const Tensor& x, int mode) {
  const Index left = dimsBefore(x.dims(), mode), in = x.dim(mode), right = dimsAfter(x.dims(), mode);
  MatrixXd g = MatrixXd::Zero(in, in);
  auto lower = g.selfadjointView<Eigen::Lower>();
  const Index step = blockStep(in);
  if (left == 1) {
    const ConstMap xn(x.data(), in, right);
    for (Index c = 0; c < right; c += step) lower.rankUpdate(xn.middleCols(c, std::min(step, right - c)));
  } else {
    for (Index r = 0; r < right; ++r) {
      const ConstMap slice(x.data() + r * left * in, left, in);  // its rows are columns of X_(n)
      for (Index l = 0; l < left; l += step)
        lower.rankUpdate(slice.middleRows(l, std::min(step, left - l)).transpose());
    }
  }
  g.triangularView<Eigen::StrictlyUpper>() = g.transpose();
  return g;
}

Tensor leadingBlock(const Tensor& x, const TensorDims& ranks) {
  assert(ranks.size() == x.dims().size());
  for (size_t k = 0; k < ranks.size(); ++k) assert(ranks[k] >= 1 && ranks[k] <= x.dims()[k]);
  Tensor y(ranks);
  const int n = x.order();
  const Index run = ranks[0];
  const Index runs = y.size() / run;
  std::vector<Index> idx(static_cast<size_t>(n), 0);  // index of modes 1..n-1 in the block
  for (Index k = 0; k < runs; ++k) {
    Index off = 0;
    for (int m = n - 1; m >= 1; --m) off = off * x.dim(m) + idx[static_cast<size_t>(m)];
    off *= x.dim(0);
    for (Index i = 0; i < run; ++i) y.data()[k * run + i] = x.data()[off + i];
    for (int m = 1; m < n; ++m) {  // advance the counter, mode 1 fastest
      if (++idx[static_cast<size_t>(m)] < ranks[static_cast<size_t>(m)]) break;
      idx[static_cast<size_t>(m)] = 0;
    }
  }
  return y;
}

double differenceNorm(const Tensor& a, const Tensor& b) {
  assert(a.dims() == b.dims());
  return (a.values() - b.values()).norm();
}

double relativeError(const Tensor& reference, const Tensor& approximation) {
  const double d = differenceNorm(reference, approximation);
  const double n = reference.norm();
  if (n == 0.0) return d == 0.0 ? 0.0 : std::numeric_limits<double>::infinity();
  return d / n;
}

}  // namespace mm
