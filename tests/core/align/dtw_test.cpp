#include "core/align/dtw.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/dtw_synthetic.h"
#include "support/tolerances.h"

namespace mm {
namespace {

// Mean matched frame of `a` (rows) for every frame j of `b` (columns).
std::vector<double> meanRowPerColumn(const WarpPath& path, int m) {
  std::vector<double> sum(static_cast<std::size_t>(m), 0.0), count(static_cast<std::size_t>(m), 0.0);
  for (const PathStep& s : path) {
    sum[static_cast<std::size_t>(s.j)] += s.i;
    count[static_cast<std::size_t>(s.j)] += 1.0;
  }
  for (int j = 0; j < m; ++j) sum[static_cast<std::size_t>(j)] /= count[static_cast<std::size_t>(j)];
  return sum;
}

TEST(ExactDtw, IdenticalSequencesGiveTheDiagonalAtZeroCost) {
  const test::SmoothSignal s(6);
  const FeatureMatrix a = s.sample(
      300, [](int i) { return i; }, 4);
  Result<DtwResult> r = exactDtw(a, a);
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_NEAR(r->cost, 0.0, test::kDtwZeroCost);
  ASSERT_EQ(r->path.size(), 300u);
  for (int k = 0; k < 300; ++k) EXPECT_EQ(r->path[static_cast<std::size_t>(k)], (PathStep{k, k}));
  EXPECT_EQ(r->cellsEvaluated, 300 * 300);
}

TEST(ExactDtw, RecoversALinearStretch) {
  // b(j) = s(j / 1.5): b is a copy of a slowed down by 1.5.
  const test::SmoothSignal s(6, 11);
  const int n = 400, m = 600;
  const FeatureMatrix a = s.sample(n, [](int i) { return i; });
  const FeatureMatrix b = s.sample(m, [](int j) { return j / 1.5; });
  Result<DtwResult> r = exactDtw(a, b);
  ASSERT_TRUE(r.ok()) << r.error().what();
  ASSERT_TRUE(isValidPath(r->path, n, m));
  const std::vector<double> matched = meanRowPerColumn(r->path, m);
  for (int j = 0; j < m; ++j)
    EXPECT_NEAR(matched[static_cast<std::size_t>(j)], std::min(n - 1.0, j / 1.5), test::kDtwWarpFrames) << "j=" << j;
}

TEST(ExactDtw, RecoversANonLinearWarp) {
  const test::SmoothSignal s(5, 3);
  const int n = 500, m = 450;
  const auto warp = [&](int j) {
    const double u = j / (m - 1.0);
    return (n - 1.0) * (0.6 * u * u + 0.4 * u);
  };
  const FeatureMatrix a = s.sample(n, [](int i) { return i; });
  const FeatureMatrix b = s.sample(m, warp);
  Result<DtwResult> r = exactDtw(a, b);
  ASSERT_TRUE(r.ok()) << r.error().what();
  ASSERT_TRUE(isValidPath(r->path, n, m));
  const std::vector<double> matched = meanRowPerColumn(r->path, m);
  int far = 0;
  for (int j = 0; j < m; ++j)
    if (std::abs(matched[static_cast<std::size_t>(j)] - warp(j)) > test::kDtwWarpFrames) ++far;
  // Where the warp is steeper than 1 (late columns), several rows share a column and the mean is exact;
  // allow no column to miss by more than two frames.
  EXPECT_EQ(far, 0);
}

TEST(ExactDtw, CostOnlyVariantsAgreeWithTheFullMatrix) {
  const FeatureMatrix a = test::randomFeatures(90, 4, 1);
  const FeatureMatrix b = test::randomFeatures(130, 4, 2);
  Result<DtwResult> full = exactDtw(a, b);
  Result<DtwResult> lin = exactDtwCost(a, b);
  ASSERT_TRUE(full.ok() && lin.ok());
  EXPECT_NEAR(full->cost, lin->cost, test::kExact * 100);
  EXPECT_NEAR(full->cost, pathCost(a, b, full->path), 1e-9);
  EXPECT_TRUE(lin->path.empty());
  EXPECT_LT(lin->bytesAllocated, full->bytesAllocated / 20);
  std::vector<double> rows;
  const double f = dtwCostLinear(
      90, 130, [&](int i, int j) { return 1.0 - a.row(i).dot(b.row(j)); }, rows);
  EXPECT_NEAR(f, full->cost, 1e-9);
}

TEST(ExactDtw, OptimalAgainstBruteForceOnTinyInputs) {
  // Every monotone continuous path of a 4 x 5 problem, enumerated: the DTW cost is the minimum.
  const FeatureMatrix a = test::randomFeatures(4, 3, 5);
  const FeatureMatrix b = test::randomFeatures(5, 3, 6);
  double best = 1e300;
  const std::function<void(int, int, double)> walk = [&](int i, int j, double c) {
    c += 1.0 - a.row(i).dot(b.row(j));
    if (i == 3 && j == 4) {
      best = std::min(best, c);
      return;
    }
    if (i < 3) walk(i + 1, j, c);
    if (j < 4) walk(i, j + 1, c);
    if (i < 3 && j < 4) walk(i + 1, j + 1, c);
  };
  walk(0, 0, 0.0);
  Result<DtwResult> r = exactDtw(a, b);
  ASSERT_TRUE(r.ok());
  EXPECT_NEAR(r->cost, best, 1e-12);
}

TEST(ExactDtw, EmptyOrOneFrameInputsAreErrors) {
  const FeatureMatrix a = test::randomFeatures(10, 3, 1);
  const FeatureMatrix one = test::randomFeatures(1, 3, 1);
  const FeatureMatrix empty(0, 3);
  for (const FeatureMatrix* bad : {&one, &empty}) {
    Result<DtwResult> r = exactDtw(a, *bad);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("at least 2 frames"), std::string::npos) << r.error().what();
    EXPECT_FALSE(exactDtwCost(*bad, a).ok());
  }
  const FeatureMatrix wrongDims = test::randomFeatures(10, 4, 1);
  Result<DtwResult> r = exactDtw(a, wrongDims);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("dimensions"), std::string::npos);
  FeatureMatrix nan = a;
  nan(3, 1) = std::nan("");
  EXPECT_FALSE(exactDtw(a, nan).ok());
}

TEST(ExactDtw, PathValidityChecks) {
  EXPECT_TRUE(isValidPath({{0, 0}, {1, 1}, {1, 2}, {2, 2}}, 3, 3));
  EXPECT_FALSE(isValidPath({{0, 0}, {2, 2}}, 3, 3));                  // jump
  EXPECT_FALSE(isValidPath({{0, 0}, {1, 1}, {1, 0}, {2, 2}}, 3, 3));  // backwards
  EXPECT_FALSE(isValidPath({{0, 1}, {1, 2}}, 2, 3));                  // wrong start
  EXPECT_FALSE(isValidPath({}, 2, 2));
}

}  // namespace
}  // namespace mm
