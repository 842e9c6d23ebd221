// `modemorph render`: PNG screenshots of a clip, or of a model blend (synthesized skeleton and the originals it
// blends, the paper's Figures 7-9), offscreen (OSMesa), no display needed.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/shared/blend_scene.h"
#include "app/shared/exit_codes.h"
#include "app/shared/model_open.h"
#include "app/shared/render_args.h"
#include "app/shared/weights_spec.h"
#include "core/io/clip_io.h"
#include "render/clip_scene.h"
#include "render/offscreen.h"
#include "render/png.h"

namespace mm::app {
namespace {

struct RenderArgs {
  std::vector<std::string> inputs;  // SKELETON.asf MOTION.amc, or MOTION.amc alone (ASF found beside it)
  int frame = 0;
  std::string frames;  // a:b[:step], inclusive
  std::string output = "shot.png";
  std::string size = "1280x720";
  std::string camera;  // yaw,pitch[,distance] in degrees and metres
  bool follow = false;
  int onion = 0;
  int onionStep = 12;
  std::vector<std::string> trails;
  bool contacts = false;
  std::vector<std::string> marks;  // flight, contacts
  int samples = 4;
  bool force = false;
  // A model (.mmm or .toml) instead of a clip:
  std::vector<std::string> weights;  // mode=spec[;mode=spec] (weights_spec.h), repeatable
  bool withOriginals = false;
  bool rootTrails = false;
  float spacing = 1.0f;
  std::string dataRoot;
};

int failRender(int code, const std::string& message) {
  std::fprintf(stderr, "modemorph render: %s\n", message.c_str());
  return code;
}

int runModelRender(const RenderArgs& a, int width, int height, const std::vector<double>& cam) {
  if (a.inputs.size() != 1) return failRender(kExitUsage, "give one model (.mmm or .toml), not a clip pair");
  if (a.onion != 0 || !a.trails.empty() || a.contacts || a.follow)
    return failRender(kExitUsage, "--onion, --trail, --contacts and --follow are for clips, not for a model blend");
  std::map<std::string, std::string> specs;
  if (Status s = splitWeightAssignments(a.weights, specs); !s) return failRender(kExitUsage, s.error().what());
  FrameRange range;
  if (Status s = parseFrameRange(a.frames, a.frame, range); !s) return failRender(kExitUsage, s.error().what());
  auto model = openModel(a.inputs[0], a.dataRoot, false);
  if (!model) return failRender(kExitBadInput, model.error().what());
  auto weights = modeWeights(model->manifest().modes, specs);
  if (!weights) return failRender(kExitBadInput, weights.error().what());
  BlendShotOptions o;
  o.width = width;
  o.height = height;
  o.samples = a.samples;
  o.camera = cam;
  o.scene.withOriginals = a.withOriginals;
  o.scene.spacing = a.spacing;
  o.scene.rootTrails = a.rootTrails;
  WriteOptions w;
  w.force = a.force;
  w.inputs = {a.inputs[0]};
  const BlendShotResult r = renderBlendShots(*model, *weights, range, a.output, o, w);
  if (!r.ok()) return failRender(r.exitCode, r.message);
  const size_t originals = blendLayout(*model, *weights, o.scene).size() - 1;
  for (const auto& path : r.files) std::printf("wrote %s\n", path.string().c_str());
  std::printf("%zu image(s), %dx%d: synthesized (yellow)%s\n", r.files.size(), width, height,
              originals ? (" and " + std::to_string(originals) + " original(s)").c_str() : "");
  return kExitOk;
}

// A clip's render: the steps and what they share. Each step returns kExitOk or the exit code of its failure
// (its message printed). `options` points into `flight` and `comPath`, so the run is built in place.
struct ClipRenderRun {
  ClipRenderRun(const RenderArgs& args, int w, int h, const std::vector<double>& c)
      : a(args), width(w), height(h), cam(c) {}
  ClipRenderRun(const ClipRenderRun&) = delete;
  ClipRenderRun& operator=(const ClipRenderRun&) = delete;

  const RenderArgs& a;
  const int width, height;
  const std::vector<double>& cam;
  std::filesystem::path first;
  std::optional<std::filesystem::path> second;
  Clip clip;
  FrameRange range;
  render::ClipSceneOptions options;
  std::optional<render::FlightTrack> flight;
  std::optional<render::FlightTrack> comPath;

  int loadClip() {
    first = a.inputs[0];
    if (a.inputs.size() == 2) second = a.inputs[1];
    auto loaded = loadAnyClip(first, second);
    if (!loaded) return failRender(kExitBadInput, loaded.error().what());
    clip = std::move(*loaded);
    if (clip.motion.frameCount() == 0) return failRender(kExitBadInput, "the clip has no frames (give the AMC too)");
    return kExitOk;
  }

  int readFrameRange() {
    if (Status s = parseFrameRange(a.frames, a.frame, range); !s) return failRender(kExitUsage, s.error().what());
    if (Status s = checkFrameRange(range, clip.motion.frameCount()); !s)
      return failRender(kExitBadInput, s.error().what());
    return kExitOk;
  }

  // Onion skin, foot contacts and (--mark flight) the flight phases, counted on stdout.
  int addMarks() {
    options.onion = a.onion;
    options.onionStep = a.onionStep;
    options.contacts = a.contacts;
    for (const std::string& mark : a.marks) {
      if (mark == "contacts") {
        options.contacts = true;
      } else if (mark == "flight") {
        auto track = render::flightTrack(clip.skeleton, clip.motion);
        if (!track) return failRender(kExitBadInput, "--mark flight: " + track.error().what());
        flight = std::move(*track);
        options.flight = &*flight;
        std::printf("flight: %d phase(s), %d frame(s)\n", flight->phases,
                    static_cast<int>(std::count(flight->flags.begin(), flight->flags.end(), 1)));
      } else {
        return failRender(kExitUsage, "--mark takes flight and/or contacts, got '" + mark + "'");
      }
    }
    return kExitOk;
  }

  int addTrails() {
    for (const std::string& name : a.trails) {
      if (name == "com") {  // the centre of mass (de Leva body model), not a joint
        auto track = render::flightTrack(clip.skeleton, clip.motion);
        if (!track) return failRender(kExitBadInput, "--trail com: " + track.error().what());
        comPath = std::move(*track);
        options.comTrail = &*comPath;
        continue;
      }
      const int j = clip.skeleton.findJoint(name);
      if (j < 0) return failRender(kExitBadInput, "--trail: no joint named '" + name + "' in " + clip.skeleton.name);
      options.trailJoints.push_back(j);
    }
    return kExitOk;
  }

  // The first frame's scene and its camera: a three-quarter front view unless --camera gives the angles.
  render::Scene firstScene(float aspect) const {
    const Skeleton& skeleton = clip.skeleton;
    const Motion& motion = clip.motion;
    const int f0 = range.first, f1 = range.last;
    render::Scene scene;
    scene.camera.yawDegrees = render::frontYawDegrees(skeleton, motion, f0) + 35.0f;  // a three-quarter front view
    if (!cam.empty()) {
      scene.camera.yawDegrees = static_cast<float>(cam[0]);
      scene.camera.pitchDegrees = static_cast<float>(cam[1]);
    }
    // Fixed camera over the whole range, or (--follow) framed on the first frame and moved with the root.
    render::addClipFrame(scene, skeleton, motion, f0, options);
    if (a.follow) render::frameClip(scene, skeleton, motion, f0, f0, aspect);
    else render::frameClip(scene, skeleton, motion, f0, f1, aspect);
    if (cam.size() == 3) scene.camera.distance = static_cast<float>(cam[2]);
    return scene;
  }

  // Every frame of the range rendered and written, numbered when there are several.
  int renderFrames(render::Offscreen& out) {
    const Skeleton& skeleton = clip.skeleton;
    const Motion& motion = clip.motion;
    const int f0 = range.first, f1 = range.last, step = range.step;
    render::Scene scene = firstScene(out.aspect());
    const render::Camera baseCamera = scene.camera;
    const glm::vec3 root0 = render::rootPosition(skeleton, motion, f0);
    const bool many = f1 > f0;
    int index = 1;
    WriteOptions w;
    w.force = a.force;
    w.inputs = {first};
    if (second) w.inputs.push_back(*second);
    for (int f = f0; f <= f1; f += step, ++index) {
      scene.figures.clear();
      scene.trails.clear();
      scene.markers.clear();
      render::addClipFrame(scene, skeleton, motion, f, options);
      scene.camera = baseCamera;
      if (a.follow) {
        const glm::vec3 d = render::rootPosition(skeleton, motion, f) - root0;
        scene.camera.target += glm::vec3(d.x, 0.0f, d.z);
      }
      if (auto s = out.render(scene); !s) return failRender(kExitInternal, s.error().what());
      const std::filesystem::path path = numberedPath(a.output, index, many);
      if (auto s = render::writePng(path, out.image(), w); !s) return failRender(kExitWriteFailed, s.error().what());
      if (many && (index == 1 || f + step > f1)) std::printf("frame %d -> %s\n", f, path.string().c_str());
      if (!many) std::printf("wrote %s (frame %d, %dx%d)\n", path.string().c_str(), f, width, height);
    }
    if (many) std::printf("wrote %d images\n", index - 1);
    return kExitOk;
  }
};

int runClipRender(const RenderArgs& a, int width, int height, const std::vector<double>& cam) {
  ClipRenderRun run(a, width, height, cam);
  if (int code = run.loadClip(); code != kExitOk) return code;
  if (int code = run.readFrameRange(); code != kExitOk) return code;
  if (int code = run.addMarks(); code != kExitOk) return code;
  if (int code = run.addTrails(); code != kExitOk) return code;
  auto offscreen = render::Offscreen::create(width, height, a.samples);
  if (!offscreen) return failRender(kExitInternal, "cannot render offscreen: " + offscreen.error().what());
  return run.renderFrames(**offscreen);
}

int runRender(const RenderArgs& a) {
  int width = 0, height = 0;
  std::vector<double> cam;
  if (Status s = parseImageSize(a.size, width, height); !s) return failRender(kExitUsage, s.error().what());
  if (Status s = parseCameraSpec(a.camera, cam); !s) return failRender(kExitUsage, s.error().what());
  if (a.inputs.empty() || a.inputs.size() > 2) return failRender(kExitUsage, "give SKELETON.asf MOTION.amc");
  if (isModelPath(a.inputs[0])) return runModelRender(a, width, height, cam);
  if (!a.weights.empty() || a.withOriginals)
    return failRender(kExitUsage, "--weights and --with-originals need a model (.mmm or .toml)");
  return runClipRender(a, width, height, cam);
}

}  // namespace

void addRenderCommand(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* c =
      app.add_subcommand("render", "Render frames of a clip, or of a model blend (Figures 7-9), to PNG offscreen");
  c->add_option(
       "inputs", args->inputs,
       "SKELETON.asf MOTION.amc (or MOTION.amc alone, its ASF found beside it), or a model MODEL.mmm|MANIFEST.toml")
      ->required();
  c->add_option("--frame", args->frame, "Frame to render (0-based)")->capture_default_str();
  c->add_option("--frames", args->frames, "A range first:last[:step] (inclusive); files get _0001, _0002, ...");
  c->add_option("-o,--output", args->output, "PNG file, or a pattern like shot_%04d.png")->capture_default_str();
  c->add_option("--size", args->size, "WIDTHxHEIGHT")->capture_default_str();
  c->add_option("--camera", args->camera,
                "yaw,pitch[,distance] in degrees and metres (default: three-quarter front view, pitch 15, framed)");
  c->add_flag("--follow", args->follow, "Move the camera with the root");
  c->add_option("--onion", args->onion, "Ghost poses before and after the frame")->capture_default_str();
  c->add_option("--onion-step", args->onionStep, "Frames between ghost poses")->capture_default_str();
  c->add_option("--trail", args->trails, "Joints whose path to draw (e.g. lhand,rtoes), or com for the centre of mass")
      ->delimiter(',');
  c->add_flag("--contacts", args->contacts, "Mark foot contacts with green discs");
  c->add_option("--mark", args->marks,
                "What to mark: flight (violet ring under the CoM on flight frames), contacts (green discs)")
      ->delimiter(',');
  c->add_option("--samples", args->samples, "MSAA samples (0 = none)")->capture_default_str();
  c->add_flag("--force", args->force, "Allow overwriting an input file");
  c->add_option("--weights", args->weights,
                "Model blend: mode=label:w,...[;mode=...] (repeatable; modes not named: mean), e.g. "
                "\"style=grabHighR:0.5,depositFloorR:0.5;actor=bd\"");
  c->add_flag("--with-originals", args->withOriginals,
              "Model blend: also draw the originals it blends (red, orange, ...; needs a manifest)");
  c->add_flag("--root-trails", args->rootTrails, "Model blend: draw each figure's root path over the whole clip");
  c->add_option("--spacing", args->spacing, "Model blend: metres between side-by-side figures (0 overlays them)")
      ->capture_default_str();
  c->add_option("--data", args->dataRoot, "Data root for a manifest (default: $MODEMORPH_DATA or ../shared/mocap)");
  c->callback([args, &ctx]() { ctx.exitCode = runRender(*args); });
}

}  // namespace mm::app
