// `modemorph holdout MANIFEST`: hides cells that exist, estimates them by low-rank tensor completion and compares
// them with their real clips and with the same actor's mean take of the style (core/studies/holdout_study.h).
#include <cstdio>

#include "app/cli/commands.h"
#include "app/shared/exit_codes.h"
#include "app/shared/manifest_toml.h"
#include "app/shared/terminal_progress.h"
#include "core/dataset/data_root.h"
#include "core/studies/holdout_study.h"

namespace mm::app {

namespace {

struct HoldoutArgs {
  std::string manifest, markdown, csv, dataRoot, ranks;
  int hide = 1, trials = 5, maxCells = 0, maxIterations = 0;
  double fraction = 0.0, tolerance = 0.0;
  unsigned long long seed = 1;
  bool force = false, groups = false, center = false;
};

int failHoldout(const Error& e, int code) {
  std::fprintf(stderr, "modemorph holdout: %s\n", e.what().c_str());
  return code;
}

Result<std::vector<int>> parseRanks(const std::string& s) {
  std::vector<int> r;
  size_t p = 0;
  while (p < s.size()) {
    size_t e = s.find(',', p);
    if (e == std::string::npos) e = s.size();
    const std::string part = s.substr(p, e - p);
    int v = 0;
    if (std::sscanf(part.c_str(), "%d", &v) != 1 || v < 1 || part.find_first_not_of("0123456789") != std::string::npos)
      return makeError("--ranks '" + s + "': expected positive integers separated by commas");
    r.push_back(v);
    p = e + 1;
  }
  return r;
}

int runHoldout(const HoldoutArgs& a) {
  HoldoutOptions o;
  if (!a.ranks.empty()) {
    auto r = parseRanks(a.ranks);
    if (!r) return failHoldout(r.error(), kExitUsage);
    o.completion.ranks = *r;
  }
  auto m = readManifest(a.manifest, a.dataRoot.empty() ? defaultDataRoot() : std::filesystem::path(a.dataRoot));
  if (!m) return failHoldout(m.error(), kExitBadInput);
  if (a.ranks.empty()) o.completion.ranks = m->completion.ranks;
  o.completion.tolerance = a.tolerance > 0.0 ? a.tolerance : m->completion.tolerance;
  o.completion.maxIterations = a.maxIterations > 0 ? a.maxIterations : m->completion.maxIterations;
  o.hide = a.hide;
  o.fraction = a.fraction;
  o.trials = a.trials;
  o.maxCells = a.maxCells;
  o.seed = a.seed;
  o.groups = a.groups;
  o.completion.center = a.center || m->completion.center;
  auto report = runHoldoutStudy(*m, o, terminalProgress("holdout"));
  if (!report) return failHoldout(report.error(), kExitBadInput);
  WriteOptions w;
  w.force = a.force;
  w.inputs = {a.manifest};
  const std::string md = holdoutMarkdown(*report);
  if (a.markdown.empty()) std::fputs(md.c_str(), stdout);
  else if (Status s = writeFileAtomic(a.markdown, md, w); !s) return failHoldout(s.error(), kExitWriteFailed);
  if (!a.csv.empty())
    if (Status s = writeFileAtomic(a.csv, holdoutCsv(*report), w); !s) return failHoldout(s.error(), kExitWriteFailed);
  const HoldoutSummary& s = report->summary;
  std::printf(
      "holdout %s: %d hidden cells; E completion %.2f, baseline %.2f degrees; joints %.2f / %.2f cm; "
      "completion better in %d (E) / %d (cm)\n",
      report->dataSet.c_str(), s.cells, s.completed.meanDegrees, s.baseline.meanDegrees, s.completed.meanCm,
      s.baseline.meanCm, s.completionBetterDegrees, s.completionBetterCm);
  return kExitOk;
}

}  // namespace

void addHoldoutCommand(CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<HoldoutArgs>();
  CLI::App* c = app.add_subcommand("holdout",
                                   "Hide existing cells, estimate them by tensor completion and compare "
                                   "with the real clips and with averaging the actor's other takes");
  c->add_option("manifest", a->manifest, "Manifest (.toml)")->required()->check(inputFile());
  auto* hide =
      c->add_option("--hide", a->hide, "Cells hidden at once (1: each cell in turn)")->check(CLI::Range(1, 4096));
  c->add_option("--fraction", a->fraction, "Hide this share of the cells at once (0 < F < 1)")
      ->check(CLI::Range(0.0, 1.0))
      ->excludes(hide);
  c->add_flag("--groups", a->groups, "Hide every take of one actor+style group at once, each group in turn")
      ->excludes(hide);
  c->add_flag("--center", a->center, "Complete the deviations from the mean visible clip");
  c->add_option("--trials", a->trials, "Random draws when hiding several cells")
      ->check(CLI::Range(1, 10000))
      ->capture_default_str();
  c->add_option("--cells", a->maxCells, "One at a time: only the first N cells (0: all)")->check(CLI::Range(0, 4096));
  c->add_option("--seed", a->seed, "Seed of the random draws")->capture_default_str();
  c->add_option("--ranks", a->ranks,
                "Completion ranks: one per natural mode, or frames,dofs,natural... "
                "(default: the manifest's [completion], else full ranks but 1 for the last natural mode)");
  c->add_option("--tolerance", a->tolerance, "Stop when the imputed entries change by less than this (relative)")
      ->check(CLI::PositiveNumber);
  c->add_option("--max-iterations", a->maxIterations, "Iteration cap of the completion")->check(CLI::Range(1, 100000));
  c->add_option("--md", a->markdown, "Write the Markdown here instead of standard output");
  c->add_option("--csv", a->csv, "Also write one CSV line per hidden cell");
  c->add_option("--data", a->dataRoot, "Data root (default: $MODEMORPH_DATA or ../shared/mocap)");
  c->add_flag("--force", a->force, "Allow replacing an input file");
  c->callback([a, &ctx] { ctx.exitCode = runHoldout(*a); });
}

}  // namespace mm::app
