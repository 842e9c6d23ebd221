// One rendering interface, two back ends chosen in one place (createContext): an OSMesa offscreen context
// (headless: tests, `modemorph render`) and a GLFW window (the viewer). Both load GL through GLAD2, so the
// same draw code (renderer.h) serves both.
//
// A frame: beginFrame() binds the target and viewport; draw; optionally readPixels(); endFrame() presents
// (window: swap buffers; offscreen: nothing).
#pragma once

#include <memory>
#include <string>

#include "core/base/error.h"
#include "core/plot/image.h"

struct GLFWwindow;

namespace mm::render {

enum class Backend { kOffscreen, kWindow };

struct ContextOptions {
  Backend backend = Backend::kOffscreen;
  int width = 1280;
  int height = 720;
  int samples = 4;  // MSAA samples (clamped to what the driver offers)
  std::string title = "modemorph";
  bool vsync = true;  // window only
};

class Context {
 public:
  virtual ~Context() = default;
  Context() = default;
  Context(const Context&) = delete;
  Context& operator=(const Context&) = delete;

  virtual Backend backend() const = 0;
  // Makes the context current on this thread and points GLAD at its GL functions.
  virtual Status makeCurrent() = 0;
  // Pixels of the render target (window: the framebuffer size, which may differ from the window size).
  virtual int width() const = 0;
  virtual int height() const = 0;
  // Offscreen: reallocates the target; window: resizes the window.
  virtual Status resize(int width, int height) = 0;

  virtual void beginFrame() = 0;
  // The colour drawn since beginFrame(), top row first (call before endFrame()).
  virtual Status readPixels(Image& out) = 0;
  virtual void endFrame() = 0;

  // Window only (offscreen: nothing / false / null).
  virtual void pollEvents() {}
  virtual bool shouldClose() const { return false; }
  virtual GLFWwindow* window() const { return nullptr; }

  // GL_VERSION and GL_RENDERER of the context, for logs.
  std::string describe() const;
};

// The one place that picks a back end. A window without a display is an Error that says so and names the
// alternatives (xvfb-run, or the offscreen `modemorph render`).
Result<std::unique_ptr<Context>> createContext(const ContextOptions& options);

// The two back ends (osmesa_context.cpp, glfw_context.cpp); call createContext instead.
Result<std::unique_ptr<Context>> createOffscreenContext(const ContextOptions& options);
Result<std::unique_ptr<Context>> createWindowContext(const ContextOptions& options);

}  // namespace mm::render
