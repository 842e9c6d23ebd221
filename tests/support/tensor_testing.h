// Helpers for the tensor-model tests: seeded random tensors, random orthonormal factors, subspace comparison.
#pragma once

#include <Eigen/Core>
#include <Eigen/QR>
#include <random>

#include "core/tensor/hosvd.h"
#include "core/tensor/tensor.h"

namespace mm::test {

inline Eigen::MatrixXd randomMatrix(Eigen::Index rows, Eigen::Index cols, std::mt19937_64& rng) {
  std::normal_distribution<double> nd(0.0, 1.0);
  Eigen::MatrixXd m(rows, cols);
  for (Eigen::Index j = 0; j < cols; ++j)
    for (Eigen::Index i = 0; i < rows; ++i) m(i, j) = nd(rng);
  return m;
}

inline Tensor randomTensor(const TensorDims& dims, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> nd(0.0, 1.0);
  Tensor t(dims);
  for (Eigen::Index i = 0; i < t.size(); ++i) t.data()[i] = nd(rng);
  return t;
}

// rows x cols with orthonormal columns (cols <= rows).
inline Eigen::MatrixXd randomOrthonormal(Eigen::Index rows, Eigen::Index cols, std::mt19937_64& rng) {
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(randomMatrix(rows, cols, rng));
  return qr.householderQ() * Eigen::MatrixXd::Identity(rows, cols);
}

// A tensor core x_n U_n with a random core of `ranks` and random orthonormal factors: exactly of those ranks.
inline TuckerModel randomLowRankModel(const TensorDims& dims, const TensorDims& ranks, unsigned seed) {
  std::mt19937_64 rng(seed);
  TuckerModel m;
  m.core = randomTensor(ranks, seed + 1);
  for (size_t n = 0; n < dims.size(); ++n) m.factors.push_back(randomOrthonormal(dims[n], ranks[n], rng));
  return m;
}

// Largest principal-angle sine between the column spaces of two orthonormal matrices: 0 when they agree.
inline double subspaceDistance(const Eigen::MatrixXd& a, const Eigen::MatrixXd& b) {
  return (a - b * (b.transpose() * a)).norm();
}

}  // namespace mm::test
