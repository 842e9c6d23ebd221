// The GLFW window back end. Drawing is tested only when a display exists (DISPLAY set, e.g. under xvfb-run -a);
// the error without a display is tested everywhere.
#include <gtest/gtest.h>

#include <cstdlib>
#include <optional>
#include <string>

#include "render/context.h"
#include "render/image_compare.h"
#include "render/offscreen.h"
#include "render/renderer.h"
#include "render/scene_builder.h"
#include "test_figures.h"

namespace mm::render {
namespace {

// Sets or clears an environment variable for the scope of a test.
class ScopedEnv {
 public:
  explicit ScopedEnv(const char* name) : name_(name) {
    if (const char* v = std::getenv(name)) old_ = v;
  }
  ~ScopedEnv() {
    if (old_) ::setenv(name_, old_->c_str(), 1);
    else ::unsetenv(name_);
  }
  void unset() { ::unsetenv(name_); }

 private:
  const char* name_;
  std::optional<std::string> old_;
};

bool haveDisplay() {
  const char* d = std::getenv("DISPLAY");
  return d && *d;
}

TEST(WindowContext, WithoutADisplayTheErrorSaysWhatToDo) {
  ScopedEnv display("DISPLAY"), wayland("WAYLAND_DISPLAY");
  display.unset();
  wayland.unset();
  ContextOptions o;
  o.backend = Backend::kWindow;
  auto ctx = createContext(o);
  ASSERT_FALSE(ctx.ok());
  const std::string msg = ctx.error().what();
  EXPECT_NE(msg.find("no display"), std::string::npos) << msg;
  EXPECT_NE(msg.find("xvfb-run"), std::string::npos) << msg;
  EXPECT_NE(msg.find("modemorph render"), std::string::npos) << msg;
}

TEST(WindowContext, DrawsTheSameSceneAsOffscreen) {
  if (!haveDisplay()) GTEST_SKIP() << "no DISPLAY (run under xvfb-run -a to test the window back end)";
  const Skeleton s = test::handMadeSkeleton();
  const Motion m = test::handMadeWalk(s);
  Scene scene;
  scene.figures.push_back(figureAtFrame(s, m, 5, kOrange));
  frameScene(scene, 320.0f / 240.0f);

  ContextOptions o;
  o.backend = Backend::kWindow;
  o.width = 320;
  o.height = 240;
  o.vsync = false;
  auto window = createContext(o);
  ASSERT_TRUE(window.ok()) << window.error().what();
  Context& w = **window;
  EXPECT_NE(w.window(), nullptr);
  EXPECT_EQ(w.width(), 320);
  EXPECT_EQ(w.height(), 240);
  Image shown;
  {
    auto renderer = Renderer::create();
    ASSERT_TRUE(renderer.ok()) << renderer.error().what();
    w.beginFrame();
    (*renderer)->draw(scene, w.width(), w.height());
    ASSERT_TRUE(w.readPixels(shown).ok());
    w.endFrame();
    w.pollEvents();
    EXPECT_FALSE(w.shouldClose());
  }
  std::printf("window: %s\n", w.describe().c_str());

  // The same draw code offscreen (GLAD reloaded for OSMesa): only anti-aliased edges may differ.
  auto off = Offscreen::create(320, 240, 4);
  ASSERT_TRUE(off.ok()) << off.error().what();
  ASSERT_TRUE((*off)->render(scene).ok());
  const ImageDiff d = compareImages((*off)->image(), shown, 48);
  EXPECT_LT(d.differingShare, 0.03) << d.summary();
  ASSERT_TRUE(w.makeCurrent().ok());  // GL objects of the window die in its context
}

}  // namespace
}  // namespace mm::render
