// `modemorph preprocess SKELETON.asf MOTION.amc -o out.amc`: the paper's preprocessing (Lee-Shin filter,
// root/heading normalisation, resampling) on one clip, written as AMC for the same skeleton.
#include <cstdio>
#include <memory>
#include <string>

#include "app/cli/commands.h"
#include "app/shared/exit_codes.h"
#include "core/io/clip_io.h"
#include "core/preprocess/preprocess.h"

namespace mm::app {

namespace {

struct PreprocessArgs {
  std::string asf;
  std::string amc;
  std::string output;
  double inputFps = 120.0;
  int filterWidth = 5;
  double gaussianSigma = 0.0;
  bool noFilter = false;
  double fps = kDefaultFps;
  bool noResample = false;
  bool noNormalize = false;
  bool force = false;
};

int runPreprocess(const PreprocessArgs& a) {
  Result<Clip> clip = loadAsfAmc(a.asf, a.amc, a.inputFps);
  if (!clip) {
    std::fprintf(stderr, "modemorph preprocess: %s\n", clip.error().what().c_str());
    return kExitBadInput;
  }
  PreprocessOptions o;
  o.filter = !a.noFilter;
  if (a.gaussianSigma > 0.0) {
    o.filterOptions.mask = MaskKind::kGaussian;
    o.filterOptions.sigma = a.gaussianSigma;
  } else {
    o.filterOptions.width = a.filterWidth;
  }
  o.normalize = !a.noNormalize;
  o.resample = !a.noResample;
  o.fps = a.fps;
  Result<Motion> out = preprocess(clip->skeleton, clip->motion, o);
  if (!out) {
    std::fprintf(stderr, "modemorph preprocess: %s: %s\n", a.amc.c_str(), out.error().what().c_str());
    return kExitBadInput;
  }
  WriteOptions w;
  w.force = a.force;
  w.inputs = {a.asf, a.amc};
  if (Status s = saveAmc(a.output, clip->skeleton, *out, w); !s) {
    std::fprintf(stderr, "modemorph preprocess: %s\n", s.error().what().c_str());
    return kExitWriteFailed;
  }
  const std::string filter = !o.filter               ? std::string("off")
                             : a.gaussianSigma > 0.0 ? "gaussian sigma " + std::to_string(a.gaussianSigma)
                                                     : "binomial " + std::to_string(a.filterWidth);
  std::printf("wrote %s: %d frames at %g Hz (from %d at %g Hz; filter %s, normalise %s)\n", a.output.c_str(),
              out->frameCount(), out->fps, clip->motion.frameCount(), clip->motion.fps, filter.c_str(),
              o.normalize ? "on" : "off");
  return kExitOk;
}

}  // namespace

void addPreprocessCommand(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<PreprocessArgs>();
  CLI::App* c = app.add_subcommand(
      "preprocess", "Filter (Lee-Shin), normalise root and heading, and resample one ASF/AMC clip; write AMC");
  c->add_option("skeleton", args->asf, "Skeleton (.asf)")->required();
  c->add_option("motion", args->amc, "Motion (.amc)")->required();
  c->add_option("-o,--output", args->output, "Output .amc")->required();
  c->add_option("--input-fps", args->inputFps, "Frame rate of the input AMC")
      ->capture_default_str()
      ->check(CLI::Range(1.0, 10000.0));
  c->add_option("--filter-width", args->filterWidth, "Binomial mask width in frames (odd)")
      ->capture_default_str()
      ->check(CLI::Range(1, 201));
  c->add_option("--filter-sigma", args->gaussianSigma, "Use a Gaussian mask of this sigma (frames) instead");
  c->add_flag("--no-filter", args->noFilter, "Skip the Lee-Shin filter");
  c->add_option("--fps", args->fps, "Output frame rate")->capture_default_str()->check(CLI::Range(0.001, 10000.0));
  c->add_flag("--no-resample", args->noResample, "Keep the input frame rate");
  c->add_flag("--no-normalize", args->noNormalize, "Keep the root position and heading");
  c->add_flag("--force", args->force, "Allow replacing an input file");
  c->callback([args, &ctx] { ctx.exitCode = runPreprocess(*args); });
}

}  // namespace mm::app
