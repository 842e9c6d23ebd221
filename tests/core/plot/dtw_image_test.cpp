#include "core/plot/dtw_image.h"

#include <gtest/gtest.h>

#include "support/dtw_synthetic.h"

namespace mm {
namespace {

TEST(DtwImage, DarkDiagonalRedPathNeutralOutsideTheTube) {
  const test::SmoothSignal s(4, 9);
  const FeatureMatrix a = s.sample(
      100, [](int i) { return i; }, 4);
  Result<DtwResult> r = exactDtw(a, a);
  ASSERT_TRUE(r.ok());
  DtwImageOptions opt;
  opt.maxSize = 200;
  const Image full = drawDtwImage(a, a, fullTube(100, 100), {}, opt);
  ASSERT_EQ(full.width, 200);                                 // 2 pixels a cell
  EXPECT_LT(full.get(51, 50).r, 20);                          // identical frames: black
  EXPECT_GT(full.get(10, 190).r, full.get(190, 190).r + 50);  // far off the diagonal: brighter
  const Image withPath = drawDtwImage(a, a, fullTube(100, 100), r->path, opt);
  EXPECT_EQ(withPath.get(101, 101).r, 255);
  EXPECT_EQ(withPath.get(101, 101).g, 0);

  ImdtwOptions io;
  io.radius = 2;
  io.coarsestFrames = 10;
  Result<ImdtwResult> t = imdtw(a, a, io);
  ASSERT_TRUE(t.ok());
  const Image tube = drawDtwImage(a, a, t->tube, t->dtw.path, opt);
  const Rgb o = tube.get(10, 190);
  EXPECT_EQ(o.r, opt.outside.r);
  EXPECT_EQ(o.b, opt.outside.b);
}

TEST(DtwImage, LongMatricesAreDownsampled) {
  const FeatureMatrix a = test::randomFeatures(3000, 3, 1);
  WarpPath diagonal;
  for (int k = 0; k < 1500; ++k) diagonal.push_back({k, k});
  const Tube t = projectPath(diagonal, 3000, 3000, 3);
  WarpPath fine;
  for (int k = 0; k < 3000; ++k) fine.push_back({k, k});
  const Image img = drawDtwImage(a, a, t, fine, {});
  EXPECT_EQ(img.width, 512);
  EXPECT_EQ(img.height, 512);
  EXPECT_EQ(img.get(100, 100).r, 255);                          // path
  EXPECT_EQ(img.get(400, 100).r, DtwImageOptions{}.outside.r);  // outside the band
}

TEST(DtwImage, DiagonalProfileFindsThePeriod) {
  // A periodic signal against itself: dark diagonals at multiples of the period (60 frames).
  const int n = 300;
  FeatureMatrix f(n, 2);
  for (int i = 0; i < n; ++i) f.row(i) << std::cos(6.283185307 * i / 60.0), std::sin(6.283185307 * i / 60.0);
  const DiagonalProfile all = diagonalMeans(f, f);
  EXPECT_EQ(all.mean.size(), static_cast<std::size_t>(2 * n - 1));
  EXPECT_EQ(all.firstOffset, 1 - n);
  const DiagonalProfile p = diagonalMeans(f, f, n / 4);  // diagonals of at least 75 cells: |d| <= 225
  EXPECT_EQ(p.firstOffset, -225);
  const std::vector<int> minima = profileMinima(p.mean, 0.1, 20);
  // Offsets -180, -120, ..., 180: 7 dark diagonals.
  ASSERT_EQ(minima.size(), 7u);
  EXPECT_EQ(minima[3] + p.firstOffset, 0);
  for (std::size_t k = 1; k < minima.size(); ++k) EXPECT_EQ(minima[k] - minima[k - 1], 60);
}

}  // namespace
}  // namespace mm
