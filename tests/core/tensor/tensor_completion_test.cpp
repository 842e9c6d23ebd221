#include "core/tensor/tensor_completion.h"

#include <gtest/gtest.h>

#include <Eigen/QR>
#include <random>

#include "core/tensor/hosvd.h"
#include "support/tolerances.h"

namespace mm {
namespace {

Eigen::MatrixXd randomOrthonormal(Eigen::Index rows, Eigen::Index cols, std::mt19937& rng) {
  std::normal_distribution<double> n(0.0, 1.0);
  Eigen::MatrixXd a(rows, cols);
  for (Eigen::Index i = 0; i < a.size(); ++i) a.data()[i] = n(rng);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(a);
  return qr.householderQ() * Eigen::MatrixXd::Identity(rows, cols);
}

// An exactly low-rank tensor frames x dofs x actor x style x repetition, like a motion tensor.
Tensor lowRankTensor(const TensorDims& dims, const TensorDims& ranks, unsigned seed) {
  std::mt19937 rng(seed);
  std::normal_distribution<double> n(0.0, 1.0);
  TuckerModel m;
  m.core = Tensor(ranks);
  for (Eigen::Index i = 0; i < m.core.size(); ++i) m.core.values()[i] = n(rng) * 10.0;
  for (size_t k = 0; k < dims.size(); ++k) m.factors.push_back(randomOrthonormal(dims[k], ranks[k], rng));
  return reconstruct(m);
}

TEST(TensorCompletion, RecoversHiddenCellsOfALowRankTensor) {
  const TensorDims dims = {12, 10, 5, 3, 4}, ranks = {3, 3, 2, 2, 2};
  const Tensor truth = lowRankTensor(dims, ranks, 7);
  const Eigen::Index block = dims[0] * dims[1];
  const Eigen::Index cells = truth.size() / block;
  std::vector<bool> observed(static_cast<size_t>(truth.size()), true);
  Tensor start = truth;
  // Hide 6 of the 60 cells (whole frames x dofs blocks, as a missing clip) and start them at zero.
  for (Eigen::Index c : {3, 11, 20, 34, 47, 58}) {
    ASSERT_LT(c, cells);
    for (Eigen::Index i = c * block; i < (c + 1) * block; ++i) {
      observed[static_cast<size_t>(i)] = false;
      start.values()[i] = 0.0;
    }
  }
  CompletionOptions o;
  o.ranks = ranks;
  o.tolerance = 1e-12;
  o.maxIterations = 5000;
  auto r = completeTensor(start, observed, o);
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_TRUE(r->converged) << r->iterations << " iterations, last change " << r->lastChange;
  const double err = relativeError(truth, r->completed);
  std::printf("[ figures ] synthetic completion: %d iterations, relative error %.2e, residual %.2e\n", r->iterations,
              err, r->residual);
  EXPECT_LT(err, test::kCompletionRecovery);
  EXPECT_LT(r->residual, test::kCompletionRecovery);
  // Observed entries are never changed.
  for (Eigen::Index i = 0; i < truth.size(); ++i) {
    if (observed[static_cast<size_t>(i)]) {
      ASSERT_EQ(r->completed.values()[i], truth.values()[i]);
    }
  }
}

TEST(TensorCompletion, FullRanksLeaveTheFirstGuess) {
  const TensorDims dims = {6, 5, 3, 2};
  const Tensor truth = lowRankTensor(dims, {2, 2, 2, 2}, 3);
  std::vector<bool> observed(static_cast<size_t>(truth.size()), true);
  Tensor start = truth;
  for (Eigen::Index i = 0; i < 30; ++i) {
    observed[static_cast<size_t>(i)] = false;
    start.values()[i] = 1.0;
  }
  CompletionOptions o;
  o.ranks = dims;  // nothing truncated: the reconstruction is the input
  auto r = completeTensor(start, observed, o);
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(r->iterations, 1);
  EXPECT_LT((r->completed.values() - start.values()).norm(), 1e-12);
}

TEST(TensorCompletion, BadInputIsAnError) {
  const Tensor x(TensorDims{4, 3, 2});
  CompletionOptions o;
  o.ranks = {2, 2, 1};
  EXPECT_FALSE(completeTensor(x, std::vector<bool>(5, true), o).ok());  // mask size
  o.ranks = {2, 2};
  EXPECT_FALSE(completeTensor(x, std::vector<bool>(24, true), o).ok());  // rank count
  o.ranks = {5, 2, 1};
  auto r = completeTensor(x, std::vector<bool>(24, true), o);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("outside 1..4"), std::string::npos) << r.error().message;
}

}  // namespace
}  // namespace mm
