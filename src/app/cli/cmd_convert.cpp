// `modemorph convert IN -o OUT`: AMC <-> BVH (and AMC -> AMC, BVH -> BVH), keeping joint world positions.
#include <cstdio>
#include <filesystem>
#include <optional>
#include <string>

#include "app/cli/commands.h"
#include "app/shared/exit_codes.h"
#include "core/io/bvh.h"
#include "core/io/bvh_convert.h"
#include "core/io/clip_io.h"

namespace mm::app {

namespace {

namespace fs = std::filesystem;

struct ConvertArgs {
  std::string input;
  std::string output;
  std::string asf;
  double fps = 0.0;       // 0: the input's own rate (AMC: 120 Hz)
  double bvhUnit = 0.01;  // metres per BVH length unit
  bool force = false;
};

int fail(const std::string& message, int code) {
  std::fprintf(stderr, "modemorph convert: %s\n", message.c_str());
  return code;
}

Result<Clip> loadInput(const ConvertArgs& a, const std::string& ext, std::vector<fs::path>& inputs) {
  const fs::path in = a.input;
  inputs.push_back(in);
  if (ext == ".bvh") {
    if (!a.asf.empty()) return makeError("--asf is for AMC input; a BVH file holds its own skeleton");
    BvhReadOptions o;
    o.lengthToMetres = a.bvhUnit;
    auto clip = loadBvh(in, o);
    if (clip && a.fps > 0) clip->motion.fps = a.fps;
    return clip;
  }
  fs::path asf = a.asf;
  if (asf.empty()) {
    auto paired = pairedAsf(in);
    if (!paired) {
      Error e = paired.error();
      e.message += " (or pass --asf SKELETON.asf)";
      return e;
    }
    asf = *paired;
  }
  inputs.push_back(asf);
  return loadAsfAmc(asf, in, a.fps > 0 ? a.fps : 120.0);
}

int runConvert(const ConvertArgs& a) {
  const std::string inExt = lowerExtension(a.input), outExt = lowerExtension(a.output);
  if (inExt != ".amc" && inExt != ".bvh")
    return fail(a.input + ": unsupported input extension '" + inExt + "'; expected .amc or .bvh", kExitUsage);
  if (outExt != ".amc" && outExt != ".bvh")
    return fail(a.output + ": unsupported output extension '" + outExt + "'; expected .amc or .bvh", kExitUsage);
  if (!(a.bvhUnit > 0)) return fail("--bvh-unit must be a positive number of metres", kExitUsage);
  if (a.fps < 0) return fail("--fps must be positive", kExitUsage);
  std::vector<fs::path> inputs;
  auto clip = loadInput(a, inExt, inputs);
  if (!clip) return fail(clip.error().what(), kExitBadInput);
  const bool asfForm = clip->skeleton.convention == EulerConvention::kFirstInnermost;

  WriteOptions w;
  w.inputs = inputs;  // never replaced, even with --force
  std::error_code ec;
  if (fs::exists(a.output, ec)) {
    for (const fs::path& in : inputs)
      if (fs::equivalent(a.output, in, ec))
        return fail(a.output + ": is an input of this command; choose another output", kExitBadInput);
    if (!a.force) return fail(a.output + ": exists; pass --force to replace it", kExitBadInput);
  }
  if (outExt == ".bvh") {
    Result<Clip> bvh = asfForm ? asfToBvh(clip->skeleton, clip->motion) : std::move(clip);
    if (!bvh) return fail(bvh.error().what(), kExitBadInput);
    BvhWriteOptions o;
    o.metresToUnit = 1.0 / a.bvhUnit;
    if (Status s = saveBvh(a.output, bvh->skeleton, bvh->motion, o, w); !s)
      return fail(s.error().what(), kExitWriteFailed);
    std::printf("wrote %s: %d joints, %d frames at %g Hz\n", a.output.c_str(), bvh->skeleton.jointCount(),
                bvh->motion.frameCount(), bvh->motion.fps);
    return kExitOk;
  }
  // AMC output. From BVH the skeleton is new: write it as OUT.asf next to the AMC unless that file exists.
  Result<Clip> out = asfForm ? std::move(clip) : bvhToAsf(clip->skeleton, clip->motion);
  if (!out) return fail(out.error().what(), kExitBadInput);
  if (!asfForm) {
    const fs::path asfOut = fs::path(a.output).replace_extension(".asf");
    if (fs::exists(asfOut, ec) && !a.force) {
      std::printf("kept existing %s (pass --force to replace it)\n", asfOut.string().c_str());
    } else if (Status s = saveAsf(asfOut, out->skeleton, w); !s) {
      return fail(s.error().what(), kExitWriteFailed);
    } else {
      std::printf("wrote %s: %d bones\n", asfOut.string().c_str(), out->skeleton.jointCount() - 1);
    }
  }
  if (Status s = saveAmc(a.output, out->skeleton, out->motion, w); !s) return fail(s.error().what(), kExitWriteFailed);
  std::printf("wrote %s: %d frames\n", a.output.c_str(), out->motion.frameCount());
  return kExitOk;
}

}  // namespace

void addConvertCommand(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<ConvertArgs>();
  CLI::App* cmd = app.add_subcommand(
      "convert",
      "Convert motion between AMC and BVH, keeping joint world positions (within 0.1 mm).\n"
      "AMC input needs its ASF: --asf, or the paired ASF of the data layout (35_01.amc -> ../asf/35.asf).\n"
      "AMC output from BVH also writes the skeleton as OUT.asf (kept if it exists, unless --force).");
  cmd->add_option("input", args->input, "motion to read (.amc or .bvh)")->required();
  cmd->add_option("-o,--output", args->output, "file to write (.amc or .bvh); never one of the inputs")->required();
  cmd->add_option("--asf", args->asf, "skeleton of an AMC input")->check(inputFile());
  cmd->add_option("--fps", args->fps, "frame rate to record (default: AMC 120 Hz, BVH its Frame Time)");
  cmd->add_option("--bvh-unit", args->bvhUnit, "metres per BVH length unit, for reading and writing")
      ->capture_default_str();
  cmd->add_flag("--force", args->force, "replace an existing output (and OUT.asf); inputs are never replaced");
  cmd->callback([args, &ctx] { ctx.exitCode = runConvert(*args); });
}

}  // namespace mm::app
