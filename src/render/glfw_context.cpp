// The window back end: a GLFW window with an OpenGL 3.3 core forward-compatible context, drawing into the
// default (multisampled) framebuffer.
#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <glad/gl.h>

#include <cstdlib>
#include <string>
#include <vector>

#include "render/context.h"
#include "render/framebuffer.h"

namespace mm::render {
namespace {

// The last GLFW error (GLFW reports through a callback).
std::string& lastGlfwError() {
  thread_local std::string message;
  return message;
}

void onGlfwError(int code, const char* description) {
  lastGlfwError() = "GLFW error " + std::to_string(code) + ": " + (description ? description : "");
}

class WindowContext final : public Context {
 public:
  explicit WindowContext(GLFWwindow* window) : window_(window) {}
  ~WindowContext() override {
    glfwDestroyWindow(window_);
    glfwTerminate();
  }

  Backend backend() const override { return Backend::kWindow; }

  Status makeCurrent() override {
    glfwMakeContextCurrent(window_);
    if (gladLoadGL(glfwGetProcAddress) == 0) return makeError("could not load OpenGL functions through GLFW");
    return okStatus();
  }

  int width() const override {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return w;
  }
  int height() const override {
    int w = 0, h = 0;
    glfwGetFramebufferSize(window_, &w, &h);
    return h;
  }
  Status resize(int width, int height) override {
    glfwSetWindowSize(window_, width, height);
    return okStatus();
  }

  void beginFrame() override {
    glBindFramebuffer(GL_FRAMEBUFFER, 0);
    glViewport(0, 0, width(), height());
  }
  Status readPixels(Image& out) override {
    glBindFramebuffer(GL_READ_FRAMEBUFFER, 0);
    glReadBuffer(GL_BACK);
    readBoundPixels(width(), height(), scratch_, out);
    return okStatus();
  }
  void endFrame() override { glfwSwapBuffers(window_); }

  void pollEvents() override { glfwPollEvents(); }
  bool shouldClose() const override { return glfwWindowShouldClose(window_) != 0; }
  GLFWwindow* window() const override { return window_; }

 private:
  GLFWwindow* window_;
  std::vector<std::uint8_t> scratch_;
};

}  // namespace

Result<std::unique_ptr<Context>> createWindowContext(const ContextOptions& options) {
  glfwSetErrorCallback(onGlfwError);
  lastGlfwError().clear();
  if (glfwInit() != GLFW_TRUE) {
    const char* display = std::getenv("DISPLAY");
    const char* wayland = std::getenv("WAYLAND_DISPLAY");
    const bool noDisplay = (display == nullptr || *display == '\0') && (wayland == nullptr || *wayland == '\0');
    std::string message = noDisplay ? "cannot open a window: there is no display (DISPLAY is not set)"
                                    : "cannot open a window on display " + std::string(display ? display : "");
    message += " (" + lastGlfwError() +
               "). Run under a virtual display (xvfb-run -a modemorph ...) or use the "
               "offscreen command `modemorph render`, which needs no display.";
    return makeError(message);
  }
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 3);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 3);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_SAMPLES, options.samples > 1 ? options.samples : 0);
  GLFWwindow* window = glfwCreateWindow(options.width, options.height, options.title.c_str(), nullptr, nullptr);
  if (window == nullptr) {
    const std::string err = lastGlfwError();
    glfwTerminate();
    return makeError("cannot create an OpenGL 3.3 core window (" + err + ")");
  }
  auto context = std::make_unique<WindowContext>(window);
  if (auto s = context->makeCurrent(); !s) return s.error();
  glfwSwapInterval(options.vsync ? 1 : 0);
  return std::unique_ptr<Context>(std::move(context));
}

}  // namespace mm::render
