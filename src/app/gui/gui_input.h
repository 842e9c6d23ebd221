// The one place window input takes effect (input_events.h has the events): the GLFW callbacks of a window and
// the scripted events of a headless run feed the same queue (AppState::input), and processInput applies it once
// a frame, after the panels, so that ImGui's capture of the mouse and keyboard is known.
#pragma once

#include <vector>

#include "app/gui/app_state.h"
#include "app/gui/input_events.h"

struct GLFWwindow;

namespace mm::app {

// Camera response (the same for the mouse and for scripts): degrees per pixel of a left drag, metres per pixel
// per metre of distance of a right or middle drag, distance factor per wheel step (< 1 comes closer).
inline constexpr float kOrbitDegreesPerPixel = 0.3f;
inline constexpr float kPanPerPixel = 0.0015f;
inline constexpr float kZoomPerWheelStep = 0.9f;

struct InputCapture {
  bool mouse = false;     // ImGui uses the mouse (over a panel, or dragging a widget)
  bool keyboard = false;  // ImGui uses the keyboard (a text field)
};

// Applies and clears state.input.events: orbit, pan and zoom of state.options.camera (drags that start over the
// 3D view, state.options.view*), the keys, and dropped files (appended to state.dropQueue, loaded by
// handleDrops).
void processInput(AppState& state, InputCapture capture);

// Window: GLFW callbacks (cursor, buttons, wheel, keys, drops) that push InputEvents into state.input. Install
// before ImGui's GLFW back end, which chains to them. The window's user pointer becomes &state.
void installInputCallbacks(GLFWwindow* window, AppState& state);

// Headless (no platform back end): hands the queued events to ImGui as its GLFW back end does in a window.
void feedImGui(const std::vector<InputEvent>& events);

}  // namespace mm::app
