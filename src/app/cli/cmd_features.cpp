// `modemorph features [SKELETON.asf] MOTION.amc -o features.csv [--plot com.png] [--mass 75] [--fps 120]`:
// the physics-based features of one clip (centre of mass, its acceleration, angular momentum, flight phases) as a
// CSV, optionally a plot like the paper's Figure 1, and the detected flight phases on stdout.
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "app/cli/commands.h"
#include "app/shared/exit_codes.h"
#include "core/io/clip_io.h"
#include "core/physics/features_csv.h"
#include "core/physics/physics_features.h"
#include "core/plot/feature_plot.h"
#include "render/png.h"

namespace mm::app {

namespace {

struct FeaturesArgs {
  std::vector<std::string> inputs;  // [asf] amc
  std::string output;
  std::string plot;
  double mass = 75.0;
  double fps = 120.0;
  double window = 0.1;
  std::string sex = "male";
  bool force = false;
};

int runFeatures(const FeaturesArgs& a) {
  std::filesystem::path asf, amc;
  if (a.inputs.size() == 1) {
    amc = a.inputs[0];
    Result<std::filesystem::path> paired = pairedAsf(amc);
    if (!paired) {
      std::fprintf(stderr, "modemorph features: %s\n(give the skeleton: modemorph features SKELETON.asf %s)\n",
                   paired.error().what().c_str(), amc.string().c_str());
      return kExitBadInput;
    }
    asf = *paired;
  } else {
    asf = a.inputs[0];
    amc = a.inputs[1];
  }
  Result<Clip> clip = loadAsfAmc(asf, amc, a.fps);
  if (!clip) {
    std::fprintf(stderr, "modemorph features: %s\n", clip.error().what().c_str());
    return kExitBadInput;
  }
  PhysicsOptions o;
  o.body.massKg = a.mass;
  o.body.sex = a.sex == "female" ? Sex::kFemale : Sex::kMale;
  o.filter.windowSeconds = a.window;
  o.segmentMomenta = false;
  Result<PhysicsFeatures> f = computePhysicsFeatures(clip->skeleton, clip->motion, o);
  if (!f) {
    std::fprintf(stderr, "modemorph features: %s: %s\n", amc.string().c_str(), f.error().what().c_str());
    return kExitBadInput;
  }
  WriteOptions w;
  w.force = a.force;
  w.inputs = {asf, amc};
  if (Status s = writeFeaturesCsv(a.output, *f, w); !s) {
    std::fprintf(stderr, "modemorph features: %s\n", s.error().what().c_str());
    return kExitWriteFailed;
  }
  if (!a.plot.empty()) {
    PlotOptions po;
    po.title = amc.stem().string() + "  COM ACCELERATION";
    const Image img = plotComAcceleration(f->comAcceleration, f->fps, f->flight, po);
    if (Status s = render::writePng(a.plot, img, w); !s) {
      std::fprintf(stderr, "modemorph features: %s\n", s.error().what().c_str());
      return kExitWriteFailed;
    }
  }
  std::printf("%s: %d frames at %g Hz, %.1f kg; wrote %s%s%s\n", amc.filename().string().c_str(),
              clip->motion.frameCount(), f->fps, a.mass, a.output.c_str(), a.plot.empty() ? "" : " and ",
              a.plot.c_str());
  std::printf("flight phases (|a - g| < %.1f m/s^2 to start, < %.1f to go on, >= %.2f s): %zu\n",
              o.flight.enterThreshold, o.flight.exitThreshold, o.flight.minSeconds, f->flight.size());
  for (const FrameInterval& p : f->flight) {
    const double meanY = meanOverPhases(f->comAcceleration, 1, {p}, 0);
    std::printf("  frames %d-%d (%d frames), %.3f-%.3f s (%.3f s), mean a_y %.2f m/s^2\n", p.first + 1, p.last + 1,
                p.length(), p.first / f->fps, p.last / f->fps, p.length() / f->fps, meanY);
  }
  return kExitOk;
}

}  // namespace

void addFeaturesCommand(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<FeaturesArgs>();
  CLI::App* c = app.add_subcommand(
      "features", "Physics features of a clip: centre of mass, its acceleration, angular momentum, flight phases");
  c->add_option("inputs", args->inputs,
                "[SKELETON.asf] MOTION.amc (the ASF is found from the mocap layout if left out)")
      ->required()
      ->expected(1, 2)
      ->check(inputFile());
  c->add_option("-o,--output", args->output, "CSV to write (frame, time, CoM, CoM acceleration, L, flight)")
      ->required();
  c->add_option("--plot", args->plot, "PNG plot of the CoM acceleration with flight phases shaded");
  c->add_option("--mass", args->mass, "Body mass in kg")->capture_default_str()->check(CLI::PositiveNumber);
  c->add_option("--fps", args->fps, "Frame rate of the AMC")->capture_default_str()->check(CLI::PositiveNumber);
  c->add_option("--window", args->window, "Savitzky-Golay window in seconds (cubic)")
      ->capture_default_str()
      ->check(CLI::PositiveNumber);
  c->add_option("--sex", args->sex, "de Leva table column")
      ->capture_default_str()
      ->check(CLI::IsMember({"male", "female"}));
  c->add_flag("--force", args->force, "Allow overwriting an input file");
  c->callback([args, &ctx] { ctx.exitCode = runFeatures(*args); });
}

}  // namespace mm::app
