#include "render/renderer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "render/context.h"
#include "render/png.h"
#include "render/scene_builder.h"
#include "test_figures.h"

namespace mm::render {
namespace {

TEST(Renderer, DrawsAHandMadeSkeletonOffscreen) {
  auto ctx = createContext({Backend::kOffscreen, 480, 270, 4, "test", false});
  ASSERT_TRUE(ctx.ok()) << ctx.error().what();
  auto renderer = Renderer::create();
  ASSERT_TRUE(renderer.ok()) << renderer.error().what();
  const Skeleton s = test::handMadeSkeleton();
  const Motion m = test::handMadeWalk(s);
  Scene scene;
  scene.figures.push_back(figureAtFrame(s, m, 5, kRed));
  frameScene(scene, 480.0f / 270.0f);
  Image img;
  (*ctx)->beginFrame();
  (*renderer)->draw(scene, 480, 270);
  ASSERT_TRUE((*ctx)->readPixels(img).ok());
  EXPECT_EQ(img.width, 480);
  EXPECT_EQ(img.height, 270);
  ASSERT_TRUE(writePng(std::filesystem::path("renderer_smoke.png"), img).ok());
  // The centre column holds the red figure somewhere; the top row is sky.
  int red = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Rgb c = img.get(x, y);
      if (c.r > 150 && c.g < 110 && c.b < 110) ++red;
    }
  EXPECT_GT(red, 500);
  const Rgb sky = img.get(5, 2);
  EXPECT_GT(sky.b, 180);
  std::printf("%s, %d red pixels\n", (*ctx)->describe().c_str(), red);
}

}  // namespace
}  // namespace mm::render
