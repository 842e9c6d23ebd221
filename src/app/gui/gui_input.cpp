#include "app/gui/gui_input.h"

#define GLFW_INCLUDE_NONE
#include <GLFW/glfw3.h>
#include <imgui.h>

#include <cmath>

#include "app/gui/playback.h"

namespace mm::app {
namespace {

bool overView(const ViewOptions& o, double x, double y) {
  return x >= o.viewLeft && y >= o.viewTop && x < o.viewLeft + o.viewWidth && y < o.viewTop + o.viewHeight;
}

void pressKey(AppState& state, InputKey key) {
  switch (key) {
    case InputKey::kFollow:
      state.options.follow = !state.options.follow;
      break;
    case InputKey::kPlay:
      togglePlay(state.playback);
      break;
    case InputKey::kStepBack:
      step(state.playback, -1);
      break;
    case InputKey::kStepForward:
      step(state.playback, 1);
      break;
    case InputKey::kFrameView:
      state.options.framed = false;
      break;
  }
}

AppState* stateOf(GLFWwindow* window) { return static_cast<AppState*>(glfwGetWindowUserPointer(window)); }

void onCursor(GLFWwindow* window, double x, double y) {
  if (AppState* s = stateOf(window)) s->input.events.push_back(InputEvent::cursor(x, y));
}

void onButton(GLFWwindow* window, int button, int action, int /*mods*/) {
  AppState* s = stateOf(window);
  if (!s || button < 0 || button > 2 || action == GLFW_REPEAT) return;
  s->input.events.push_back(InputEvent::mouseButton(button, action == GLFW_PRESS));
}

void onScroll(GLFWwindow* window, double dx, double dy) {
  if (AppState* s = stateOf(window)) s->input.events.push_back(InputEvent::scroll(dy, dx));
}

void onKey(GLFWwindow* window, int key, int /*scancode*/, int action, int mods) {
  AppState* s = stateOf(window);
  if (!s || action != GLFW_PRESS || mods != 0) return;
  switch (key) {
    case GLFW_KEY_F:
      s->input.events.push_back(InputEvent::keyPress(InputKey::kFollow));
      break;
    case GLFW_KEY_SPACE:
      s->input.events.push_back(InputEvent::keyPress(InputKey::kPlay));
      break;
    case GLFW_KEY_LEFT:
      s->input.events.push_back(InputEvent::keyPress(InputKey::kStepBack));
      break;
    case GLFW_KEY_RIGHT:
      s->input.events.push_back(InputEvent::keyPress(InputKey::kStepForward));
      break;
    case GLFW_KEY_HOME:
      s->input.events.push_back(InputEvent::keyPress(InputKey::kFrameView));
      break;
    default:
      break;
  }
}

void onDrop(GLFWwindow* window, int count, const char** paths) {
  AppState* s = stateOf(window);
  if (!s) return;
  std::vector<std::filesystem::path> files;
  for (int i = 0; i < count; ++i) files.emplace_back(paths[i]);
  s->input.events.push_back(InputEvent::drop(std::move(files)));
}

}  // namespace

void processInput(AppState& state, InputCapture capture) {
  PointerState& p = state.input.pointer;
  render::Camera& cam = state.options.camera;
  for (InputEvent& e : state.input.events) {
    switch (e.kind) {
      case InputEvent::Kind::kCursor: {
        const double dx = p.known ? e.x - p.x : 0.0, dy = p.known ? e.y - p.y : 0.0;
        p.x = e.x;
        p.y = e.y;
        p.known = true;
        if (p.dragging[0])
          cam.orbit(-kOrbitDegreesPerPixel * static_cast<float>(dx), kOrbitDegreesPerPixel * static_cast<float>(dy));
        if (p.dragging[1] || p.dragging[2]) {
          const float k = cam.distance * kPanPerPixel;
          cam.pan(-k * static_cast<float>(dx), k * static_cast<float>(dy));
        }
        break;
      }
      case InputEvent::Kind::kButton: {
        const int b = e.button;
        if (b < 0 || b > 2) break;
        p.down[b] = e.pressed;
        p.dragging[b] = e.pressed && p.known && !capture.mouse && overView(state.options, p.x, p.y);
        break;
      }
      case InputEvent::Kind::kScroll:
        if (e.y != 0.0 && p.known && !capture.mouse && overView(state.options, p.x, p.y)) {
          cam.zoom(std::pow(kZoomPerWheelStep, static_cast<float>(e.y)));
        }
        break;
      case InputEvent::Kind::kKey:
        if (e.pressed && !capture.keyboard) pressKey(state, e.key);
        break;
      case InputEvent::Kind::kDrop:
        for (auto& path : e.paths) state.dropQueue.push_back(std::move(path));
        break;
    }
  }
  state.input.events.clear();
}

void installInputCallbacks(GLFWwindow* window, AppState& state) {
  glfwSetWindowUserPointer(window, &state);
  glfwSetCursorPosCallback(window, onCursor);
  glfwSetMouseButtonCallback(window, onButton);
  glfwSetScrollCallback(window, onScroll);
  glfwSetKeyCallback(window, onKey);
  glfwSetDropCallback(window, onDrop);
}

void feedImGui(const std::vector<InputEvent>& events) {
  ImGuiIO& io = ImGui::GetIO();
  for (const InputEvent& e : events) {
    switch (e.kind) {
      case InputEvent::Kind::kCursor:
        io.MousePos = ImVec2(static_cast<float>(e.x), static_cast<float>(e.y));
        break;
      case InputEvent::Kind::kButton:
        if (e.button >= 0 && e.button < 3) io.MouseDown[e.button] = e.pressed;
        break;
      case InputEvent::Kind::kScroll:
        io.MouseWheel += static_cast<float>(e.y);
        io.MouseWheelH += static_cast<float>(e.x);
        break;
      case InputEvent::Kind::kKey:
      case InputEvent::Kind::kDrop:
        break;
    }
  }
}

}  // namespace mm::app
