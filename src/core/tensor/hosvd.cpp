#include "core/tensor/hosvd.h"

#include <Eigen/Eigenvalues>
#include <Eigen/QR>
#include <Eigen/SVD>
#include <algorithm>
#include <cmath>
#include <numeric>
#include <string>

namespace mm {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

TensorDims TuckerModel::dims() const {
  TensorDims d;
  for (const MatrixXd& f : factors) d.push_back(f.rows());
  return d;
}

TensorDims TuckerModel::ranks() const {
  TensorDims r;
  for (const MatrixXd& f : factors) r.push_back(f.cols());
  return r;
}

Index TuckerModel::storedNumbers() const {
  Index n = core.size();
  for (const MatrixXd& f : factors) n += f.size();
  return n;
}

TensorDims losslessRanks(const TensorDims& dims) {
  TensorDims r(dims.size());
  for (size_t n = 0; n < dims.size(); ++n) r[n] = std::min(dims[n], dimsProductExcept(dims, static_cast<int>(n)));
  return r;
}

namespace detail {

void fixSigns(MatrixXd& columns) {
  for (Index j = 0; j < columns.cols(); ++j) {
    Index best = 0;
    double bestAbs = -1.0;
    for (Index i = 0; i < columns.rows(); ++i)
      if (std::abs(columns(i, j)) > bestAbs) {
        bestAbs = std::abs(columns(i, j));
        best = i;
      }
    if (columns(best, j) < 0.0) columns.col(j) *= -1.0;
  }
}

namespace {
// Smallest rank >= 1 whose discarded squared singular values sum to at most `budget`.
Index chooseRank(const VectorXd& sv, double budget) {
  Index r = sv.size();
  double discarded = 0.0;
  while (r > 1 && discarded + sv(r - 1) * sv(r - 1) <= budget) {
    discarded += sv(r - 1) * sv(r - 1);
    --r;
  }
  return r;
}
}  // namespace

ModeFactor leadingSubspace(const Tensor& y, int mode, Index rank, double discardBudget) {
  const Index in = y.dim(mode), k = dimsProductExcept(y.dims(), mode);
  MatrixXd basis;
  ModeFactor f;
  f.singularValues = VectorXd::Zero(in);
  if (in <= k) {
    Eigen::SelfAdjointEigenSolver<MatrixXd> es(gram(y, mode));  // eigenvalues ascending
    basis.resize(in, in);
    for (Index j = 0; j < in; ++j) {
      basis.col(j) = es.eigenvectors().col(in - 1 - j);
      f.singularValues(j) = std::sqrt(std::max(0.0, es.eigenvalues()(in - 1 - j)));
    }
  } else {
    Eigen::BDCSVD<MatrixXd> svd(unfold(y, mode), Eigen::ComputeThinU);
    basis = svd.matrixU();
    f.singularValues.head(svd.singularValues().size()) = svd.singularValues();
  }
  if (rank <= 0) rank = chooseRank(f.singularValues, discardBudget);
  if (rank <= basis.cols()) {
    f.vectors = basis.leftCols(rank);
  } else {
    // Complete the left singular vectors to `rank` orthonormal columns; the new ones carry no data.
    Eigen::HouseholderQR<MatrixXd> qr(basis);
    const MatrixXd q = qr.householderQ() * MatrixXd::Identity(in, rank);
    f.vectors.resize(in, rank);
    f.vectors.leftCols(basis.cols()) = basis;
    f.vectors.rightCols(rank - basis.cols()) = q.rightCols(rank - basis.cols());
  }
  fixSigns(f.vectors);
  return f;
}

}  // namespace detail

namespace {

Status validate(const Tensor& x, const HosvdOptions& o) {
  const int n = x.order();
  if (n < 1) return makeError("N-mode SVD of an empty tensor");
  if (!x.values().allFinite()) return makeError("N-mode SVD: the tensor holds non-finite values (NaN or infinity)");
  if (!o.ranks.empty()) {
    if (static_cast<int>(o.ranks.size()) != n)
      return makeError("N-mode SVD: " + std::to_string(o.ranks.size()) + " ranks given for a tensor of " +
                       std::to_string(n) + " modes (" + dimsString(x.dims()) + ")");
    for (int m = 0; m < n; ++m)
      if (o.ranks[static_cast<size_t>(m)] < 1 || o.ranks[static_cast<size_t>(m)] > x.dim(m))
        return makeError("N-mode SVD: rank " + std::to_string(o.ranks[static_cast<size_t>(m)]) + " for mode " +
                         std::to_string(m) + " is outside 1.." + std::to_string(x.dim(m)));
  }
  if (!std::isfinite(o.tolerance) || o.tolerance < 0.0)
    return makeError("N-mode SVD: tolerance must be a finite number >= 0, got " + std::to_string(o.tolerance));
  if (!o.modeOrder.empty()) {
    std::vector<int> sorted = o.modeOrder;
    std::sort(sorted.begin(), sorted.end());
    std::vector<int> expected(static_cast<size_t>(n));
    std::iota(expected.begin(), expected.end(), 0);
    if (sorted != expected)
      return makeError("N-mode SVD: mode order is not a permutation of 0.." + std::to_string(n - 1));
  }
  return okStatus();
}

// Projects x onto all factors, the modes that shrink most first.
Tensor project(const Tensor& x, const std::vector<MatrixXd>& factors) {
  std::vector<int> modes(factors.size());
  std::iota(modes.begin(), modes.end(), 0);
  std::stable_sort(modes.begin(), modes.end(), [&](int a, int b) {
    return static_cast<double>(factors[static_cast<size_t>(a)].cols()) / static_cast<double>(x.dim(a)) <
           static_cast<double>(factors[static_cast<size_t>(b)].cols()) / static_cast<double>(x.dim(b));
  });
  Tensor work[2];
  modeProductInto(x, modes[0], factors[static_cast<size_t>(modes[0])], true, work[0]);
  for (size_t k = 1; k < modes.size(); ++k)
    modeProductInto(work[(k - 1) % 2], modes[k], factors[static_cast<size_t>(modes[k])], true, work[k % 2]);
  return std::move(work[(modes.size() - 1) % 2]);
}

}  // namespace

Result<TuckerModel> computeHosvd(const Tensor& x, const HosvdOptions& options) {
  if (Status s = validate(x, options); !s) return s.error();
  const int n = x.order();
  TuckerModel model;
  model.dataNorm = x.norm();
  TensorDims ranks = options.ranks;
  if (ranks.empty() && options.tolerance == 0.0) ranks = losslessRanks(x.dims());
  const double budget = options.tolerance * options.tolerance * model.dataNorm * model.dataNorm / n;
  std::vector<int> order = options.modeOrder;
  if (order.empty()) {
    order.resize(static_cast<size_t>(n));
    std::iota(order.begin(), order.end(), 0);
  }
  model.factors.resize(static_cast<size_t>(n));
  model.singularValues.resize(static_cast<size_t>(n));
  if (options.kind == HosvdKind::Sequential) {
    // Y in work[cur]; cur < 0: Y is still the input, read in place (a first mode that shrinks it never copies
    // it). A square factor (a mode kept at full rank, every mode of the lossless model) projects Y in place;
    // a truncating one writes the smaller Y into the other workspace. Lossless: one tensor-sized buffer, the
    // core, is touched in all.
    Tensor work[2];
    int cur = -1;
    Eigen::VectorXd scratch;
    for (int m : order) {
      const Tensor& y = cur < 0 ? x : work[cur];
      detail::ModeFactor f = detail::leadingSubspace(y, m, ranks.empty() ? 0 : ranks[static_cast<size_t>(m)], budget);
      if (f.vectors.cols() == y.dim(m)) {
        if (cur < 0) work[cur = 0] = x;
        modeProductInPlace(work[cur], m, f.vectors, true, scratch);
      } else {
        const int out = cur == 0 ? 1 : 0;
        modeProductInto(y, m, f.vectors, true, work[out]);
        cur = out;
      }
      model.factors[static_cast<size_t>(m)] = std::move(f.vectors);
      model.singularValues[static_cast<size_t>(m)] = std::move(f.singularValues);
    }
    model.core = std::move(work[cur]);
  } else {
    for (int m = 0; m < n; ++m) {
      detail::ModeFactor f = detail::leadingSubspace(x, m, ranks.empty() ? 0 : ranks[static_cast<size_t>(m)], budget);
      model.factors[static_cast<size_t>(m)] = std::move(f.vectors);
      model.singularValues[static_cast<size_t>(m)] = std::move(f.singularValues);
    }
    model.core = project(x, model.factors);
  }
  return model;
}

Result<TuckerModel> truncateModel(const TuckerModel& model, const TensorDims& ranks) {
  const TensorDims have = model.ranks();
  if (ranks.size() != have.size())
    return makeError("truncation: " + std::to_string(ranks.size()) + " ranks given for a model of " +
                     std::to_string(have.size()) + " modes");
  for (size_t m = 0; m < ranks.size(); ++m)
    if (ranks[m] < 1 || ranks[m] > have[m])
      return makeError("truncation: rank " + std::to_string(ranks[m]) + " for mode " + std::to_string(m) +
                       " is outside 1.." + std::to_string(have[m]) + " (the model's rank)");
  TuckerModel t;
  t.core = leadingBlock(model.core, ranks);
  for (size_t m = 0; m < ranks.size(); ++m) t.factors.push_back(model.factors[m].leftCols(ranks[m]));
  t.singularValues = model.singularValues;
  t.dataNorm = model.dataNorm;
  return t;
}

Tensor reconstruct(const TuckerModel& model) {
  std::vector<int> modes(model.factors.size());
  std::iota(modes.begin(), modes.end(), 0);
  // Expand the modes that grow least first, so intermediates stay small.
  std::stable_sort(modes.begin(), modes.end(), [&](int a, int b) {
    const MatrixXd& fa = model.factors[static_cast<size_t>(a)];
    const MatrixXd& fb = model.factors[static_cast<size_t>(b)];
    return static_cast<double>(fa.rows()) / static_cast<double>(fa.cols()) <
           static_cast<double>(fb.rows()) / static_cast<double>(fb.cols());
  });
  Tensor y = model.core;
  for (int m : modes) y = modeProduct(y, m, model.factors[static_cast<size_t>(m)]);
  return y;
}

double projectedRelativeError(const TuckerModel& model) {
  if (model.dataNorm == 0.0) return 0.0;
  const double g = model.core.norm() / model.dataNorm;
  return std::sqrt(std::max(0.0, 1.0 - g * g));
}

}  // namespace mm
