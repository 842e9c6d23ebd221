#include "core/align/feature_distance.h"

#include <gtest/gtest.h>

#include <cmath>

#include "support/tolerances.h"

namespace mm {
namespace {

TEST(FeatureDistance, BlocksAreCentredScaledAndWeighted) {
  RowMatrix a1(3, 1), b1(2, 1), a2(3, 2), b2(2, 2);
  a1 << 1, 2, 3;
  b1 << 4, 5;
  a2 << 100, 0, 200, 0, 300, 0;
  b2 << 400, 0, 500, 0;
  Result<FeaturePair> p = combineFeatures({{"x", 1.0, a1}, {"y", 2.0, a2}}, {{"x", 1.0, b1}, {"y", 2.0, b2}});
  ASSERT_TRUE(p.ok()) << p.error().what();
  // Block x over both clips: 1..5, mean 3, rms deviation sqrt(2).
  EXPECT_NEAR(p->a(0, 0), -2.0 / std::sqrt(2.0), test::kExact);
  EXPECT_NEAR(p->b(1, 0), 2.0 / std::sqrt(2.0), test::kExact);
  // Block y: the same shape times 100 in one of 2 dims; rms over both dims = 100 sqrt(2)/sqrt(2) = 100; weight 2.
  EXPECT_NEAR(p->a(0, 1), 2.0 * -200.0 / 100.0, test::kExact);
  EXPECT_NEAR(p->a(0, 2), 0.0, test::kExact);  // constant dim: zero after centring
  // The unit of a block does not matter.
  RowMatrix a3 = a1 * 1000.0, b3 = b1 * 1000.0;
  Result<FeaturePair> q = combineFeatures({{"x", 1.0, a3}}, {{"x", 1.0, b3}});
  ASSERT_TRUE(q.ok());
  EXPECT_NEAR(q->a(0, 0), p->a(0, 0), 1e-12);
}

TEST(FeatureDistance, MismatchedBlocksAreErrors) {
  RowMatrix a(3, 2), b(3, 3);
  a.setZero();
  b.setZero();
  EXPECT_FALSE(combineFeatures({{"x", 1.0, a}}, {{"x", 1.0, b}}).ok());
  EXPECT_FALSE(combineFeatures({{"x", 1.0, a}}, {}).ok());
  EXPECT_FALSE(combineFeatures({{"x", 1.0, a}}, {{"y", 1.0, a}}).ok());
}

TEST(FeatureDistance, WindowFeaturesAreNormalisedSums) {
  FeatureMatrix f(4, 2);
  f << 1, 0, 0, 1, 1, 1, 0, 0;
  const FeatureMatrix w = windowFeatures(f, 2);
  EXPECT_NEAR(w(0, 0), 1 / std::sqrt(2.0), test::kExact);  // (1,0)+(0,1)
  EXPECT_NEAR(w(1, 0), 1 / std::sqrt(5.0), test::kExact);  // (0,1)+(1,1) = (1,2)
  EXPECT_NEAR(w(1, 1), 2 / std::sqrt(5.0), test::kExact);
  EXPECT_NEAR(w(2, 0), 1 / std::sqrt(2.0), test::kExact);  // (1,1)+(0,0)
  EXPECT_NEAR(w(3, 0), 0.0, test::kExact);                 // zero stays zero
  for (int i = 0; i < 3; ++i) EXPECT_NEAR(w.row(i).norm(), 1.0, test::kExact);
  // Distances lie in [0, 2].
  const double d = 1.0 - w.row(0).dot(-w.row(0));
  EXPECT_NEAR(d, 2.0, test::kExact);
}

TEST(FeatureDistance, ManyClipsShareOneNormalisation) {
  RowMatrix a(2, 1), b(2, 1), c(2, 1);
  a << 0, 2;
  b << 4, 6;
  c << 8, 10;
  auto all = combineFeatureSets({{{"x", 3.0, a}}, {{"x", 3.0, b}}, {{"x", 3.0, c}}});
  ASSERT_TRUE(all.ok()) << all.error().what();
  // Over all six values: mean 5, rms deviation sqrt(70/6); weight 3.
  const double sigma = std::sqrt(70.0 / 6.0);
  EXPECT_NEAR((*all)[0](0, 0), 3.0 * -5.0 / sigma, test::kExact);
  EXPECT_NEAR((*all)[2](1, 0), 3.0 * 5.0 / sigma, test::kExact);
  // Two clips: what combineFeatures gives.
  auto two = combineFeatureSets({{{"x", 1.0, a}}, {{"x", 1.0, b}}});
  auto pair = combineFeatures({{"x", 1.0, a}}, {{"x", 1.0, b}});
  ASSERT_TRUE(two.ok() && pair.ok());
  EXPECT_EQ((*two)[0], pair->a);
  EXPECT_EQ((*two)[1], pair->b);
  EXPECT_FALSE(combineFeatureSets({}).ok());
  EXPECT_FALSE(combineFeatureSets({{{"x", 1.0, a}}, {{"y", 1.0, b}}}).ok());
}

TEST(FeatureDistance, CentredWindowsSumAroundTheirFrame) {
  FeatureMatrix g(5, 2);
  g << 1, 0, 0, 1, 1, 1, 1, 0, 0, 1;
  // Window 3: frames i-1 .. i+1; window 4: i-1 .. i+2; both truncated at the ends.
  const FeatureMatrix w3 = windowFeatures(g, 3, true);
  EXPECT_NEAR(w3(0, 0), 1 / std::sqrt(2.0), test::kExact);  // (1,0)+(0,1)
  EXPECT_NEAR(w3(1, 0), 2 / std::sqrt(8.0), test::kExact);  // (1,0)+(0,1)+(1,1) = (2,2)
  EXPECT_NEAR(w3(4, 0), 1 / std::sqrt(2.0), test::kExact);  // (1,0)+(0,1)
  const FeatureMatrix w4 = windowFeatures(g, 4, true);
  const FeatureMatrix forward = windowFeatures(g, 4);
  for (int i = 1; i < 5; ++i) EXPECT_EQ(w4.row(i), forward.row(i - 1)) << i;
  EXPECT_NEAR(w4(0, 0), 1 / std::sqrt(2.0), test::kExact);  // frames 0..2: (2,2)
  // Window 1 is the same either way.
  EXPECT_EQ(windowFeatures(g, 1, true), windowFeatures(g, 1));
}

}  // namespace
}  // namespace mm
