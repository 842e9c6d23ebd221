// Command-line values shared by the screenshot commands (`render` of a clip or of a model blend, `report`):
// image size, camera, frame range and numbered output names. Errors are usage errors naming the option.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/base/error.h"

namespace mm::app {

struct FrameRange {
  int first = 0, last = 0, step = 1;  // inclusive
  bool many() const { return last > first; }
};

// "1280x720" -> width, height in [16, 8192].
Status parseImageSize(const std::string& text, int& width, int& height);
// "yaw,pitch[,distance]" (degrees, metres); empty text gives an empty vector.
Status parseCameraSpec(const std::string& text, std::vector<double>& camera);
// `--frames first:last[:step]` when given, else the single `frame`. Checks only the syntax and step >= 1.
Status parseFrameRange(const std::string& frames, int frame, FrameRange& range);
// Checks the range against a clip of `frameCount` frames (bad input naming the clip's length).
Status checkFrameRange(const FrameRange& range, int frameCount);

// "shot.png" -> "shot_0001.png" when `many`; a pattern with %d/%04d is filled in as given.
std::filesystem::path numberedPath(const std::string& output, int index, bool many);

}  // namespace mm::app
