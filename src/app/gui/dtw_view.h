// The DTW inspector (paper Figure 2, interactive): two clips of the data set, the feature set and window, the
// cost matrix picture with the warping path, and a position along the path that both clips follow.
//
// Data flow: the panel edits the settings in DtwView and sets `requested`; pollDtwJob (model_view.h, each frame
// on the UI thread) turns a request into a DtwRequest (values only: a copy of the manifest, the settings, the
// clips already loaded) and starts computeDtw on AppState::dtwJob's worker thread. The finished DtwOutcome is
// installed into DtwView on the UI thread; the loaded clips are shared read-only (shared_ptr<const DtwClip>)
// between the view and later requests, so a new feature set does not reload them. Errors go to view.error and the
// message area.
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "app/gui/background_job.h"
#include "core/base/error.h"
#include "core/base/progress.h"
#include "core/dataset/manifest.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"
#include "core/plot/image.h"

namespace mm {
class FeatureExtractor;
}  // namespace mm

namespace mm::app {

struct DtwClip {
  int cell = -1;  // manifest cell the clip was loaded from
  Skeleton skeleton;
  Motion motion;  // the original (unaligned) clip at the manifest rate
};

// Everything one computation needs, by value (the worker shares nothing mutable with the UI).
struct DtwRequest {
  Manifest manifest;
  int cellA = 0, cellB = 1;
  std::string features;
  int window = 4;
  bool multiscale = false;
  int imageSize = 400;
  std::shared_ptr<const DtwClip> loadedA, loadedB;  // reused when their cell matches
  long generation = 0;                              // the model the request was made for
};

struct DtwOutcome {
  std::shared_ptr<const DtwClip> a, b;
  std::vector<std::array<int, 2>> path;  // (frame of A, frame of B)
  double cost = 0.0;
  double seconds = 0.0;
  Image image;  // rows: frames of A, columns: frames of B
  long generation = 0;
};

using DtwJob = BackgroundJob<DtwOutcome>;

struct DtwView {
  int cellA = 0, cellB = 1;
  std::string features = "com_acc,feet_acc:2,hands_acc";
  int window = 4;
  bool multiscale = false;  // IMDTW instead of exact DTW
  bool requested = false;   // compute as soon as the worker is free
  bool pending = false;     // a computation was started and its result not yet taken
  bool computed = false;
  std::string error;
  std::shared_ptr<const DtwClip> a, b;  // null until computed
  std::vector<std::array<int, 2>> path;
  double cost = 0.0;
  double seconds = 0.0;
  Image image;
  unsigned texture = 0;  // GL texture of `image` (made by the panel, kept across models)
  bool textureStale = false;
  double pathPosition = 0.0;  // index into path (fractional while playing)
  bool playing = false;
  bool showInScene = true;  // draw both clips, in sync along the path, in the 3D view
};

// The feature extractor of the inspector: the core's kinematic features plus the physics ones (com_*).
FeatureExtractor inspectorFeatures();

// Loads the two cells' original clips (unless the request carries them), extracts the features, runs exact DTW
// or IMDTW and draws the cost picture with the path. Runs on any thread; polls `cancel` between stages.
Result<DtwOutcome> computeDtw(const DtwRequest& request, const ProgressFn& progress, const CancelToken& cancel);

// The request for the view's current settings.
DtwRequest makeDtwRequest(const DtwView& view, const Manifest& manifest, long generation);
// Puts a finished computation into the view (UI thread).
void installDtw(DtwView& view, DtwOutcome outcome);

}  // namespace mm::app
