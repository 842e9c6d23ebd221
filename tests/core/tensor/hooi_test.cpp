#include "core/tensor/hooi.h"

#include <gtest/gtest.h>

#include "support/tensor_testing.h"
#include "support/tolerances.h"

namespace mm {
namespace {

TuckerModel hosvdAt(const Tensor& x, TensorDims ranks, HosvdKind kind = HosvdKind::Sequential) {
  HosvdOptions o;
  o.ranks = std::move(ranks);
  o.kind = kind;
  return *computeHosvd(x, o);
}

TEST(Hooi, FitIsMonotoneAndAtLeastHosvd) {
  const Tensor x = test::randomTensor({10, 8, 6, 4}, 31);
  const TensorDims ranks{3, 3, 2, 2};
  for (HosvdKind kind : {HosvdKind::Sequential, HosvdKind::Plain}) {
    const TuckerModel start = hosvdAt(x, ranks, kind);
    HooiReport rep;
    HooiOptions o;
    o.maxIterations = 100;
    const TuckerModel m = *refineHooi(x, start, o, &rep);
    ASSERT_GE(rep.fit.size(), 2u);
    EXPECT_EQ(static_cast<int>(rep.fit.size()), rep.iterations + 1);
    for (size_t k = 1; k < rep.fit.size(); ++k) EXPECT_GE(rep.fit[k], rep.fit[k - 1] - test::kHooiFitSlack) << k;
    const double hosvdFit = 1.0 - relativeError(x, reconstruct(start));
    const double hooiFit = 1.0 - relativeError(x, reconstruct(m));
    EXPECT_GE(hooiFit, hosvdFit - test::kHooiFitSlack);
    EXPECT_NEAR(hooiFit, rep.fit.back(), test::kProjectedError);
    EXPECT_EQ(m.ranks(), ranks);
    for (const Eigen::MatrixXd& u : m.factors)
      EXPECT_LT((u.transpose() * u - Eigen::MatrixXd::Identity(u.cols(), u.cols())).norm(), test::kReconstruction);
  }
}

TEST(Hooi, ConvergesOnNoisyLowRankData) {
  Tensor x = reconstruct(test::randomLowRankModel({12, 9, 5, 4}, {4, 3, 2, 2}, 5));
  x.values() += 0.01 * test::randomTensor(x.dims(), 6).values();
  HooiReport rep;
  const TuckerModel m = *refineHooi(x, hosvdAt(x, {4, 3, 2, 2}), {}, &rep);
  EXPECT_TRUE(rep.converged);
  EXPECT_LT(rep.iterations, 50);
  EXPECT_GT(rep.fit.back(), 0.9);
  EXPECT_GE(rep.fit.back(), rep.fit.front());
  // Deterministic: the same call again gives the same factors.
  const TuckerModel again = *refineHooi(x, hosvdAt(x, {4, 3, 2, 2}));
  for (size_t n = 0; n < m.factors.size(); ++n) EXPECT_EQ(m.factors[n], again.factors[n]);
}

TEST(Hooi, ExactModelStopsAtOnce) {
  const Tensor x = reconstruct(test::randomLowRankModel({8, 7, 3}, {2, 3, 2}, 2));
  HooiReport rep;
  const TuckerModel m = *refineHooi(x, hosvdAt(x, {2, 3, 2}), {}, &rep);
  EXPECT_TRUE(rep.converged);
  EXPECT_LE(rep.iterations, 1);
  EXPECT_LT(relativeError(x, reconstruct(m)), test::kReconstruction);
}

TEST(Hooi, RejectsMismatchedModels) {
  const Tensor x = test::randomTensor({4, 3, 2}, 1);
  const TuckerModel other = hosvdAt(test::randomTensor({5, 3, 2}, 2), {2, 2, 1});
  auto r = refineHooi(x, other);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("factor 0"), std::string::npos);
  HooiOptions o;
  o.maxIterations = 0;
  EXPECT_FALSE(refineHooi(x, hosvdAt(x, {2, 2, 1}), o).ok());
}

}  // namespace
}  // namespace mm
