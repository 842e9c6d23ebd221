// `modemorph build` (manifest -> model file) and `modemorph synth` (model or manifest + weights -> clip).
#include <cstdio>
#include <map>

#include "app/cli/commands.h"
#include "app/shared/exit_codes.h"
#include "app/shared/manifest_toml.h"
#include "app/shared/model_open.h"
#include "app/shared/terminal_progress.h"
#include "app/shared/weights_spec.h"
#include "core/dataset/data_root.h"
#include "core/io/clip_export.h"
#include "core/io/clip_io.h"
#include "core/morph/clip_synthesis.h"
#include "core/morph/morph_decomposition.h"
#include "core/morph/morph_model.h"

namespace mm::app {

namespace {

int fail(const char* cmd, const Error& e, int code = kExitBadInput) {
  std::fprintf(stderr, "modemorph %s: %s\n", cmd, e.what().c_str());
  return code;
}

void printSummary(const MorphModel& model) {
  std::printf("model %s: %d frames at %g Hz, modes", model.manifest().name.c_str(), model.frameCount(), model.fps());
  const auto names = model.modeNames();
  const auto ranks = model.fullRanks();
  for (size_t k = 0; k < names.size(); ++k) std::printf(" %s=%d", names[k].c_str(), ranks[k]);
  std::printf(", %zu stored numbers\n", model.storedNumbers());
}

// --ranks on the command line: each rank within 1..full rank of its mode (the GUI's sliders clamp instead; a typed
// rank above the full rank is a mistake the user should hear about, not a silent change of the output).
Status checkRanks(const MorphModel& model, const std::vector<int>& ranks) {
  const auto names = model.modeNames();
  const auto full = model.fullRanks();
  if (ranks.size() != full.size()) return okStatus();  // setRanks names the expected count
  for (size_t k = 0; k < ranks.size(); ++k) {
    if (ranks[k] >= 1 && ranks[k] <= full[k]) continue;
    std::string msg = "--ranks: rank ";
    msg += std::to_string(ranks[k]);
    msg += " for mode '";
    msg += names[k];
    msg += "' is outside 1..";
    msg += std::to_string(full[k]);
    msg += " (its full rank is ";
    msg += std::to_string(full[k]);
    msg += ")";
    return makeError(msg);
  }
  return okStatus();
}

struct BuildArgs {
  std::string manifest, output, dataRoot, method = "st-hosvd", ranks;
  int hooiIterations = 50;
  double hooiTolerance = 1e-10;
  bool hooiOptionGiven = false;
  bool force = false;
  int threads = 0;
};

int runBuild(const BuildArgs& a) {
  auto method = parseDecompositionMethod(a.method);
  if (!method) return fail("build", makeError("--method: " + method.error().message), kExitUsage);
  if (*method == DecompositionMethod::kHooi && a.ranks.empty())
    return fail("build", makeError("--method hooi refines a truncated model: give --ranks"), kExitUsage);
  if (a.hooiOptionGiven && *method != DecompositionMethod::kHooi)
    return fail("build", makeError("--hooi-iterations and --hooi-tolerance need --method hooi"), kExitUsage);
  std::vector<int> ranks;
  if (!a.ranks.empty()) {
    auto r = parseRankList(a.ranks);
    if (!r) return fail("build", makeError("--" + r.error().message), kExitUsage);
    ranks = std::move(*r);
  }
  auto m = readManifest(a.manifest, dataRootOr(a.dataRoot));
  if (!m) return fail("build", m.error());
  auto model = buildMorphModel(*m, terminalProgress("building"), nullptr, a.threads);
  if (!model) return fail("build", model.error());
  printSummary(*model);
  if (const CompletionReport& c = model->completion(); c.missingCells > 0) {
    std::printf("%d missing cells estimated by low-rank completion (ranks", c.missingCells);
    for (int r : c.ranks) std::printf(" %d", r);
    std::printf("): %d iterations%s, last change %.2g, residual on observed entries %.3g\n", c.iterations,
                c.converged ? "" : " (iteration cap reached)", c.lastChange, c.residual);
  }
  const ModelErrors e = model->errors();
  std::printf("full-rank reconstruction (observed cells): E = %.3g degrees, mean %.3g cm, max %.3g cm\n", e.meanDegrees,
              e.meanCm, e.maxCm);
  if (!ranks.empty()) {
    DecompositionOptions o;
    o.method = *method;
    o.hooi.maxIterations = a.hooiIterations;
    o.hooi.fitChangeTolerance = a.hooiTolerance;
    HooiReport rep;
    if (Status s = applyDecomposition(*model, ranks, o, &rep); !s) return fail("build", s.error());
    const ModelErrors t = model->errors();
    std::printf("truncated by %s to", toString(*method));
    for (int r : model->fullRanks()) std::printf(" %d", r);
    std::printf(": %zu stored numbers, E = %.3g degrees, mean %.3g cm, max %.3g cm\n", model->storedNumbers(),
                t.meanDegrees, t.meanCm, t.maxCm);
    if (*method == DecompositionMethod::kHooi)
      std::printf("HOOI: %d sweeps, %s, fit %.6f -> %.6f\n", rep.iterations,
                  rep.converged ? "converged" : "stopped at --hooi-iterations", rep.fit.front(), rep.fit.back());
  }
  WriteOptions w;
  w.force = a.force;
  w.inputs = {a.manifest};
  if (Status s = model->save(a.output, w); !s) return fail("build", s.error(), kExitWriteFailed);
  std::printf("wrote %s\n", a.output.c_str());
  return kExitOk;
}

struct SynthArgs {
  std::string model, output, dataRoot, ranks, asfOut;
  std::map<std::string, std::string> weights;  // mode -> spec
  std::vector<std::string> extra;              // mode=spec
  bool force = false;
  std::string timing = "blended";
  double fps = 0.0;  // 0: the data set's source rate
  bool noPlantFeet = false;
};

// AMC carries no frame rate and every reader takes it as 120 Hz: another rate needs --fps and gets a warning.
constexpr double kAmcAssumedFps = 120.0;

int runSynth(SynthArgs a) {
  auto model = openModel(a.model, a.dataRoot, false);
  if (!model) return fail("synth", model.error());
  std::map<std::string, std::string> specs;
  for (const auto& [mode, spec] : a.weights)
    if (!spec.empty()) specs[mode] = spec;
  if (Status st = splitWeightAssignments(a.extra, specs); !st) return fail("synth", st.error(), kExitUsage);
  auto weights = modeWeights(model->manifest().modes, specs);
  if (!weights) return fail("synth", weights.error());
  const std::vector<Eigen::VectorXd>& w = *weights;
  if (!a.ranks.empty()) {
    std::vector<int> r;
    size_t s = 0;
    while (s < a.ranks.size()) {
      size_t e = a.ranks.find(',', s);
      if (e == std::string::npos) e = a.ranks.size();
      try {
        r.push_back(std::stoi(a.ranks.substr(s, e - s)));
      } catch (...) {
        return fail("synth", makeError("--ranks '" + a.ranks + "': expected integers separated by commas"), kExitUsage);
      }
      s = e + 1;
    }
    if (Status st = checkRanks(*model, r); !st) return fail("synth", st.error());
    if (Status st = model->setRanks(r); !st) return fail("synth", st.error());
  }
  ClipSynthesisOptions o;
  o.timing = a.timing == "reference" ? SynthesisTiming::kReference : SynthesisTiming::kBlended;
  o.fps = a.fps;
  o.plantFeet = !a.noPlantFeet;
  const bool amc = lowerExtension(a.output) == ".amc";
  const double rate = a.fps > 0.0 ? a.fps : model->sourceFps();
  if (amc && rate != kAmcAssumedFps) {
    if (a.fps <= 0.0)
      return fail("synth",
                  makeError(a.output +
                            ": AMC carries no frame rate and readers take it as 120 Hz; this data set's "
                            "rate is " +
                            std::to_string(rate) + " Hz: give --fps (or write BVH, which carries its rate)"),
                  kExitUsage);
    std::fprintf(stderr,
                 "modemorph synth: warning: %s is written at %g Hz, but AMC carries no rate and readers take it as "
                 "120 Hz\n",
                 a.output.c_str(), rate);
  }
  auto clip = synthesizeClip(*model, w, o);
  if (!clip) return fail("synth", clip.error());
  for (const std::string& note : clip->notes) std::fprintf(stderr, "modemorph synth: %s\n", note.c_str());
  WriteOptions opt;
  opt.force = a.force;
  opt.inputs = {a.model};
  if (Status st = exportClip(a.output, clip->skeleton, clip->motion, opt, a.asfOut); !st)
    return fail("synth", st.error(), kExitWriteFailed);
  std::printf("wrote %s: %d frames at %g Hz (%.3f s, %s timing)", a.output.c_str(), clip->motion.frameCount(),
              clip->motion.fps, clip->seconds, a.timing.c_str());
  if (clip->plantedSpans > 0)
    std::printf(", %d foot contacts planted (largest residual %.2f cm, root lowered up to %.1f cm)", clip->plantedSpans,
                clip->plantResidualCm, clip->rootLoweringCm);
  std::printf("\n");
  return kExitOk;
}

}  // namespace

void addModelCommands(CLI::App& app, CommandContext& ctx) {
  auto b = std::make_shared<BuildArgs>();
  CLI::App* build = app.add_subcommand("build", "Build a multi-mode model from a data-set manifest");
  build->add_option("manifest", b->manifest, "Manifest (.toml)")->required()->check(inputFile());
  build->add_option("-o,--output", b->output, "Model file to write (.mmm)")->required();
  build->add_option("--data", b->dataRoot, "Data root (default: $MODEMORPH_DATA or ../shared/mocap)");
  build->add_flag("--force", b->force, "Allow replacing an input file");
  build
      ->add_option("--threads", b->threads,
                   "Threads that load, preprocess and align the clips (default 0: one per hardware thread; "
                   "the model is the same for any count)")
      ->check(CLI::Range(0, 256));
  build->add_option("--method", b->method,
                    "With --ranks: st-hosvd (default, computed at the ranks), hosvd (lossless HOSVD truncated) or "
                    "hooi (st-hosvd refined by Tucker ALS); the truncated model is what the file stores");
  build->add_option("--ranks", b->ranks,
                    "Store a truncated model, one rank per mode (technical first), e.g. 20,40,5,2,4");
  auto* hi = build->add_option("--hooi-iterations", b->hooiIterations, "HOOI: at most this many sweeps (default 50)")
                 ->check(CLI::Range(1, 100000));
  auto* ht = build
                 ->add_option("--hooi-tolerance", b->hooiTolerance,
                              "HOOI: stop when the relative fit change is below this (default 1e-10)")
                 ->check(CLI::NonNegativeNumber);
  build->callback([b, hi, ht, &ctx] {
    b->hooiOptionGiven = hi->count() > 0 || ht->count() > 0;
    ctx.exitCode = runBuild(*b);
  });

  auto s = std::make_shared<SynthArgs>();
  CLI::App* synth = app.add_subcommand("synth", "Synthesise a clip from weights over the natural modes' labels");
  synth->add_option("model", s->model, "Model file (.mmm) or manifest (.toml)")->required()->check(inputFile());
  synth->add_option("--actor", s->weights["actor"], "Actor weights: mean | label | label:w,label:w");
  synth->add_option("--style", s->weights["style"], "Style weights");
  synth->add_option("--repetition", s->weights["repetition"], "Repetition weights");
  synth->add_option("--weights", s->extra, "Any mode: mode=label:w,... (repeatable)");
  synth->add_option("--ranks", s->ranks, "Truncation, one rank per mode (technical first), e.g. 20,40,5,2,4");
  synth->add_option("-o,--output", s->output, "Output clip (.amc or .bvh)")->required();
  synth->add_option("--asf", s->asfOut, "Also write the skeleton (ASF) for an AMC output");
  synth->add_option("--data", s->dataRoot, "Data root for a manifest");
  synth->add_flag("--force", s->force, "Allow replacing an input file");
  synth
      ->add_option("--timing", s->timing,
                   "blended (the cells' own timing blended with the weights: a halfway blend of a 2 s and a 3 s "
                   "take lasts 2.5 s) or reference (the reference take's timeline)")
      ->check(CLI::IsMember({"blended", "reference"}))
      ->capture_default_str();
  synth
      ->add_option("--fps", s->fps,
                   "Frame rate of the clip (default: the data set's source rate, 120 Hz for HDM05 and CMU)")
      ->check(CLI::Range(1.0, 1000.0));
  synth->add_flag("--no-plant-feet", s->noPlantFeet,
                  "Leave the feet as the blend gives them (default: each foot contact the cells vote for is pinned "
                  "to the floor with leg IK)");
  synth->callback([s, &ctx] { ctx.exitCode = runSynth(*s); });
}

}  // namespace mm::app
