#include "render/renderer.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "render/context.h"
#include "render/image_compare.h"
#include "render/offscreen.h"
#include "render/png.h"
#include "render/scene_builder.h"
#include "support/tolerances.h"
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
  ASSERT_TRUE(writePng(std::filesystem::temp_directory_path() / "modemorph_renderer_smoke.png", img).ok());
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

// A translucent ball: a figure with one point and no bones.
Figure ball(glm::vec3 centre, glm::vec3 colour) {
  Figure f;
  f.points = {centre};
  f.jointRadius = 0.35f;
  f.colour = colour;
  f.opacity = 0.5f;
  f.castsShadow = false;
  return f;
}

// Two half-transparent balls, red in front of blue, seen along the line through both: the overlap must show red
// over blue (red dominant), whichever comes first in the scene. Drawn in scene order, the red-first scene would
// put blue over red.
TEST(Renderer, TranslucentThingsBlendBackToFrontWhateverTheSceneOrder) {
  auto o = Offscreen::create(160, 120, 4);
  ASSERT_TRUE(o.ok()) << o.error().what();
  const Figure nearRed = ball({0.0f, 1.0f, 0.6f}, {0.9f, 0.1f, 0.1f});
  const Figure farBlue = ball({0.0f, 1.0f, -0.6f}, {0.1f, 0.1f, 0.9f});
  Image images[2];
  for (int order = 0; order < 2; ++order) {
    Scene scene;
    scene.style.drawFloor = false;
    scene.camera.yawDegrees = 0.0f;  // the eye on +Z, looking along -Z: red is nearer
    scene.camera.pitchDegrees = 0.0f;
    scene.camera.target = {0.0f, 1.0f, 0.0f};
    scene.camera.distance = 4.0f;
    scene.figures = order == 0 ? std::vector<Figure>{nearRed, farBlue} : std::vector<Figure>{farBlue, nearRed};
    ASSERT_TRUE((*o)->render(scene).ok());
    images[order] = (*o)->image();
    const std::vector<Instance>& drawn = (*o)->renderer().translucentOrder();
    ASSERT_EQ(drawn.size(), 2u);
    EXPECT_LT(drawn[0].start.z, drawn[1].start.z) << "the far ball is drawn first";
    const Rgb centre = images[order].get(80, 60);
    EXPECT_GT(centre.r, centre.b + 10) << "order " << order << ": " << int(centre.r) << "," << int(centre.g) << ","
                                       << int(centre.b);
  }
  const ImageDiff d = compareImages(images[0], images[1], mm::test::kBlendOrderChannel);
  EXPECT_EQ(d.differingPixels, 0) << d.summary();
}

// Steady frames reuse every buffer: no instance buffer grows and the CPU-side arrays keep their storage.
TEST(Renderer, SteadyFramesDoNotAllocate) {
  auto o = Offscreen::create(160, 120, 4);
  ASSERT_TRUE(o.ok()) << o.error().what();
  const Skeleton s = test::handMadeSkeleton();
  const Motion m = test::handMadeWalk(s, 20);
  Scene scene;
  scene.figures.push_back(figureAtFrame(s, m, 0, kRed));
  addOnionSkin(scene, s, m, 10, 2, 4, kRed);
  frameScene(scene, 160.0f / 120.0f);
  ASSERT_TRUE((*o)->render(scene).ok());
  const int growths = (*o)->renderer().stats().bufferGrowths;
  const Instance* storage = (*o)->renderer().translucentOrder().data();
  const std::uint8_t* pixels = (*o)->image().pixels.data();
  for (int k = 0; k < 3; ++k) ASSERT_TRUE((*o)->render(scene).ok());
  EXPECT_EQ((*o)->renderer().stats().bufferGrowths, growths);
  EXPECT_EQ((*o)->renderer().translucentOrder().data(), storage);
  EXPECT_EQ((*o)->image().pixels.data(), pixels);
  EXPECT_GT((*o)->renderer().stats().translucentInstances, 0);
}

}  // namespace
}  // namespace mm::render
