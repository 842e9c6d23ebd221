#include "core/align/imdtw.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/dtw_synthetic.h"
#include "support/tolerances.h"

namespace mm {
namespace {

TEST(Imdtw, WideRadiusEqualsExactDtwOnRandomInputs) {
  for (unsigned seed = 1; seed <= 8; ++seed) {
    const int n = 40 + static_cast<int>(seed) * 9, m = 70 + static_cast<int>(seed) * 5;
    const FeatureMatrix a = test::randomFeatures(n, 5, seed);
    const FeatureMatrix b = test::randomFeatures(m, 5, seed + 100);
    Result<DtwResult> exact = exactDtw(a, b);
    ImdtwOptions opt;
    opt.radius = 200;  // the tube covers the whole matrix at every level
    opt.coarsestFrames = 8;
    Result<ImdtwResult> r = imdtw(a, b, opt);
    ASSERT_TRUE(exact.ok() && r.ok()) << (r.ok() ? "" : r.error().what());
    EXPECT_GE(r->levels, 2);
    EXPECT_NEAR(r->dtw.cost, exact->cost, 1e-9) << "seed " << seed;
    EXPECT_TRUE(isValidPath(r->dtw.path, n, m));
    EXPECT_NEAR(pathCost(a, b, r->dtw.path), r->dtw.cost, 1e-9);
  }
}

TEST(Imdtw, NoCoarseningIsExactDtw) {
  const FeatureMatrix a = test::randomFeatures(50, 3, 4);
  const FeatureMatrix b = test::randomFeatures(60, 3, 5);
  ImdtwOptions opt;
  opt.maxLevels = 0;
  Result<ImdtwResult> r = imdtw(a, b, opt);
  Result<DtwResult> exact = exactDtw(a, b);
  ASSERT_TRUE(r.ok() && exact.ok());
  EXPECT_EQ(r->levels, 0);
  EXPECT_EQ(r->dtw.path, exact->path);
  EXPECT_EQ(r->dtw.cellsEvaluated, 50 * 60);
}

TEST(Imdtw, WithinOnePercentOnRealisticWarpsAndFarFewerCells) {
  const test::SmoothSignal s(8, 21);
  const int n = 3000, m = 2400;
  const auto warp = [&](int j) {
    const double u = j / (m - 1.0);
    return (n - 1.0) * (u + 0.08 * std::sin(6.283185307 * 2 * u));
  };
  const FeatureMatrix a = s.sample(
      n, [](int i) { return i; }, 8);
  FeatureMatrix b = s.sample(m, warp, 8);
  Result<DtwResult> exact = exactDtwCost(a, b);
  Result<ImdtwResult> r = imdtw(a, b);
  ASSERT_TRUE(exact.ok() && r.ok());
  EXPECT_NEAR(r->dtw.cost, exact->cost, test::kImdtwRelativeCost * exact->cost);
  EXPECT_TRUE(isValidPath(r->dtw.path, n, m));
  EXPECT_LT(r->dtw.cellsEvaluated * 20, exact->cellsEvaluated);
  // The finest tube holds only a band around the path.
  EXPECT_LT(r->tube.cellCount(), std::int64_t{n} * 60);
  for (const PathStep& p : r->dtw.path) ASSERT_TRUE(r->tube.contains(p.i, p.j));
}

TEST(Imdtw, ProjectedTubeIsMonotoneAndCoversThePath) {
  const WarpPath coarse = {{0, 0}, {1, 1}, {1, 2}, {2, 3}, {3, 3}};
  const Tube t = projectPath(coarse, 7, 8, 1);
  ASSERT_EQ(t.rows, 7);
  EXPECT_EQ(t.lo[0], 0);
  EXPECT_EQ(t.hi[6], 7);
  for (int i = 1; i < 7; ++i) {
    EXPECT_GE(t.lo[static_cast<std::size_t>(i)], t.lo[static_cast<std::size_t>(i - 1)]);
    EXPECT_GE(t.hi[static_cast<std::size_t>(i)], t.hi[static_cast<std::size_t>(i - 1)]);
    EXPECT_LE(t.lo[static_cast<std::size_t>(i)], t.hi[static_cast<std::size_t>(i - 1)] + 1);
  }
  for (const PathStep& s : coarse)
    for (int di = 0; di < 2; ++di)
      for (int dj = 0; dj < 2; ++dj)
        if (2 * s.i + di < 7) {
          EXPECT_TRUE(t.contains(2 * s.i + di, std::min(7, 2 * s.j + dj)));
        }
  EXPECT_EQ(t.cellCount(), t.offset[7]);
}

TEST(Imdtw, LongSequencesStayLinear) {
  // 20 000 frames each: the full matrix would be 4e8 cells (3.2 GB); IMDTW's tube stays a narrow band.
  const test::SmoothSignal s(4, 5);
  const int n = 20000;
  const FeatureMatrix a = s.sample(n, [](int i) { return 0.2 * i; });
  const FeatureMatrix b = s.sample(n, [](int i) { return 0.2 * i + 3.0 * std::sin(i * 0.001); });
  Result<ImdtwResult> r = imdtw(a, b);
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_LT(r->dtw.cellsEvaluated, std::int64_t{n} * 200);
  EXPECT_LT(r->dtw.bytesAllocated, std::size_t{64} << 20);
  EXPECT_TRUE(isValidPath(r->dtw.path, n, n));
}

TEST(Imdtw, BadInputsAreErrors) {
  const FeatureMatrix a = test::randomFeatures(10, 3, 1);
  EXPECT_FALSE(imdtw(a, FeatureMatrix(0, 3)).ok());
  EXPECT_FALSE(imdtw(FeatureMatrix(1, 3), a).ok());
  for (int levels : {0, 3}) {
    FeatureMatrix nan = test::randomFeatures(100, 3, 2);
    nan(37, 2) = std::nan("");
    ImdtwOptions o;
    o.maxLevels = levels;
    o.coarsestFrames = 4;
    Result<ImdtwResult> r = imdtw(nan, nan, o);
    ASSERT_FALSE(r.ok());
    EXPECT_NE(r.error().message.find("finite"), std::string::npos);
  }
  ImdtwOptions opt;
  opt.radius = -1;
  EXPECT_FALSE(imdtw(a, a, opt).ok());
  Tube broken = fullTube(10, 10);
  broken.lo[0] = 1;
  EXPECT_FALSE(tubeDtw(a, a, broken).ok());
}

}  // namespace
}  // namespace mm
