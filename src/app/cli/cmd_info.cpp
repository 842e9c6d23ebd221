// `modemorph info SKELETON.asf [MOTION.amc]` / `modemorph info MOTION.amc`: what a clip holds.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/shared/exit_codes.h"
#include "core/io/clip_io.h"
#include "core/motion/kinematics.h"

namespace mm::app {

namespace {

struct InfoOptions {
  std::vector<std::string> files;
  double fps = 120.0;
  bool bones = false;
};

std::string channelList(const Joint& j) {
  std::string out;
  for (Channel c : j.channels) {
    if (!out.empty()) out += ' ';
    out += channelName(c);
  }
  return out.empty() ? "-" : out;
}

void printClip(const Clip& clip, bool bones) {
  const Skeleton& s = clip.skeleton;
  const Motion& m = clip.motion;
  std::printf("skeleton: %s%s%s\n", clip.skeletonFile.string().c_str(),
              s.name.empty() ? "" : "  name: ", s.name.c_str());
  std::printf("  %d joints (root + %d bones), %d dofs\n", s.jointCount(), s.jointCount() - 1, s.dofCount());
  std::printf("  units: 1 length unit = %.6g m (ASF length %.6g), angles in %s (stored in radians)\n", s.lengthToMetres,
              0.0254 / s.lengthToMetres, s.sourceAnglesInDegrees ? "degrees" : "radians");
  std::printf("  standing height (rest pose): %.3f m\n", restHeight(s));
  if (bones) {
    for (const Joint& j : s.joints)
      std::printf("    %-12s parent %-12s dofs %s\n", j.name.c_str(),
                  j.parent < 0 ? "-" : s.joints[static_cast<size_t>(j.parent)].name.c_str(), channelList(j).c_str());
  }
  if (clip.motionFile.empty()) return;
  const std::filesystem::path& motionFile = clip.motionFile;
  std::printf("motion: %s\n", motionFile.string().c_str());
  std::printf("  frames: %d\n", m.frameCount());
  std::printf("  frame rate: %g Hz%s\n", m.fps,
              lowerExtension(motionFile) == ".amc" ? " (AMC carries no rate: --fps, default 120)" : "");
  std::printf("  duration: %.3f s\n", m.duration());
  if (m.frameCount() > 0) {
    const Pose p = computePose(s, m.values.row(0).data());
    double lo = 1e300, hi = -1e300;
    for (size_t i = 0; i < p.origin.size(); ++i) {
      lo = std::min({lo, p.origin[i].y(), p.tip[i].y()});
      hi = std::max({hi, p.origin[i].y(), p.tip[i].y()});
    }
    std::printf("  first-frame height: %.3f m (lowest point at y = %.3f m)\n", hi - lo, lo);
  }
}

int runInfo(const InfoOptions& o) {
  std::optional<std::filesystem::path> second;
  if (o.files.size() > 1) second = o.files[1];
  Result<Clip> clip = loadAnyClip(o.files[0], second, o.fps);
  if (!clip) {
    std::fprintf(stderr, "modemorph info: %s\n", clip.error().what().c_str());
    return kExitBadInput;
  }
  printClip(*clip, o.bones);
  return kExitOk;
}

}  // namespace

void addInfoCommand(CLI::App& app, CommandContext& ctx) {
  auto opts = std::make_shared<InfoOptions>();
  CLI::App* cmd =
      app.add_subcommand("info", "Describe a clip: bones, dofs, units, standing height, frames, frame rate, duration");
  cmd->add_option("files", opts->files,
                  "SKELETON.asf [MOTION.amc], or MOTION.amc alone (its ASF is looked for beside it and in ../asf)")
      ->required()
      ->expected(1, 2);
  cmd->add_option("--fps", opts->fps, "frame rate of an AMC motion (AMC files carry none; default 120)")
      ->check(CLI::PositiveNumber);
  cmd->add_flag("--bones", opts->bones, "list every joint with its parent and dofs");
  cmd->callback([opts, &ctx] { ctx.exitCode = runInfo(*opts); });
}

}  // namespace mm::app
