// `modemorph dtw A.amc B.amc`: time-warps clip B against clip A (paper section 3) and reports the path cost;
// optionally writes the cost matrix picture (--png) and the path (--path, CSV "a_frame,b_frame").
#include <cstdio>
#include <memory>
#include <sstream>

#include "app/cli/commands.h"
#include "app/shared/exit_codes.h"
#include "core/align/dtw.h"
#include "core/align/feature_distance.h"
#include "core/align/imdtw.h"
#include "core/base/file_io.h"
#include "core/io/clip_io.h"
#include "core/plot/dtw_image.h"
#include "render/png.h"

namespace mm::app {

namespace {

struct DtwArgs {
  std::string a, b;
  std::string asfA, asfB;
  std::string features = "com_acc,feet_acc,hands_acc";
  std::string algorithm = "imdtw";
  int radius = ImdtwOptions{}.radius;
  int coarsest = ImdtwOptions{}.coarsestFrames;
  int window = 4;
  std::string png;
  std::string path;
  int imageSize = 512;
  bool force = false;
};

int fail(int code, const std::string& message) {
  std::fprintf(stderr, "modemorph dtw: %s\n", message.c_str());
  return code;
}

// The ASF of an AMC: the option when given, else the paired ASF of the mocap layout, else `fallback`.
Result<std::filesystem::path> asfFor(const std::string& amc, const std::string& option, const std::string& fallback) {
  if (!option.empty()) return std::filesystem::path(option);
  Result<std::filesystem::path> paired = pairedAsf(amc);
  if (paired) return paired;
  if (!fallback.empty()) return std::filesystem::path(fallback);
  Error e = paired.error();
  e.message += " (give the skeleton with --asf / --asf-b)";
  return e;
}

std::string pathCsv(const WarpPath& path) {
  std::ostringstream out;
  out << "a_frame,b_frame\n";
  for (const PathStep& s : path) out << s.i << ',' << s.j << '\n';
  return out.str();
}

int runDtw(const DtwArgs& args) {
  Result<FeatureSet> features = parseFeatureSet(args.features, "--features");
  if (!features) return fail(kExitBadInput, features.error().what());
  Result<std::filesystem::path> asfA = asfFor(args.a, args.asfA, "");
  if (!asfA) return fail(kExitBadInput, asfA.error().what());
  Result<std::filesystem::path> asfB = asfFor(args.b, args.asfB, args.asfA);
  if (!asfB) return fail(kExitBadInput, asfB.error().what());
  Result<Clip> a = loadAsfAmc(*asfA, args.a);
  if (!a) return fail(kExitBadInput, a.error().what());
  Result<Clip> b = loadAsfAmc(*asfB, args.b);
  if (!b) return fail(kExitBadInput, b.error().what());

  DtwFeatureOptions fopt;
  fopt.features = *features;
  fopt.window = args.window;
  Result<FeaturePair> f = dtwFeatures(defaultFeatureExtractor(), fopt, a->skeleton, a->motion, b->skeleton, b->motion);
  if (!f) return fail(kExitBadInput, f.error().what());

  DtwResult result;
  Tube tube;
  int levels = 0;
  if (args.algorithm == "exact") {
    Result<DtwResult> r = exactDtw(f->a, f->b);
    if (!r) return fail(kExitBadInput, r.error().what());
    result = std::move(r).value();
    if (!args.png.empty()) tube = fullTube(static_cast<int>(f->a.rows()), static_cast<int>(f->b.rows()));
  } else {
    ImdtwOptions opt;
    opt.radius = args.radius;
    opt.coarsestFrames = args.coarsest;
    Result<ImdtwResult> r = imdtw(f->a, f->b, opt);
    if (!r) return fail(kExitBadInput, r.error().what());
    result = std::move(r->dtw);
    tube = std::move(r->tube);
    levels = r->levels;
  }
  std::printf("%s vs %s: %d x %d frames, features %s, window %d, %s", args.a.c_str(), args.b.c_str(),
              a->motion.frameCount(), b->motion.frameCount(), formatFeatureSet(*features).c_str(), args.window,
              args.algorithm.c_str());
  if (args.algorithm != "exact") std::printf(" (radius %d, %d levels)", args.radius, levels);
  std::printf("\ncost %.6f\npath length %zu\ncells evaluated %lld\npeak DTW bytes %zu\n", result.cost,
              result.path.size(), static_cast<long long>(result.cellsEvaluated), result.bytesAllocated);

  WriteOptions w;
  w.force = args.force;
  w.inputs = {args.a, args.b, *asfA, *asfB};
  if (!args.path.empty()) {
    if (Status s = writeFileAtomic(args.path, pathCsv(result.path), w); !s)
      return fail(kExitWriteFailed, s.error().what());
    std::printf("wrote %s\n", args.path.c_str());
  }
  if (!args.png.empty()) {
    DtwImageOptions iopt;
    iopt.maxSize = args.imageSize;
    const Image img = drawDtwImage(f->a, f->b, tube, result.path, iopt);
    if (Status s = render::writePng(args.png, img, w); !s) return fail(kExitWriteFailed, s.error().what());
    std::printf("wrote %s (%d x %d)\n", args.png.c_str(), img.width, img.height);
  }
  return kExitOk;
}

}  // namespace

void addDtwCommand(CLI::App& app, CommandContext& ctx) {
  auto args = std::make_shared<DtwArgs>();
  CLI::App* c = app.add_subcommand("dtw", "Time-warp clip B against clip A (IMDTW or exact DTW), picture and path");
  c->add_option("a", args->a, "Reference clip A (.amc)")->required();
  c->add_option("b", args->b, "Clip B (.amc)")->required();
  c->add_option("--asf", args->asfA, "Skeleton of A (default: the paired ASF of the mocap layout)");
  c->add_option("--asf-b", args->asfB, "Skeleton of B (default: its paired ASF, else --asf)");
  c->add_option(
       "--features", args->features,
       "Frame features name[:weight],... (" +
           [] {
             std::string s;
             for (const auto& n : knownFeatureNames()) s += (s.empty() ? "" : " ") + n;
             return s;
           }() +
           ")")
      ->capture_default_str();
  c->add_option("--algorithm", args->algorithm, "exact or imdtw")
      ->check(CLI::IsMember({"exact", "imdtw"}))
      ->capture_default_str();
  c->add_option("--radius", args->radius, "IMDTW tube radius, cells")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  c->add_option("--coarsest", args->coarsest, "IMDTW: coarsen while the shorter clip keeps this many windows")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  c->add_option("--window", args->window, "Frames summed into a window feature")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  c->add_option("--png", args->png, "Write the cost matrix with the path (PNG)");
  c->add_option("--image-size", args->imageSize, "Longer side of the picture, pixels")
      ->check(CLI::Range(16, 8192))
      ->capture_default_str();
  c->add_option("--path", args->path, "Write the warping path (CSV a_frame,b_frame)");
  c->add_flag("--force", args->force, "Allow replacing an input file");
  c->callback([args, &ctx] { ctx.exitCode = runDtw(*args); });
}

}  // namespace mm::app
