#include "app/shared/render_args.h"

#include <cstdio>
#include <sstream>

namespace mm::app {
namespace {

bool parseNumbers(const std::string& text, char sep, std::vector<double>& out) {
  std::stringstream ss(text);
  std::string part;
  out.clear();
  while (std::getline(ss, part, sep)) {
    try {
      size_t used = 0;
      out.push_back(std::stod(part, &used));
      if (used != part.size()) return false;
    } catch (...) {
      return false;
    }
  }
  return !out.empty();
}

}  // namespace

Status parseImageSize(const std::string& text, int& width, int& height) {
  std::vector<double> size;
  if (!parseNumbers(text, 'x', size) || size.size() != 2 || size[0] < 16 || size[1] < 16 || size[0] > 8192 ||
      size[1] > 8192)
    return makeError("--size must be WIDTHxHEIGHT between 16 and 8192, got '" + text + "'");
  width = static_cast<int>(size[0]);
  height = static_cast<int>(size[1]);
  return okStatus();
}

Status parseCameraSpec(const std::string& text, std::vector<double>& camera) {
  camera.clear();
  if (text.empty()) return okStatus();
  if (!parseNumbers(text, ',', camera) || camera.size() < 2 || camera.size() > 3)
    return makeError("--camera must be yaw,pitch[,distance] (degrees, metres), got '" + text + "'");
  return okStatus();
}

Status parseFrameRange(const std::string& frames, int frame, FrameRange& range) {
  range = FrameRange{frame, frame, 1};
  if (frames.empty()) return okStatus();
  std::vector<double> r;
  if (!parseNumbers(frames, ':', r) || r.size() < 2 || r.size() > 3 || (r.size() == 3 && r[2] < 1))
    return makeError("--frames must be first:last[:step], got '" + frames + "'");
  range.first = static_cast<int>(r[0]);
  range.last = static_cast<int>(r[1]);
  range.step = r.size() == 3 ? static_cast<int>(r[2]) : 1;
  return okStatus();
}

Status checkFrameRange(const FrameRange& range, int frameCount) {
  if (range.first < 0 || range.last < range.first || range.last >= frameCount) {
    std::string m = "frames " + std::to_string(range.first);
    m += "..";
    m += std::to_string(range.last);
    m += " are outside the clip (";
    m += std::to_string(frameCount);
    m += " frames, 0-based)";
    return makeError(m);
  }
  return okStatus();
}

std::filesystem::path numberedPath(const std::string& output, int index, bool many) {
  if (output.find('%') != std::string::npos) {
    char buf[4096];
    std::snprintf(buf, sizeof buf, output.c_str(), index);
    return buf;
  }
  if (!many) return output;
  std::filesystem::path p(output);
  char suffix[32];
  std::snprintf(suffix, sizeof suffix, "_%04d", index);
  return p.parent_path() / (p.stem().string() + suffix + p.extension().string());
}

}  // namespace mm::app
