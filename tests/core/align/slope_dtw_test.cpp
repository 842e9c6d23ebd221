// Slope-limited DTW (slope_dtw.h): the same optimum as a brute force over all paths that keep the limit, exactDtw
// when the limit cannot bind, paths that never run longer than the limit off the diagonal, IMDTW with the limit.
#include "core/align/slope_dtw.h"

#include <gtest/gtest.h>

#include <functional>
#include <limits>

#include "support/dtw_synthetic.h"
#include "support/tolerances.h"

namespace mm {
namespace {

// The longest run of (1,0) steps and of (0,1) steps along a path.
int longestOffDiagonalRun(const WarpPath& path) {
  int longest = 0, run = 0, last = -1;  // 0 vertical, 1 horizontal
  for (size_t k = 1; k < path.size(); ++k) {
    const int di = path[k].i - path[k - 1].i, dj = path[k].j - path[k - 1].j;
    const int kind = di == 1 && dj == 1 ? -1 : (di == 1 ? 0 : 1);
    run = kind < 0 ? 0 : (kind == last ? run + 1 : 1);
    last = kind;
    longest = std::max(longest, run);
  }
  return longest;
}

// The cheapest path with runs of at most maxRun, by trying every path (small n, m only).
double bruteForceCost(const FeatureMatrix& a, const FeatureMatrix& b, int maxRun) {
  const int n = static_cast<int>(a.rows()), m = static_cast<int>(b.rows());
  double best = std::numeric_limits<double>::infinity();
  WarpPath path{{0, 0}};
  std::function<void(double)> walk = [&](double cost) {
    const PathStep s = path.back();
    if (s.i == n - 1 && s.j == m - 1) {
      if (longestOffDiagonalRun(path) <= maxRun) best = std::min(best, cost);
      return;
    }
    for (const PathStep d : {PathStep{1, 1}, PathStep{1, 0}, PathStep{0, 1}}) {
      const PathStep next{s.i + d.i, s.j + d.j};
      if (next.i >= n || next.j >= m) continue;
      path.push_back(next);
      walk(cost + 1.0 - a.row(next.i).dot(b.row(next.j)));
      path.pop_back();
    }
  };
  walk(1.0 - a.row(0).dot(b.row(0)));
  return best;
}

TEST(SlopeLimitedDtw, FindsTheCheapestPathThatKeepsTheLimit) {
  for (unsigned seed = 1; seed <= 6; ++seed)
    for (int maxRun : {1, 2}) {
      const FeatureMatrix a = test::randomFeatures(6, 3, seed), b = test::randomFeatures(7, 3, seed + 50);
      auto r = slopeLimitedDtw(a, b, maxRun);
      ASSERT_TRUE(r.ok()) << r.error().what();
      ASSERT_TRUE(isValidPath(r->path, 6, 7));
      EXPECT_LE(longestOffDiagonalRun(r->path), maxRun);
      EXPECT_NEAR(r->cost, pathCost(a, b, r->path), test::kDtwZeroCost);
      EXPECT_NEAR(r->cost, bruteForceCost(a, b, maxRun), test::kDtwZeroCost) << "seed " << seed << " run " << maxRun;
    }
}

TEST(SlopeLimitedDtw, IsExactDtwWhereTheLimitCannotBind) {
  const FeatureMatrix a = test::randomFeatures(30, 4, 3), b = test::randomFeatures(41, 4, 4);
  auto exact = exactDtw(a, b);
  auto limited = slopeLimitedDtw(a, b, 100);
  auto none = slopeLimitedDtw(a, b, 0);
  ASSERT_TRUE(exact.ok() && limited.ok() && none.ok());
  EXPECT_NEAR(limited->cost, exact->cost, test::kDtwZeroCost);
  EXPECT_EQ(none->path, exact->path);
}

TEST(SlopeLimitedDtw, TheLimitCostsSomethingOnRandomFeatures) {
  // Unstructured rows: the free path zigzags off the diagonal; the limit forbids its long runs.
  const FeatureMatrix a = test::randomFeatures(80, 3, 8), b = test::randomFeatures(90, 3, 9);
  auto free = exactDtw(a, b);
  auto limited = slopeLimitedDtw(a, b, 1);
  ASSERT_TRUE(free.ok() && limited.ok());
  EXPECT_GT(longestOffDiagonalRun(free->path), 1);
  EXPECT_LE(longestOffDiagonalRun(limited->path), 1);
  EXPECT_GT(limited->cost, free->cost);
}

TEST(SlopeLimitedDtw, RecoversAStretchWithinItsSlope) {
  const test::SmoothSignal s(6, 11);
  const FeatureMatrix a = s.sample(200, [](int i) { return i; });
  const FeatureMatrix b = s.sample(300, [](int j) { return j / 1.5; });
  auto r = slopeLimitedDtw(a, b, 2);
  ASSERT_TRUE(r.ok()) << r.error().what();
  for (const PathStep& p : r->path) EXPECT_NEAR(p.i, p.j / 1.5, test::kDtwWarpFrames) << p.j;
}

TEST(SlopeLimitedDtw, RefusesLengthsTheLimitCannotJoin) {
  const FeatureMatrix a = test::randomFeatures(40, 3, 1), b = test::randomFeatures(10, 3, 2);
  auto r = slopeLimitedDtw(a, b, 1);  // slopes up to 2: 40 frames cannot meet 10
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().what().find("lengths differ"), std::string::npos) << r.error().what();
  EXPECT_TRUE(slopeLimitedDtw(a, b, 3).ok());  // slopes up to 4
  EXPECT_FALSE(slopeLimitedTubeDtw(a, b, fullTube(40, 10), kMaxSlopeRun + 1).ok());
}

TEST(SlopeLimitedDtw, ImdtwKeepsTheLimitAtEveryLevel) {
  const test::SmoothSignal s(6, 5);
  const int n = 1500, m = 1800;
  const FeatureMatrix a = s.sample(
      n, [](int i) { return i; }, 4);
  const FeatureMatrix b = s.sample(
      m, [&](int j) { return j * (n - 1.0) / (m - 1.0); }, 4);
  ImdtwOptions o;
  o.maxRun = 2;
  auto r = imdtw(a, b, o);
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_GT(r->levels, 0);
  ASSERT_TRUE(isValidPath(r->dtw.path, n, m));
  EXPECT_LE(longestOffDiagonalRun(r->dtw.path), 2);
  for (const PathStep& p : r->dtw.path) EXPECT_NEAR(p.j, p.i * (m - 1.0) / (n - 1.0), test::kDtwWarpFrames);
}

}  // namespace
}  // namespace mm
