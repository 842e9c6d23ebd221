#include "core/plot/image.h"

#include <gtest/gtest.h>

namespace mm {
namespace {

TEST(Image, FillLineAndClip) {
  Image img(10, 5, {0, 0, 0});
  img.fillRect(-3, -3, 2, 2, {255, 0, 0});
  EXPECT_EQ(img.get(1, 1).r, 255);
  EXPECT_EQ(img.get(2, 2).r, 0);
  img.line(0, 4, 9, 4, {0, 255, 0});
  for (int x = 0; x < 10; ++x) EXPECT_EQ(img.get(x, 4).g, 255);
  img.line(-100, -100, 100, 100, {1, 2, 3});  // clipped, no crash
  EXPECT_EQ(img.get(3, 3).b, 3);
}

TEST(Image, BlendHalfway) {
  Image img(2, 2, {0, 0, 0});
  img.blendRect(0, 0, 2, 2, {200, 100, 50}, 0.5);
  EXPECT_EQ(img.get(0, 0).r, 100);
  EXPECT_EQ(img.get(1, 1).g, 50);
  EXPECT_EQ(grey(2.0).r, 255);
}

}  // namespace
}  // namespace mm
