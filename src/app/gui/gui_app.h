// The interactive app: a window (GLFW) or an offscreen OSMesa context, Dear ImGui panels (panels.h) over the
// 3D view (render/renderer.h drawing into a render::Framebuffer shown as a texture), the model and the DTW
// inspector computed in the background (model_job.h, dtw_view.h), input through one event layer (gui_input.h).
// The same loop serves the user, the headless tests (`--frames N --screenshot out.png --input script`) and the
// benchmark, through GuiSession. gui_session.cpp: set-up and shut-down; gui_frame.cpp: one frame; gui_run.cpp:
// the run loops.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/gui/app_state.h"
#include "app/gui/input_events.h"
#include "core/base/error.h"
#include "core/plot/image.h"

namespace mm::render {
class Context;
class Framebuffer;
class Renderer;
}  // namespace mm::render

namespace mm::app {

struct GuiOptions {
  std::filesystem::path manifest;  // "" = the default data set (HDM05 reach when the data is there, else built-in)
  bool builtin = false;            // force the built-in data set
  int frames = 0;                  // > 0: headless, run this many frames then stop
  std::filesystem::path screenshot;
  int width = 1280, height = 720;
  std::vector<std::string> sets;      // --set mode=label:w,... applied before the first frame
  bool offscreen = false;             // OSMesa even when a display exists
  std::string tab;                    // panel tab to open first: morph, truncation, dtw, plots, files
  bool persistSettings = true;        // ImGui ini in the user's config dir (headless runs never persist)
  std::filesystem::path inputScript;  // --input: scripted window events (input_events.h), replayed by frame
  bool syncJobs = false;              // wait for background jobs (DTW) the frame after they start: deterministic
                                      // headless frames (runGui sets it for --frames N)
};

// The default manifest (assets/datasets/hdm05-reach.toml from the source tree) when its first clip exists
// under the data root; else "" (meaning the built-in set).
std::filesystem::path defaultManifest();
// $XDG_CONFIG_HOME/modemorph/imgui.ini, else ~/.config/modemorph/imgui.ini ("" when neither is known).
std::filesystem::path settingsFile();
// DISPLAY or WAYLAND_DISPLAY is set.
bool haveDisplay();

class GuiSession {
 public:
  static Result<std::unique_ptr<GuiSession>> create(const GuiOptions& options);
  ~GuiSession();
  GuiSession(const GuiSession&) = delete;
  GuiSession& operator=(const GuiSession&) = delete;

  AppState& state() { return state_; }
  render::Context& context() { return *context_; }
  bool offscreen() const;

  // Starts the model build the options ask for.
  void startBuild();
  // Blocks until the build ends and installs it (headless runs: deterministic first frame).
  Status waitForModel();
  // Scripted events, each pushed into the input queue at the start of its frame (counted from the next frame()).
  void queueScript(std::vector<ScriptedEvent> events);
  // One frame of the app: events, jobs, panels, input, drops, model, playback, 3D view, ImGui; `dt` seconds.
  void frame(double dt);
  // The whole frame last drawn (3D view + panels), top row first.
  Status lastFrame(Image& out);
  bool shouldClose() const;

 private:
  GuiSession() = default;
  Status init(const GuiOptions& options);
  void layoutView();
  void drawView();
  void saveScreenshot();

  GuiOptions options_;
  AppState state_;
  std::unique_ptr<render::Context> context_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<render::Framebuffer> view_;  // the 3D view's 4x multisampled target
  std::vector<ScriptedEvent> script_;
  size_t scriptNext_ = 0;
  long frameIndex_ = 0;
  std::string iniPath_;
  bool imguiReady_ = false, platformReady_ = false, rendererReady_ = false;
  Image frameImage_;
};

// `modemorph` / `modemorph gui`: runs the app (interactive or headless) and returns the exit code.
int runGui(const GuiOptions& options);

}  // namespace mm::app
