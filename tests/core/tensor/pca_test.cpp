#include "core/tensor/pca.h"

#include <gtest/gtest.h>

#include "core/tensor/hosvd.h"
#include "support/tensor_testing.h"
#include "support/tolerances.h"

namespace mm {
namespace {

using Eigen::Index;
using Eigen::MatrixXd;

MatrixXd sampleData(unsigned seed) {
  // 40 samples of 7 variables with a non-zero mean and decaying variances.
  std::mt19937_64 rng(seed);
  MatrixXd x = test::randomMatrix(40, 7, rng);
  for (Index j = 0; j < 7; ++j)
    x.col(j) = x.col(j) * std::pow(0.6, static_cast<double>(j)) + MatrixXd::Constant(40, 1, 2.0 + j);
  return x * test::randomOrthonormal(7, 7, rng);
}

TEST(Pca, AllComponentsReconstruct) {
  const MatrixXd x = sampleData(1);
  const PcaModel m = *computePca(x, 7);
  EXPECT_LT((reconstructPca(m) - x).norm() / x.norm(), test::kReconstruction);
  EXPECT_EQ(m.storedNumbers(), 7 * 7 + 40 * 7 + 7);
}

TEST(Pca, ErrorIsEckartYoungAndFallsWithComponents) {
  const MatrixXd x = sampleData(2);
  const PcaModel full = *computePca(x, 7);
  double previous = 1e300;
  for (Index k = 1; k <= 7; ++k) {
    const PcaModel t = *truncatePca(full, k);
    const double e = (reconstructPca(t) - x).norm();
    EXPECT_LE(e, previous + test::kReconstruction);
    const double discarded = full.singularValues.tail(7 - k).norm();
    EXPECT_NEAR(e, discarded, test::kReconstruction * x.norm()) << k;
    // truncatePca equals a fresh computePca with k.
    EXPECT_LT((reconstructPca(t) - reconstructPca(*computePca(x, k))).norm(), test::kReconstruction * x.norm());
    previous = e;
  }
}

TEST(Pca, DataMatrixStacksTheFramesOfEveryCell) {
  const Tensor x = test::randomTensor({5, 4, 3, 2}, 3);  // frames, dofs, actors, styles
  const MatrixXd d = pcaDataMatrix(x);
  ASSERT_EQ(d.rows(), 5 * 6);
  ASSERT_EQ(d.cols(), 4);
  EXPECT_EQ(d(2 + 5 * (1 + 3 * 1), 3), x({2, 3, 1, 1}));
  // The data arrangement reshaped back gives the same matrix.
  EXPECT_EQ(pcaDataMatrix(x.reshaped({20, 3, 2}).reshaped({5, 4, 3, 2})), d);
}

TEST(Pca, FewComponentsAgainstATruncatedDofMode) {
  // The Figure 6 comparison on an exactly low-rank frame-dof tensor: both are lossless at the true DOF rank.
  const Tensor x = reconstruct(test::randomLowRankModel({12, 8, 3, 2}, {4, 3, 3, 2}, 4));
  TuckerModel full = *computeHosvd(x, {});
  const TuckerModel dof3 = *truncateModel(full, {12, 3, 3, 2});
  EXPECT_LT(relativeError(x, reconstruct(dof3)), test::kReconstruction);
  // PCA centres the data, which adds one direction: 3 axes are not enough for all of it, 4 are.
  const MatrixXd d = pcaDataMatrix(x);
  EXPECT_LT((reconstructPca(*computePca(d, 4)) - d).norm() / d.norm(), test::kReconstruction);
}

TEST(Pca, RejectsBadInput) {
  EXPECT_FALSE(computePca(MatrixXd(), 1).ok());
  const MatrixXd x = sampleData(5);
  auto r = computePca(x, 8);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("1..7"), std::string::npos);
  EXPECT_FALSE(computePca(x, 0).ok());
  EXPECT_FALSE(truncatePca(*computePca(x, 3), 4).ok());
}

}  // namespace
}  // namespace mm
