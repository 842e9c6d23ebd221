#include "core/plot/feature_plot.h"

#include <gtest/gtest.h>

#include "core/physics/features_csv.h"
#include "core/plot/bitmap_font.h"
#include "support/asf_like_skeleton.h"

namespace mm {
namespace {

bool same(Rgb a, Rgb b) { return a.r == b.r && a.g == b.g && a.b == b.b; }

TEST(FeaturePlot, NiceTicks) {
  const std::vector<double> t = niceTicks(-12.3, 31.0, 8);
  ASSERT_FALSE(t.empty());
  EXPECT_DOUBLE_EQ(t.front(), -10.0);
  EXPECT_DOUBLE_EQ(t[1] - t[0], 5.0);
  EXPECT_LE(t.back(), 31.0);
  EXPECT_TRUE(niceTicks(1.0, 1.0, 5).empty());
}

TEST(FeaturePlot, DrawsCurvesAndShadesFlight) {
  const int n = 240;
  Eigen::MatrixXd acc = Eigen::MatrixXd::Zero(n, 3);
  for (int f = 100; f < 140; ++f) acc(f, 1) = -9.81;
  const Image img = plotComAcceleration(acc, 120.0, {{100, 139}}, {});
  EXPECT_EQ(img.width, 960);
  EXPECT_EQ(img.height, 400);
  // Middle of the flight phase, near the top of the plot (away from the curves): shaded, not white.
  const int xMid = 64 + (960 - 16 - 64) * 120 / 239;
  const Rgb shaded = img.get(xMid, 60);
  EXPECT_FALSE(same(shaded, {255, 255, 255}));
  EXPECT_GT(shaded.r, shaded.b);
  // Outside it (same height): white or grid grey.
  const Rgb outside = img.get(64 + 20, 60);
  EXPECT_EQ(outside.r, outside.b);
  // Some green (the y curve) is drawn.
  int green = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) green += same(img.get(x, y), {26, 152, 80});
  EXPECT_GT(green, 500);
}

TEST(BitmapFont, DrawsGlyphsOnlyWhereTheBitsAre) {
  Image img(20, 10);
  drawText(img, 1, 1, "1", {0, 0, 0});
  EXPECT_TRUE(same(img.get(1 + 2, 1), {0, 0, 0}));    // top of the 1
  EXPECT_TRUE(same(img.get(1, 1), {255, 255, 255}));  // left of it
  EXPECT_EQ(textWidth("AB"), 11);
  EXPECT_EQ(textWidth("AB", 2), 22);
  drawText(img, 15, 5, "\x01 offscreen", {0, 0, 0});  // unknown glyph and clipping: no crash
}

TEST(FeaturesCsv, HeaderAndOneRowPerFrame) {
  const Skeleton s = test::asfLikeSkeleton();
  Motion m;
  m.values = RowMatrix::Zero(5, s.dofCount());
  m.values.col(1).setConstant(1.0);
  const Result<PhysicsFeatures> p = computePhysicsFeatures(s, m);
  ASSERT_TRUE(p);
  const std::string csv = featuresCsv(*p);
  EXPECT_EQ(csv.rfind("frame,time,com_x,com_y,com_z,acc_x,acc_y,acc_z,L_x,L_y,L_z,flight\n", 0), 0u);
  EXPECT_EQ(std::count(csv.begin(), csv.end(), '\n'), 6);
  EXPECT_NE(csv.find("\n1,0.000000,"), std::string::npos);
  EXPECT_NE(csv.find("\n5,0.033333,"), std::string::npos);
}

}  // namespace
}  // namespace mm
