// Everything the interactive app shows and edits, in one explicit struct passed to each panel function
// (panels.h) and to the loop (gui_app.h). No globals: tests and the benchmark drive an AppState directly.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "app/gui/com_plot.h"
#include "app/gui/dtw_view.h"
#include "app/gui/input_events.h"
#include "app/gui/model_job.h"
#include "app/gui/playback.h"
#include "app/gui/weights.h"
#include "core/morph/morph_model.h"
#include "core/motion/kinematics.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"
#include "core/plot/image.h"
#include "render/clip_scene.h"
#include "render/scene.h"

namespace mm::app {

struct Message {
  bool error = false;
  std::string text;
};

// A clip loaded by dropping files on the window (shown beside the model's figures).
struct LoadedClip {
  std::string name;
  Skeleton skeleton;
  Motion motion;
  bool visible = true;
};

// The model being shown, its synthesis weights and truncation.
struct ModelView {
  std::unique_ptr<BuiltModel> built;     // null until a build finished
  std::vector<Eigen::VectorXd> weights;  // one per natural mode
  std::vector<WeightMode> weightModes;   // one per natural mode
  std::vector<int> ranks;                // one per mode (technical first)
  bool weightsChanged = true;            // synthesise on the next frame
  bool ranksChanged = false;             // setRanks on the next frame
  bool errorsStale = true;               // recompute errors() (after a rank slider is released)
  Motion synthesized;                    // on model->skeleton()
  bool synthesizedOk = false;
  ModelErrors errors;
  size_t storedNumbers = 0;
  long synthesisCount = 0;     // how often synthesize() ran (tests, benchmark)
  std::vector<char> showCell;  // overlay toggle per cell
  bool showSynthesized = true;
  bool showBlended = true;          // originals with a non-zero weight product
  int selectedCell = 0;             // plots, reconstruction error
  render::Trail trail;              // root path of the synthesized motion
  render::FlightTrack flight;       // flight frames of the synthesized motion (when markFlight)
  long flightFor = -1;              // the synthesisCount `flight` was computed for
  std::vector<float> frameErrorCm;  // per-frame reconstruction error of selectedCell
  int frameErrorCell = -1;          // which cell frameErrorCm belongs to

  MorphModel* model() { return built ? &built->model : nullptr; }
  const MorphModel* model() const { return built ? &built->model : nullptr; }
};

struct ViewOptions {
  render::Camera camera;
  bool follow = false;
  bool sideBySide = false;  // originals beside the synthetic figure instead of overlaid
  float spacing = 0.8f;     // metres between figures side by side
  bool onionSkin = false;
  bool trails = true;       // root trail of the synthetic figure
  bool markFlight = false;  // violet ring under the synthetic figure's CoM on its flight frames (scene_view.cpp)
  bool framed = false;      // camera framed on the data once
  int viewportX = 0, viewportY = 0, viewportW = 1, viewportH = 1;  // 3D view, GL pixels (origin bottom left)
  float viewLeft = 0, viewTop = 0, viewWidth = 0, viewHeight = 0;  // the same in window coordinates (top left)
};

// What the renderer was given in the last frame: which figure, and its pose (tests compare these with FK).
struct DrawnFigure {
  int cell = -1;  // -1: the synthesized motion; -2 - i: dropped clip i; else a model cell
  int frame = 0;
  Pose pose;
};

struct ExportState {
  std::string path = "synthesized.amc";
  std::string manifestPath;
  std::string screenshotPath = "modemorph.png";
  bool screenshotRequested = false;
};

struct AppState {
  std::string title = "modemorph";
  std::string datasetName;
  std::filesystem::path manifestPath;  // "" for the built-in set
  ModelJob job;
  DtwJob dtwJob;             // the DTW inspector's worker (dtw_view.h)
  long modelGeneration = 0;  // counts installed models; background results of older ones are dropped
  long dtwGeneration = 0;    // the model generation the running DTW job was started for
  ModelView view;
  ViewOptions options;
  Playback playback;
  DtwView dtw;
  PlotsView plots;
  ExportState exporting;
  std::vector<LoadedClip> clips;
  std::vector<Message> messages;
  std::vector<std::string> pendingScripts;       // --set values applied when the model arrives
  InputQueue input;                              // window or scripted events of this frame (gui_input.h)
  std::vector<std::filesystem::path> dropQueue;  // files dropped (processInput), loaded by handleDrops
  render::Scene scene;                           // rebuilt each frame, storage reused
  std::vector<DrawnFigure> drawn;
  enum class Tab { kMorph, kTruncation, kDtw, kPlots, kFiles };
  Tab activeTab = Tab::kMorph;
  std::optional<Tab> requestedTab;  // selects a tab on the next frame (tests, scripts)
  int panelWidth = 430;
  int timelineHeight = 64;

  void info(std::string text) { messages.push_back({false, std::move(text)}); }
  void error(std::string text) { messages.push_back({true, std::move(text)}); }
};

}  // namespace mm::app
