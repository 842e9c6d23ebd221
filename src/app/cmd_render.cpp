// `modemorph render`: PNG screenshots of a clip, offscreen (OSMesa), no display needed.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <optional>
#include <sstream>
#include <string>
#include <vector>

#include "app/commands.h"
#include "app/exit_codes.h"
#include "core/clip_io.h"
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
};

bool parseInts(const std::string& text, char sep, std::vector<double>& out) {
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

// "shot.png" -> "shot_0001.png"; a pattern with %d/%04d is used as given.
std::filesystem::path numbered(const std::string& output, int index, bool many) {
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

int fail(int code, const std::string& message) {
  std::fprintf(stderr, "modemorph render: %s\n", message.c_str());
  return code;
}

int runRender(const RenderArgs& a) {
  std::vector<double> size, cam;
  if (!parseInts(a.size, 'x', size) || size.size() != 2 || size[0] < 16 || size[1] < 16 || size[0] > 8192 ||
      size[1] > 8192)
    return fail(kExitUsage, "--size must be WIDTHxHEIGHT between 16 and 8192, got '" + a.size + "'");
  if (!a.camera.empty() && (!parseInts(a.camera, ',', cam) || cam.size() < 2 || cam.size() > 3))
    return fail(kExitUsage, "--camera must be yaw,pitch[,distance] (degrees, metres), got '" + a.camera + "'");
  if (a.inputs.empty() || a.inputs.size() > 2) return fail(kExitUsage, "give SKELETON.asf MOTION.amc");

  const std::filesystem::path first = a.inputs[0];
  std::optional<std::filesystem::path> second;
  if (a.inputs.size() == 2) second = a.inputs[1];
  auto clip = loadAnyClip(first, second);
  if (!clip) return fail(kExitBadInput, clip.error().what());
  const Skeleton& skeleton = clip->skeleton;
  const Motion& motion = clip->motion;
  if (motion.frameCount() == 0) return fail(kExitBadInput, "the clip has no frames (give the AMC too)");

  int f0 = a.frame, f1 = a.frame, step = 1;
  if (!a.frames.empty()) {
    std::vector<double> r;
    if (!parseInts(a.frames, ':', r) || r.size() < 2 || r.size() > 3 || (r.size() == 3 && r[2] < 1))
      return fail(kExitUsage, "--frames must be first:last[:step], got '" + a.frames + "'");
    f0 = static_cast<int>(r[0]);
    f1 = static_cast<int>(r[1]);
    step = r.size() == 3 ? static_cast<int>(r[2]) : 1;
  }
  if (f0 < 0 || f1 < f0 || f1 >= motion.frameCount())
    return fail(kExitBadInput, "frames " + std::to_string(f0) + ".." + std::to_string(f1) + " are outside the clip (" +
                                   std::to_string(motion.frameCount()) + " frames, 0-based)");
  render::ClipSceneOptions options;
  options.onion = a.onion;
  options.onionStep = a.onionStep;
  options.contacts = a.contacts;
  std::optional<render::FlightTrack> flight;
  for (const std::string& mark : a.marks) {
    if (mark == "contacts") {
      options.contacts = true;
    } else if (mark == "flight") {
      auto track = render::flightTrack(skeleton, motion);
      if (!track) return fail(kExitBadInput, "--mark flight: " + track.error().what());
      flight = std::move(*track);
      options.flight = &*flight;
      std::printf("flight: %d phase(s), %d frame(s)\n", flight->phases,
                  static_cast<int>(std::count(flight->flags.begin(), flight->flags.end(), 1)));
    } else {
      return fail(kExitUsage, "--mark takes flight and/or contacts, got '" + mark + "'");
    }
  }
  for (const std::string& name : a.trails) {
    const int j = skeleton.findJoint(name);
    if (j < 0) return fail(kExitBadInput, "--trail: no joint named '" + name + "' in " + skeleton.name);
    options.trailJoints.push_back(j);
  }

  const int width = static_cast<int>(size[0]), height = static_cast<int>(size[1]);
  auto offscreen = render::Offscreen::create(width, height, a.samples);
  if (!offscreen) return fail(kExitInternal, "cannot render offscreen: " + offscreen.error().what());
  render::Offscreen& out = **offscreen;

  render::Scene scene;
  scene.camera.yawDegrees = render::frontYawDegrees(skeleton, motion, f0) + 35.0f;  // a three-quarter front view
  if (!cam.empty()) {
    scene.camera.yawDegrees = static_cast<float>(cam[0]);
    scene.camera.pitchDegrees = static_cast<float>(cam[1]);
  }
  // Fixed camera over the whole range, or (--follow) framed on the first frame and moved with the root.
  render::addClipFrame(scene, skeleton, motion, f0, options);
  if (a.follow)
    render::frameClip(scene, skeleton, motion, f0, f0, out.aspect());
  else
    render::frameClip(scene, skeleton, motion, f0, f1, out.aspect());
  if (cam.size() == 3) scene.camera.distance = static_cast<float>(cam[2]);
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
    if (auto s = out.render(scene); !s) return fail(kExitInternal, s.error().what());
    const std::filesystem::path path = numbered(a.output, index, many);
    if (auto s = render::writePng(path, out.image(), w); !s) return fail(kExitWriteFailed, s.error().what());
    if (many && (index == 1 || f + step > f1)) std::printf("frame %d -> %s\n", f, path.string().c_str());
    if (!many) std::printf("wrote %s (frame %d, %dx%d)\n", path.string().c_str(), f, width, height);
  }
  if (many) std::printf("wrote %d images\n", index - 1);
  return kExitOk;
}

}  // namespace

void addRenderCommand(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<RenderArgs>();
  CLI::App* c = app.add_subcommand("render", "Render frames of a clip to PNG offscreen (no display needed)");
  c->add_option("inputs", args->inputs, "SKELETON.asf MOTION.amc (or MOTION.amc alone, its ASF found beside it)")
      ->required();
  c->add_option("--frame", args->frame, "Frame to render (0-based)")->capture_default_str();
  c->add_option("--frames", args->frames, "A range first:last[:step] (inclusive); files get _0001, _0002, ...");
  c->add_option("-o,--output", args->output, "PNG file, or a pattern like shot_%04d.png")->capture_default_str();
  c->add_option("--size", args->size, "WIDTHxHEIGHT")->capture_default_str();
  c->add_option("--camera", args->camera, "yaw,pitch[,distance] in degrees and metres (default: three-quarter front view, pitch 15, framed)");
  c->add_flag("--follow", args->follow, "Move the camera with the root");
  c->add_option("--onion", args->onion, "Ghost poses before and after the frame")->capture_default_str();
  c->add_option("--onion-step", args->onionStep, "Frames between ghost poses")->capture_default_str();
  c->add_option("--trail", args->trails, "Joints whose path to draw (e.g. lhand,rtoes)")->delimiter(',');
  c->add_flag("--contacts", args->contacts, "Mark foot contacts with green discs");
  c->add_option("--mark", args->marks,
                "What to mark: flight (violet ring under the CoM on flight frames), contacts (green discs)")
      ->delimiter(',');
  c->add_option("--samples", args->samples, "MSAA samples (0 = none)")->capture_default_str();
  c->add_flag("--force", args->force, "Allow overwriting an input file");
  c->callback([args, &ctx]() { ctx.exitCode = runRender(*args); });
}

}  // namespace mm::app
