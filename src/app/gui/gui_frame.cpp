// One frame of the app (GuiSession::frame): events (window callbacks or the script) into the input queue, the
// background jobs' results, the panels, then the input (after the panels, so ImGui's capture is known), drops,
// the model's pending changes, playback, the 3D view into its framebuffer (shown as a texture behind the
// panels), and ImGui on top.
#include <glad/gl.h>
#include <imgui.h>
#include <imgui_impl_glfw.h>
#include <imgui_impl_opengl3.h>

#include <algorithm>
#include <cstdint>

#include "app/gui/gui_app.h"
#include "app/gui/gui_input.h"
#include "app/gui/model_view.h"
#include "app/gui/panels.h"
#include "app/gui/scene_view.h"
#include "render/context.h"
#include "render/framebuffer.h"
#include "render/png.h"
#include "render/renderer.h"

namespace mm::app {

void GuiSession::frame(double dt) {
  (void)context_->makeCurrent();
  context_->pollEvents();  // a window's callbacks push into state_.input
  while (scriptNext_ < script_.size() && script_[scriptNext_].frame <= frameIndex_) {
    state_.input.events.push_back(std::move(script_[scriptNext_++].event));
  }
  ++frameIndex_;
  pollModelJob(state_);
  pollDtwJob(state_);
  if (options_.syncJobs && state_.dtw.pending) {
    state_.dtwJob.wait();
    pollDtwJob(state_);
  }
  ImGuiIO& io = ImGui::GetIO();
  if (platformReady_) {
    ImGui_ImplGlfw_NewFrame();
  } else {
    io.DisplaySize = ImVec2(static_cast<float>(context_->width()), static_cast<float>(context_->height()));
    io.DeltaTime = static_cast<float>(dt > 0.0 ? dt : 1.0 / 60.0);
    feedImGui(state_.input.events);  // what ImGui's GLFW back end does in a window
  }
  ImGui_ImplOpenGL3_NewFrame();
  ImGui::NewFrame();
  drawMainPanel(state_, io.DisplaySize.x, io.DisplaySize.y);
  drawTimeline(state_, io.DisplaySize.x, io.DisplaySize.y);
  layoutView();
  processInput(state_, {io.WantCaptureMouse, io.WantCaptureKeyboard});
  handleDrops(state_);
  updateModel(state_);
  advance(state_.playback, platformReady_ ? static_cast<double>(io.DeltaTime) : dt);
  drawView();
  ImGui::Render();

  context_->beginFrame();
  glClearColor(0.08f, 0.08f, 0.09f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
  ImGui_ImplOpenGL3_RenderDrawData(ImGui::GetDrawData());
  if (state_.exporting.screenshotRequested) saveScreenshot();
  context_->endFrame();
}

// The 3D view: right of the panel, above the timeline; in GL pixels (origin bottom left) for drawing and in
// window coordinates (origin top left) for the input.
void GuiSession::layoutView() {
  const ImGuiIO& io = ImGui::GetIO();
  const int w = context_->width(), h = context_->height();
  const float sx = io.DisplaySize.x > 0 ? static_cast<float>(w) / io.DisplaySize.x : 1.0f;
  const float sy = io.DisplaySize.y > 0 ? static_cast<float>(h) / io.DisplaySize.y : 1.0f;
  ViewOptions& o = state_.options;
  o.viewportX = static_cast<int>(static_cast<float>(state_.panelWidth) * sx);
  o.viewportY = static_cast<int>(static_cast<float>(state_.timelineHeight) * sy);
  o.viewportW = std::max(1, w - o.viewportX);
  o.viewportH = std::max(1, h - o.viewportY);
  o.viewLeft = static_cast<float>(o.viewportX) / sx;
  o.viewTop = io.DisplaySize.y - static_cast<float>(o.viewportY + o.viewportH) / sy;
  o.viewWidth = static_cast<float>(o.viewportW) / sx;
  o.viewHeight = static_cast<float>(o.viewportH) / sy;
}

void GuiSession::drawView() {
  const ViewOptions& o = state_.options;
  const float aspect = static_cast<float>(o.viewportW) / static_cast<float>(o.viewportH);
  buildScene(state_, aspect);
  if (Status st = view_->resize(o.viewportW, o.viewportH, 4); !st) {
    state_.error("3D view: " + st.error().what());
    return;
  }
  view_->bind();
  renderer_->draw(state_.scene, o.viewportW, o.viewportH);
  view_->resolve();
  ImGui::GetBackgroundDrawList()->AddImage(
      reinterpret_cast<ImTextureID>(static_cast<intptr_t>(view_->texture())), ImVec2(o.viewLeft, o.viewTop),
      ImVec2(o.viewLeft + o.viewWidth, o.viewTop + o.viewHeight), ImVec2(0, 1), ImVec2(1, 0));
}

void GuiSession::saveScreenshot() {
  state_.exporting.screenshotRequested = false;
  if (Status st = context_->readPixels(frameImage_); !st) {
    state_.error("screenshot: " + st.error().what());
    return;
  }
  if (Status st = render::writePng(state_.exporting.screenshotPath, frameImage_); !st) {
    state_.error("screenshot: " + st.error().what());
    return;
  }
  state_.info("wrote " + state_.exporting.screenshotPath);
}

}  // namespace mm::app
