#include "core/tensor/hosvd.h"

#include <gtest/gtest.h>

#include "support/tensor_testing.h"
#include "support/tolerances.h"

namespace mm {
namespace {

using Eigen::MatrixXd;

TuckerModel decompose(const Tensor& x, HosvdOptions o) {
  auto r = computeHosvd(x, o);
  EXPECT_TRUE(r.ok()) << (r.ok() ? "" : r.error().what());
  return std::move(r).value();
}

HosvdOptions withRanks(TensorDims ranks, HosvdKind kind = HosvdKind::Sequential) {
  HosvdOptions o;
  o.ranks = std::move(ranks);
  o.kind = kind;
  return o;
}

TEST(Hosvd, FullRanksReconstruct) {
  const Tensor x = test::randomTensor({9, 7, 4, 3, 2}, 21);  // frame-dof like: f x n x a x b x c
  for (HosvdKind kind : {HosvdKind::Sequential, HosvdKind::Plain}) {
    const TuckerModel m = decompose(x, withRanks(x.dims(), kind));
    EXPECT_LT(relativeError(x, reconstruct(m)), test::kReconstruction);
    for (const MatrixXd& u : m.factors)
      EXPECT_LT((u.transpose() * u - MatrixXd::Identity(u.cols(), u.cols())).norm(), test::kReconstruction);
  }
}

TEST(Hosvd, DataModeRankOfCellCountIsLossless) {
  // (f*n) x a x b x c with f*n > a*b*c cells: the data mode uses the thin SVD path.
  const Tensor x = test::randomTensor({60, 3, 2, 2}, 4);
  const TensorDims lossless = losslessRanks(x.dims());
  EXPECT_EQ(lossless, (TensorDims{12, 3, 2, 2}));
  const TuckerModel m = decompose(x, withRanks(lossless));
  EXPECT_LT(relativeError(x, reconstruct(m)), test::kReconstruction);
  EXPECT_EQ(m.singularValues[0].size(), 60);
  EXPECT_EQ(m.singularValues[0](12), 0.0);
  // The paper's full core (6138 x 4 x 1 x 3 in Table 3) is allowed too: completed columns, zero core rows.
  const TuckerModel full = decompose(x, withRanks({20, 3, 2, 2}));
  EXPECT_LT(relativeError(x, reconstruct(full)), test::kReconstruction);
  const MatrixXd& u = full.factors[0];
  EXPECT_LT((u.transpose() * u - MatrixXd::Identity(20, 20)).norm(), test::kReconstruction);
  EXPECT_LT(leadingBlock(full.core, {20, 3, 2, 2}).norm() - leadingBlock(full.core, {12, 3, 2, 2}).norm(),
            test::kReconstruction * full.core.norm());
  // One rank below the cell count loses information.
  const TuckerModel lossy = decompose(x, withRanks({11, 3, 2, 2}));
  EXPECT_GT(relativeError(x, reconstruct(lossy)), 1e-3);
}

TEST(Hosvd, ErrorsFallMonotonicallyWithRank) {
  const Tensor x = test::randomTensor({8, 6, 4, 3}, 8);
  const TuckerModel full = decompose(x, withRanks(losslessRanks(x.dims())));
  for (int mode = 0; mode < x.order(); ++mode) {
    double previous = -1.0;
    for (Eigen::Index r = full.ranks()[static_cast<size_t>(mode)]; r >= 1; --r) {
      TensorDims ranks = full.ranks();
      ranks[static_cast<size_t>(mode)] = r;
      const TuckerModel t = *truncateModel(full, ranks);
      const double e = relativeError(x, reconstruct(t));
      EXPECT_GE(e, previous - test::kReconstruction) << "mode " << mode << " rank " << r;
      EXPECT_NEAR(e, projectedRelativeError(t), test::kProjectedError);
      previous = e;
    }
    EXPECT_GT(previous, 0.1);
  }
}

TEST(Hosvd, KnownLowRankTensorIsRecovered) {
  const TensorDims dims{10, 8, 5, 4}, ranks{3, 4, 2, 3};
  const TuckerModel truth = test::randomLowRankModel(dims, ranks, 99);
  const Tensor x = reconstruct(truth);
  for (HosvdKind kind : {HosvdKind::Sequential, HosvdKind::Plain}) {
    const TuckerModel m = decompose(x, withRanks(ranks, kind));
    EXPECT_LT(relativeError(x, reconstruct(m)), test::kReconstruction);
    for (size_t n = 0; n < dims.size(); ++n)
      EXPECT_LT(test::subspaceDistance(m.factors[n], truth.factors[n]), test::kSubspace) << "mode " << n;
    // The tolerance path finds the true ranks.
    HosvdOptions o;
    o.tolerance = 1e-6;  // above the Gram round-off floor (eps ||X||^2)
    o.kind = kind;
    EXPECT_EQ(decompose(x, o).ranks(), ranks);
  }
}

TEST(Hosvd, ToleranceGuaranteeHolds) {
  // Smooth-ish data with decaying spectrum: low-rank plus noise.
  Tensor x = reconstruct(test::randomLowRankModel({12, 9, 5, 4}, {4, 3, 2, 2}, 5));
  const Tensor noise = test::randomTensor(x.dims(), 6);
  x.values() += 0.005 * noise.values();  // about 3 % of ||x||
  for (HosvdKind kind : {HosvdKind::Sequential, HosvdKind::Plain})
    for (double tol : {0.5, 0.2, 0.1, 0.05, 0.01, 1e-6}) {
      HosvdOptions o;
      o.tolerance = tol;
      o.kind = kind;
      const TuckerModel m = decompose(x, o);
      const double e = relativeError(x, reconstruct(m));
      EXPECT_LE(e, tol) << "tol " << tol << " ranks " << dimsString(m.ranks());
      if (tol >= 0.1) {
        EXPECT_LT(m.coreEntries(), x.size() / 10) << "tol " << tol;
      }
    }
}

TEST(Hosvd, DeterministicWithFixedSigns) {
  const Tensor x = test::randomTensor({30, 6, 4, 3}, 13);
  const HosvdOptions o = withRanks({8, 5, 3, 2});
  const TuckerModel a = decompose(x, o), b = decompose(x, o);
  for (size_t n = 0; n < a.factors.size(); ++n) {
    EXPECT_EQ(a.factors[n], b.factors[n]);
    for (Eigen::Index j = 0; j < a.factors[n].cols(); ++j) {
      Eigen::Index i = 0;
      a.factors[n].col(j).cwiseAbs().maxCoeff(&i);
      EXPECT_GT(a.factors[n](i, j), 0.0);
    }
  }
  EXPECT_EQ(a.core.values(), b.core.values());
  // -X has the same factors (signs are fixed) and the negated core.
  Tensor neg = x;
  neg.values() *= -1.0;
  const TuckerModel c = decompose(neg, o);
  for (size_t n = 0; n < a.factors.size(); ++n) EXPECT_LT((a.factors[n] - c.factors[n]).norm(), test::kSubspace);
  EXPECT_LT((a.core.values() + c.core.values()).norm(), test::kSubspace * a.core.norm());
}

TEST(Hosvd, TruncatingALosslessModelEqualsTruncatedPlainHosvd) {
  const Tensor x = test::randomTensor({7, 6, 5, 3}, 17);
  const TuckerModel full = decompose(x, withRanks(losslessRanks(x.dims())));
  const TensorDims ranks{3, 4, 2, 2};
  const TuckerModel t = *truncateModel(full, ranks);
  const TuckerModel plain = decompose(x, withRanks(ranks, HosvdKind::Plain));
  EXPECT_LT(relativeError(reconstruct(plain), reconstruct(t)), test::kSubspace);
  // ST-HOSVD at those ranks is a different (here: not worse) approximation.
  const TuckerModel st = decompose(x, withRanks(ranks));
  EXPECT_LE(relativeError(x, reconstruct(st)), relativeError(x, reconstruct(plain)) + 1e-3);
  EXPECT_LT(relativeError(x, reconstruct(st)), 1.0);
}

TEST(Hosvd, RejectsBadOptions) {
  const Tensor x = test::randomTensor({4, 3, 2}, 1);
  auto r = computeHosvd(x, withRanks({4, 3}));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("2 ranks"), std::string::npos);
  r = computeHosvd(x, withRanks({4, 4, 2}));
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("mode 1"), std::string::npos);
  HosvdOptions o;
  o.tolerance = -1.0;
  EXPECT_FALSE(computeHosvd(x, o).ok());
  o.tolerance = 0.1;
  o.modeOrder = {0, 0, 1};
  EXPECT_FALSE(computeHosvd(x, o).ok());
  Tensor bad = x;
  bad.data()[2] = std::nan("");
  EXPECT_FALSE(computeHosvd(bad, {}).ok());
  const TuckerModel m = decompose(x, {});
  EXPECT_FALSE(truncateModel(m, {5, 1, 1}).ok());
  EXPECT_FALSE(truncateModel(m, {1, 1}).ok());
}

TEST(Hosvd, ModeOrderChangesNothingAtLosslessRanks) {
  const Tensor x = test::randomTensor({6, 5, 4}, 3);
  HosvdOptions o;
  o.modeOrder = {2, 0, 1};
  EXPECT_LT(relativeError(x, reconstruct(decompose(x, o))), test::kReconstruction);
  EXPECT_EQ(decompose(x, o).storedNumbers(), 6 * 5 * 4 + 36 + 25 + 16);
}

}  // namespace
}  // namespace mm
