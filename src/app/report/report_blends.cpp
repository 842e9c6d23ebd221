// Report section on synthesis: the paper's Figures 7-9 as rendered screenshots (the synthesized skeleton yellow,
// the originals it blends red, orange, ...: app/shared/blend_scene.h, the same code as `modemorph render MODEL`), and
// the measured check that a halfway blend of a high grab and a deposit on the floor reaches in between.
#include <algorithm>
#include <cmath>
#include <map>
#include <sstream>

#include "app/report/report_sections.h"
#include "app/shared/blend_cells.h"
#include "app/shared/blend_scene.h"
#include "app/shared/weights_spec.h"
#include "core/motion/kinematics.h"

namespace mm::app {
namespace {

struct BlendFigureSpec {
  const char* file;  // PNG name
  const char* caption;
  const char* manifest;  // full run
  const char* weights;
  float spacing;
  bool rootTrails;
  const char* camera;        // yaw,pitch or "" (front view)
  const char* quickWeights;  // on the tiny test set
};

constexpr const char* kQuickManifest = "tests/data/app-tiny-reach.toml";

constexpr BlendFigureSpec kFigures[] = {
    {"fig7_blend_walk_styles.png",
     "Figure 7: halfway between the styles start-walk-stop (red) and walk-left (orange) of CMU subject 131, "
     "take 1 (quaternion model), seen from above; the synthesized walk (yellow) overlaid on both, each root's path "
     "drawn over the whole clip",
     "assets/datasets/cmu-131-walks-quat.toml", "style=mj_start_walk_stop:0.5,mj_start_walk_left:0.5;repetition=1",
     0.0f, true, "0,50", "style=grabHighR:0.5,depositFloorR:0.5;actor=bd"},
    {"fig8_blend_reach_styles.png",
     "Figure 8: halfway between grabbing high (red) and depositing on the floor (orange), actor bd, take 1 "
     "(quaternion model); the synthesized reach (yellow) in the middle",
     "assets/datasets/hdm05-reach-quat.toml", "style=grabHighR:0.5,depositFloorR:0.5;actor=bd;repetition=1", 0.9f,
     false, "", "style=grabHighR:0.5,depositFloorR:0.5;actor=bd"},
    {"fig9_blend_actors_styles.png",
     "Figure 9: two modes at once, halfway between actors bd and bk and between the two styles: the four "
     "originals (first actor on the left, second on the right) and the synthesized motion (yellow) in the middle",
     "assets/datasets/hdm05-reach-quat.toml", "actor=bd:0.5,bk:0.5;style=grabHighR:0.5,depositFloorR:0.5;repetition=1",
     0.8f, false, "", "actor=bd:0.5,bk:0.5;style=grabHighR:0.5,depositFloorR:0.5"},
};

Result<std::vector<Eigen::VectorXd>> weightsOf(const MorphModel& m, const std::string& spec) {
  std::map<std::string, std::string> byMode;
  if (Status s = splitWeightAssignments({spec}, byMode); !s) return s.error();
  return modeWeights(m.manifest().modes, byMode);
}

// The frame where the blended originals are furthest apart (mean joint distance summed over pairs), within the
// middle 80 % of the clip: where a screenshot shows the blend best.
int telling(const MorphModel& m, const std::vector<int>& cells) {
  const int frames = m.frameCount();
  int best = frames / 2;
  double bestSpread = -1.0;
  std::vector<Pose> poses(cells.size());
  for (int f = frames / 10; f < frames - frames / 10; ++f) {
    for (size_t c = 0; c < cells.size(); ++c)
      computePose(m.cellSkeleton(cells[c]), m.alignedClip(cells[c]).values.row(f).data(), poses[c]);
    double spread = 0.0;
    for (size_t a = 0; a < cells.size(); ++a)
      for (size_t b = a + 1; b < cells.size(); ++b)
        for (size_t j = 0; j < poses[a].origin.size() && j < poses[b].origin.size(); ++j)
          spread += (poses[a].origin[j] - poses[b].origin[j]).norm();
    if (spread > bestSpread) {
      bestSpread = spread;
      best = f;
    }
  }
  return best;
}

// Lowest and highest height (m) of a joint over a synthesized clip.
std::pair<double, double> heightRange(const MorphModel& m, const std::vector<Eigen::VectorXd>& w, int joint) {
  auto clip = m.synthesize(w);
  double lo = 1e9, hi = -1e9;
  if (!clip) return {lo, hi};
  Pose p;
  for (int f = 0; f < clip->frameCount(); ++f) {
    computePose(m.skeleton(), clip->values.row(f).data(), p);
    lo = std::min(lo, p.origin[static_cast<size_t>(joint)].y());
    hi = std::max(hi, p.origin[static_cast<size_t>(joint)].y());
  }
  return {lo, hi};
}

std::string quoted(const std::string& s) { return "\"" + s + "\""; }

Result<SectionOutput> runBlends(ReportContext& ctx) {
  SectionOutput out;
  std::ostringstream md;
  md << "Screenshots rendered offscreen (OSMesa) at the frame where the blended originals differ most: the "
        "synthesized skeleton yellow, the originals it blends red and orange (then blue, green), as in the "
        "paper.\n";
  const std::string size = ctx.quick() ? "320x180" : "400x225";
  for (const BlendFigureSpec& spec : kFigures) {
    const std::string manifest = ctx.quick() ? kQuickManifest : spec.manifest;
    const std::string weightsText = ctx.quick() ? spec.quickWeights : spec.weights;
    auto model = ctx.model(manifest);
    if (!model) return model.error();
    const MorphModel& m = **model;
    auto w = weightsOf(m, weightsText);
    if (!w) return w.error();
    BlendShotOptions o;
    if (Status s = parseImageSize(size, o.width, o.height); !s) return s.error();
    o.samples = ctx.quick() ? 0 : 4;
    o.scene.withOriginals = true;
    o.scene.spacing = spec.spacing;
    o.scene.rootTrails = spec.rootTrails;
    if (Status s = parseCameraSpec(spec.camera, o.camera); !s) return s.error();
    const int frame = telling(m, blendedCells(m, *w));
    const FrameRange range{frame, frame, 1};
    const BlendShotResult r = renderBlendShots(m, *w, range, (ctx.settings().outDir / spec.file).string(), o, {});
    ctx.recordWrite(spec.file, !r.ok() && r.exitCode == 4, out);
    if (!r.ok()) return makeError(std::string(spec.file) + ": " + r.message);
    std::string caption = spec.caption;
    if (ctx.quick()) caption = "Quick run, on the tiny test set instead of the figure's data. " + caption;
    md << "\n"
       << ctx.image(spec.file, caption) << "\n\n*" << caption << " (frame " << frame << " of " << m.frameCount()
       << ", weights `" << weightsText << "`).*\n";
    out.commands.push_back(ctx.cli() + " render " + manifest + " --weights " + quoted(weightsText) + " --frame " +
                           std::to_string(frame) + " --size " + size + " --samples " + std::to_string(o.samples) +
                           " --with-originals --spacing " + fixedNumber(spec.spacing, 1) +
                           (spec.rootTrails ? " --root-trails" : "") +
                           (*spec.camera ? std::string(" --camera ") + spec.camera : std::string()) + " -o " +
                           ctx.outArg() + "/" + spec.file);
    if (std::find(out.data.begin(), out.data.end(), manifest) == out.data.end()) out.data.push_back(manifest);
  }

  // The measured check of Figure 8: the right hand's height range, each style alone and halfway.
  const std::string manifest = ctx.quick() ? kQuickManifest : kFigures[1].manifest;
  auto model = ctx.model(manifest);
  if (!model) return model.error();
  const MorphModel& m = **model;
  const int hand = m.skeleton().findJoint("rhand");
  if (hand < 0) return makeError("the skeleton of " + manifest + " has no joint 'rhand'");
  const std::string rest = ctx.quick() ? ";actor=bd" : ";actor=bd;repetition=1";
  md << "\n**Where the blended hand reaches** (right hand height over the whole synthesized clip, metres; " << manifest
     << ", actor bd" << (ctx.quick() ? "" : ", take 1") << "):\n\n"
     << "| weights (style) | lowest | highest |\n|---|---:|---:|\n";
  const std::pair<const char*, const char*> rows[] = {{"grabHighR 1", "style=grabHighR"},
                                                      {"depositFloorR 1", "style=depositFloorR"},
                                                      {"halfway 0.5 / 0.5", "style=grabHighR:0.5,depositFloorR:0.5"}};
  for (const auto& [label, spec] : rows) {
    auto w = weightsOf(m, spec + rest);
    if (!w) return w.error();
    const auto [lo, hi] = heightRange(m, *w, hand);
    md << "| " << label << " | " << fixedNumber(lo, 3) << " | " << fixedNumber(hi, 3) << " |\n";
  }
  md << "\nThe halfway blend neither rises to the high shelf nor goes down to the floor: it reaches in the middle, "
        "as the paper's blend of low and high grabs did. The core test "
        "`MorphModelTest.HalfwayBlendReachesBetweenTheStyles` checks this; the app test `BlendScene*` checks that "
        "the drawn yellow skeleton is the synthesis.\n";
  out.markdown = md.str();
  return out;
}

}  // namespace

ReportSection blendsSection() {
  return {"blends", "Synthesis by blending (the paper's Figures 7-9)",
          "fig7..9_blend_*.png (rendered offscreen) and the reach of a halfway blend", runBlends};
}

}  // namespace mm::app
