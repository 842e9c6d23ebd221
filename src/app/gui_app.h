// The interactive app: a window (GLFW) or an offscreen OSMesa context, Dear ImGui panels (panels.h) over the
// 3D view (render/renderer.h), a model built in the background (model_job.h). The same loop serves the user,
// the headless tests (`--frames N --screenshot out.png`) and the benchmark, through GuiSession.
#pragma once

#include <filesystem>
#include <memory>
#include <string>
#include <vector>

#include "app/app_state.h"
#include "app/view_target.h"
#include "core/error.h"
#include "core/image.h"

namespace mm::render {
class Context;
class Renderer;
}  // namespace mm::render

namespace mm::app {

struct GuiOptions {
  std::filesystem::path manifest;  // "" = the default data set (HDM05 reach when the data is there, else built-in)
  bool builtin = false;            // force the built-in data set
  int frames = 0;                  // > 0: headless, run this many frames then stop
  std::filesystem::path screenshot;
  int width = 1280, height = 720;
  std::vector<std::string> sets;   // --set mode=label:w,... applied before the first frame
  bool offscreen = false;          // OSMesa even when a display exists
  std::string tab;                 // panel tab to open first: morph, truncation, dtw, plots, files
  bool persistSettings = true;     // ImGui ini in the user's config dir (headless runs never persist)
  bool syncJobs = false;           // wait for background jobs (DTW) the frame after they start: deterministic
                                   // headless frames (runGui sets it for --frames N)
};

// The default manifest (assets/datasets/hdm05-reach.toml from the source tree) when its first clip exists
// under the data root; else "" (meaning the built-in set).
std::filesystem::path defaultManifest();
// $XDG_CONFIG_HOME/modemorph/imgui.ini, else ~/.config/modemorph/imgui.ini ("" when neither is known).
std::filesystem::path settingsFile();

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
  // One frame of the app: events, drops, model, panels, playback, 3D view, ImGui; `dt` seconds of time.
  void frame(double dt);
  // The whole frame last drawn (3D view + panels), top row first.
  Status lastFrame(Image& out);
  bool shouldClose() const;

 private:
  GuiSession() = default;
  Status init(const GuiOptions& options);
  void cameraInput();
  void saveScreenshot();

  GuiOptions options_;
  AppState state_;
  std::unique_ptr<render::Context> context_;
  std::unique_ptr<render::Renderer> renderer_;
  std::unique_ptr<ViewTarget> view_;
  std::string iniPath_;
  bool imguiReady_ = false, platformReady_ = false, rendererReady_ = false;
  Image frameImage_;
  bool frameImageValid_ = false;
};

// `modemorph` / `modemorph gui`: runs the app (interactive or headless) and returns the exit code.
int runGui(const GuiOptions& options);

}  // namespace mm::app
