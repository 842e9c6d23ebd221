// State of the DTW inspector (paper Figure 2, interactive): two clips of the data set, the feature set and
// window, the cost matrix picture with the warping path, and a position along the path that both clips follow.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "core/error.h"
#include "core/image.h"
#include "core/motion.h"
#include "core/skeleton.h"

namespace mm::app {

struct DtwClip {
  int cell = -1;  // manifest cell the clip was loaded from
  Skeleton skeleton;
  Motion motion;  // the original (unaligned) clip at the manifest rate
};

struct DtwView {
  int cellA = 0, cellB = 1;
  std::string features = "com_acc,feet_acc:2,hands_acc";
  int window = 4;
  bool multiscale = false;    // IMDTW instead of exact DTW
  bool requested = false;     // compute on the next frame
  bool computed = false;
  std::string error;
  DtwClip a, b;
  std::vector<std::array<int, 2>> path;  // (frame of A, frame of B)
  double cost = 0.0;
  double seconds = 0.0;
  Image image;                // rows: frames of A, columns: frames of B
  unsigned texture = 0;       // GL texture of `image` (made by the panel)
  bool textureStale = false;
  double pathPosition = 0.0;  // index into path (fractional while playing)
  bool playing = false;
  bool showInScene = true;    // draw both clips, in sync along the path, in the 3D view
};

}  // namespace mm::app

namespace mm {
struct Manifest;
class FeatureExtractor;
}  // namespace mm

namespace mm::app {

// The feature extractor of the inspector: the core's kinematic features plus the physics ones (com_*).
FeatureExtractor inspectorFeatures();

// Loads the two cells' original clips when they changed, extracts the features, runs exact DTW or IMDTW and
// draws the cost picture with the path. Errors are returned (and kept in view.error by the caller).
Status computeDtw(DtwView& view, const Manifest& manifest, int imageSize = 400);

}  // namespace mm::app
