// Screenshots of a model blend like the paper's Figures 7-9: the synthesized skeleton (yellow) with the
// originals it blends (red, orange, ...: the cells whose weight product is not zero, largest weight first),
// offscreen through render/offscreen.h. Used by `modemorph render MODEL --weights ...` and by the report.
//
// Layout: the synthesized figure at the origin; the originals, in label order (first mode most significant:
// with two actors, one actor's clips on each side), first half on its left
// and second half on its right, `spacing` metres apart along X (0 overlays them all). The camera is a
// front view of the synthesized figure (three-quarter when overlaid), framed on every figure over the range.
#pragma once

#include <Eigen/Core>
#include <filesystem>
#include <string>
#include <vector>

#include "app/shared/render_args.h"
#include "core/base/file_io.h"
#include "core/morph/morph_model.h"
#include "core/motion/kinematics.h"
#include "render/scene.h"

namespace mm::app {

struct BlendSceneOptions {
  bool withOriginals = false;
  int maxOriginals = 5;
  float spacing = 1.0f;
  bool rootTrails = false;  // the path of every figure's root over the whole clip, in its colour
};

// One figure of the shot: cell -1 is the synthesized motion.
struct BlendFigure {
  int cell = -1;
  glm::vec3 colour{0.0f};
  glm::vec3 offset{0.0f};
};

// The figures of a blend (the synthesized one first). Originals need a model with its aligned clips.
std::vector<BlendFigure> blendLayout(const MorphModel& model, const std::vector<Eigen::VectorXd>& weights,
                                     const BlendSceneOptions& options);

// Appends the figures at `frame`; `drawn` (optional) receives each figure's pose, in layout order.
void addBlendFrame(render::Scene& scene, const MorphModel& model, const Motion& synthesized,
                   const std::vector<BlendFigure>& layout, int frame, std::vector<Pose>* drawn = nullptr);

// The root paths of the figures over the whole clip (with their offsets), as trails in their colours.
void addBlendTrails(render::Scene& scene, const MorphModel& model, const Motion& synthesized,
                    const std::vector<BlendFigure>& layout);

struct BlendShotOptions {
  int width = 1280, height = 720, samples = 4;
  std::vector<double> camera;  // yaw,pitch[,distance]; empty: three-quarter front view, framed
  BlendSceneOptions scene;
};

struct BlendShotResult {
  int exitCode = 0;  // exit_codes.h
  std::string message;
  std::vector<std::filesystem::path> files;
  bool ok() const { return exitCode == 0; }
};

// Synthesises the blend and writes one PNG per frame of `range` (numberedPath(output, ...)), each atomically.
BlendShotResult renderBlendShots(const MorphModel& model, const std::vector<Eigen::VectorXd>& weights,
                                 const FrameRange& range, const std::string& output, const BlendShotOptions& options,
                                 const WriteOptions& write);

}  // namespace mm::app
