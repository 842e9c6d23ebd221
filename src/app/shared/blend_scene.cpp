#include "app/shared/blend_scene.h"

#include <algorithm>

#include "app/shared/blend_cells.h"
#include "app/shared/exit_codes.h"
#include "render/clip_scene.h"
#include "render/offscreen.h"
#include "render/png.h"
#include "render/scene_builder.h"

namespace mm::app {

std::vector<BlendFigure> blendLayout(const MorphModel& model, const std::vector<Eigen::VectorXd>& weights,
                                     const BlendSceneOptions& options) {
  std::vector<BlendFigure> out;
  out.push_back({-1, render::kYellow, glm::vec3(0.0f)});
  if (!options.withOriginals || !model.hasClips()) return out;
  std::vector<int> cells = blendedCells(model, weights);  // largest weight first: that decides the colour
  if (static_cast<int>(cells.size()) > options.maxOriginals) cells.resize(static_cast<size_t>(options.maxOriginals));
  std::vector<BlendFigure> originals;
  for (size_t k = 0; k < cells.size(); ++k) originals.push_back({cells[k], originalColour(static_cast<int>(k)), {}});
  // Left to right in label order, the first natural mode most significant (Figure 9: one actor on each side).
  const Manifest& man = model.manifest();
  auto labelsOf = [&man](int cell) {
    for (const ManifestCell& mc : man.cells)
      if (man.linearIndex(mc.at) == cell) return mc.at;
    return std::vector<int>{};
  };
  std::stable_sort(originals.begin(), originals.end(),
                   [&](const BlendFigure& a, const BlendFigure& b) { return labelsOf(a.cell) < labelsOf(b.cell); });
  const int n = static_cast<int>(originals.size());
  const int left = (n + 1) / 2;
  for (int k = 0; k < n; ++k) {
    const float slot = k < left ? static_cast<float>(k - left) : static_cast<float>(k - left + 1);
    originals[static_cast<size_t>(k)].offset = glm::vec3(slot * options.spacing, 0.0f, 0.0f);
    out.push_back(originals[static_cast<size_t>(k)]);
  }
  return out;
}

void addBlendFrame(render::Scene& scene, const MorphModel& model, const Motion& synthesized,
                   const std::vector<BlendFigure>& layout, int frame, std::vector<Pose>* drawn) {
  if (drawn) drawn->clear();
  for (const BlendFigure& b : layout) {
    const Skeleton& skeleton = b.cell < 0 ? model.skeleton() : model.cellSkeleton(b.cell);
    const Motion& motion = b.cell < 0 ? synthesized : model.alignedClip(b.cell);
    const int f = std::clamp(frame, 0, std::max(0, motion.frameCount() - 1));
    Pose pose = computePose(skeleton, motion.values.row(f).data());
    render::Figure fig;
    fig.colour = b.colour;
    fig.offset = b.offset;
    render::sizeFigure(fig, 1.75);
    render::figureFromPose(skeleton, pose, fig);
    scene.figures.push_back(std::move(fig));
    if (drawn) drawn->push_back(std::move(pose));
  }
}

void addBlendTrails(render::Scene& scene, const MorphModel& model, const Motion& synthesized,
                    const std::vector<BlendFigure>& layout) {
  for (const BlendFigure& b : layout) {
    const Skeleton& skeleton = b.cell < 0 ? model.skeleton() : model.cellSkeleton(b.cell);
    const Motion& motion = b.cell < 0 ? synthesized : model.alignedClip(b.cell);
    if (motion.frameCount() == 0) continue;
    render::Trail t = render::jointTrail(skeleton, motion, 0, 0, motion.frameCount() - 1, 1, b.colour);
    for (glm::vec3& p : t.points) p += b.offset;
    t.radius = 0.012f;
    scene.trails.push_back(std::move(t));
  }
}

BlendShotResult renderBlendShots(const MorphModel& model, const std::vector<Eigen::VectorXd>& weights,
                                 const FrameRange& range, const std::string& output, const BlendShotOptions& options,
                                 const WriteOptions& write) {
  BlendShotResult r;
  auto failWith = [&r](int code, std::string message) {
    r.exitCode = code;
    r.message = std::move(message);
    return r;
  };
  if (options.scene.withOriginals && !model.hasClips())
    return failWith(kExitBadInput,
                    "a model file keeps no original clips: give the manifest (.toml) for --with-originals");
  if (Status s = checkFrameRange(range, model.frameCount()); !s) return failWith(kExitBadInput, s.error().what());
  Result<Motion> synthesized = model.synthesize(weights);
  if (!synthesized) return failWith(kExitBadInput, synthesized.error().what());
  const std::vector<BlendFigure> layout = blendLayout(model, weights, options.scene);

  auto offscreen = render::Offscreen::create(options.width, options.height, options.samples);
  if (!offscreen) return failWith(kExitInternal, "cannot render offscreen: " + offscreen.error().what());
  render::Offscreen& out = **offscreen;

  // Framing: every figure at frames sampled over the range, from a three-quarter front view.
  render::Scene scene;
  // Side by side: nearly frontal, so the row of figures does not overlap; overlaid: a three-quarter view.
  const float turn = options.scene.spacing > 0.0f && layout.size() > 1 ? 12.0f : 35.0f;
  scene.camera.yawDegrees = render::frontYawDegrees(model.skeleton(), *synthesized, range.first) + turn;
  if (!options.camera.empty()) {
    scene.camera.yawDegrees = static_cast<float>(options.camera[0]);
    scene.camera.pitchDegrees = static_cast<float>(options.camera[1]);
  }
  if (options.scene.rootTrails) addBlendTrails(scene, model, *synthesized, layout);
  const int probeStep = std::max(1, (range.last - range.first) / 12);
  for (int f = range.first; f <= range.last; f += probeStep) addBlendFrame(scene, model, *synthesized, layout, f);
  addBlendFrame(scene, model, *synthesized, layout, range.last);
  render::frameScene(scene, out.aspect());
  if (options.camera.size() == 3) scene.camera.distance = static_cast<float>(options.camera[2]);

  int index = 1;
  for (int f = range.first; f <= range.last; f += range.step, ++index) {
    scene.figures.clear();
    addBlendFrame(scene, model, *synthesized, layout, f);
    if (auto s = out.render(scene); !s) return failWith(kExitInternal, s.error().what());
    const std::filesystem::path path = numberedPath(output, index, range.many());
    if (auto s = render::writePng(path, out.image(), write); !s) return failWith(kExitWriteFailed, s.error().what());
    r.files.push_back(path);
  }
  return r;
}

}  // namespace mm::app
