// `modemorph compare MANIFEST...`: truncated HOSVD, ST-HOSVD and HOOI at equal stored size and against PCA at
// equal error (decomposition_study.h), Euler against quaternion for sets given in both representations, and the
// joint flips and foot skating of originals and blends (blend_study.h). Markdown to standard output or --md, CSV
// with --csv; the synthesis tables with --skating-md / --skating-csv. Every file is written atomically.
#include <cstdio>

#include "app/cli/commands.h"
#include "app/shared/compare_job.h"
#include "app/shared/exit_codes.h"
#include "app/shared/manifest_toml.h"
#include "app/shared/terminal_progress.h"
#include "core/dataset/data_root.h"
#include "core/morph/morph_decomposition.h"
#include "core/studies/alignment_study.h"
#include "core/studies/blend_study.h"
#include "core/studies/decomposition_study.h"

namespace mm::app {

namespace {

struct CompareArgs {
  std::vector<std::string> manifests;
  std::string markdown, csv, skatingMarkdown, skatingCsv, alignmentMarkdown, dataRoot, sizes, targets;
  int hooiIterations = 50;
  double hooiTolerance = 1e-8;
  double flipDegrees = kFlipDegreesPerFrame;
  double contactHeightCm = 100.0 * kContactHeightMetres;
  double contactSpeedCm = 100.0 * kContactVerticalSpeedMetres;
  double blendSize = 0.05;
  bool quiet = false, force = false;
};

int fail(const Error& e, int code) {
  std::fprintf(stderr, "modemorph compare: %s\n", e.what().c_str());
  return code;
}

Result<std::vector<double>> parseNumbers(const std::string& text, const char* option, double lo, double hi) {
  std::vector<double> out;
  size_t s = 0;
  while (s <= text.size()) {
    size_t e = text.find(',', s);
    if (e == std::string::npos) e = text.size();
    const std::string item = text.substr(s, e - s);
    size_t used = 0;
    double v = 0;
    try {
      v = std::stod(item, &used);
    } catch (...) {
      used = 0;
    }
    if (used == 0 || used != item.size() || !(v > lo) || !(v <= hi)) {
      std::string msg = std::string(option) + " '" + text + "': expected numbers in (";
      msg += std::to_string(lo) + ", " + std::to_string(hi) + "] separated by commas";
      return makeError(msg);
    }
    out.push_back(v);
    s = e + 1;
  }
  return out;
}

Status writeOut(const std::string& path, const std::string& text, const WriteOptions& w) {
  if (path.empty()) return okStatus();
  return writeFileAtomic(path, text, w);
}

int runCompare(const CompareArgs& a) {
  StudyOptions so;
  if (!a.sizes.empty()) {
    auto v = parseNumbers(a.sizes, "--sizes", 0.0, 1.0);
    if (!v) return fail(v.error(), kExitUsage);
    so.sizeFractions = *v;
  }
  if (!a.targets.empty()) {
    auto v = parseNumbers(a.targets, "--targets", 0.0, 180.0);
    if (!v) return fail(v.error(), kExitUsage);
    so.targetDegrees = *v;
  }
  so.hooi.maxIterations = a.hooiIterations;
  so.hooi.fitChangeTolerance = a.hooiTolerance;
  BlendStudyOptions bo;
  bo.flipDegrees = a.flipDegrees;
  bo.skating.contactHeightMetres = a.contactHeightCm / 100.0;
  bo.skating.contactVerticalSpeed = a.contactSpeedCm / 100.0;
  const std::filesystem::path root = a.dataRoot.empty() ? defaultDataRoot() : std::filesystem::path(a.dataRoot);

  CompareSettings settings{so, bo, a.blendSize};
  CompareResults results;
  std::string alignment;  // --alignment-md: the alignment study of each set
  for (const std::string& file : a.manifests) {
    auto m = readManifest(file, root);
    if (!m) return fail(m.error(), kExitBadInput);
    auto model = buildMorphModel(*m, a.quiet ? ProgressFn{} : terminalProgress("building"));
    if (!model) return fail(model.error(), kExitBadInput);
    if (Status s = compareModel(*model, settings, a.quiet ? ProgressFn{} : terminalProgress("comparing"), results); !s)
      return fail(s.error(), kExitInternal);
    if (!a.alignmentMarkdown.empty()) {
      auto st = studyAlignment(*m, {1, 5, 10}, defaultAlignmentSearch(),
                               a.quiet ? ProgressFn{} : terminalProgress("alignment study"));
      if (!st) return fail(st.error(), kExitBadInput);
      alignment += alignmentStudyMarkdown(*st) + "\n";
    }
    if (!a.quiet) std::fprintf(stderr, "compared %s\n", file.c_str());
  }
  const std::vector<DataSetStudy>& studies = results.studies;
  const std::vector<BlendStudy>& blends = results.blends;

  WriteOptions w;
  w.force = a.force;
  w.inputs = {a.manifests.begin(), a.manifests.end()};
  // The exact command, for the files' headers.
  std::string cmd = "modemorph compare";
  for (const std::string& f : a.manifests) {
    cmd += ' ';
    cmd += f;
  }
  for (const auto& [flag, value] : {std::pair<const char*, std::string>{"--sizes", a.sizes}, {"--targets", a.targets}})
    if (!value.empty()) {
      cmd += ' ';
      cmd += flag;
      cmd += ' ';
      cmd += value;
    }
  char opts[256];
  std::snprintf(opts, sizeof opts,
                " --hooi-iterations %d --hooi-tolerance %g --blend-size %g --flip-degrees %g "
                "--contact-height %g --contact-speed %g",
                a.hooiIterations, a.hooiTolerance, a.blendSize, a.flipDegrees, a.contactHeightCm, a.contactSpeedCm);
  cmd += opts;
  std::string header = "Made from the real clips by\n\n```sh\n";
  header += cmd;
  header += "\n```\n\n";
  const std::string md = "# Truncated HOSVD, ST-HOSVD and HOOI; the model against PCA; Euler against quaternion\n\n" +
                         header + decompositionStudyMarkdown(studies);
  if (a.markdown.empty()) std::fputs(md.c_str(), stdout);
  const std::pair<const std::string*, std::string> outputs[] = {
      {&a.markdown, a.markdown.empty() ? std::string() : md},
      {&a.csv, a.csv.empty() ? std::string() : decompositionStudyCsv(studies)},
      {&a.skatingMarkdown, a.skatingMarkdown.empty() ? std::string()
                                                     : "# Joint flips and foot skating of originals and blends\n\n" +
                                                           header + blendStudyMarkdown(blends)},
      {&a.skatingCsv, a.skatingCsv.empty() ? std::string() : blendStudyCsv(blends)},
      {&a.alignmentMarkdown, a.alignmentMarkdown.empty()
                                 ? std::string()
                                 : "# Time alignment measured by key events\n\n" + header + alignment}};
  for (const auto& [path, text] : outputs) {
    if (Status s = writeOut(*path, text, w); !s) return fail(s.error(), kExitWriteFailed);
    if (!path->empty()) std::printf("wrote %s\n", path->c_str());
  }
  return kExitOk;
}

}  // namespace

void addCompareCommand(CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<CompareArgs>();
  CLI::App* c = app.add_subcommand(
      "compare",
      "Truncated HOSVD, ST-HOSVD and HOOI at equal size, against PCA at equal error; flips and foot skating");
  c->add_option("manifests", a->manifests, "Manifests (.toml)")->required()->check(inputFile());
  c->add_option("--md", a->markdown, "Write the decomposition tables (Markdown) here instead of standard output");
  c->add_option("--csv", a->csv, "Write every decomposition row as CSV");
  c->add_option("--skating-md", a->skatingMarkdown, "Write the flip and foot-skating tables (Markdown)");
  c->add_option("--skating-csv", a->skatingCsv, "Write the flip and foot-skating rows as CSV");
  c->add_option("--alignment-md", a->alignmentMarkdown,
                "Write the alignment study of each set (Markdown): key events spread over the aligned cells for no "
                "alignment, linear, the paper's and the candidate alignments, with E at data-mode ranks 1, 5, 10");
  c->add_option("--sizes", a->sizes,
                "Stored-size budgets as shares of the raw clip numbers (default 0.3,0.1,0.05,0.02,0.01)");
  c->add_option("--targets", a->targets, "Target errors E in degrees (default 0.5,1,2,4)");
  c->add_option("--hooi-iterations", a->hooiIterations, "HOOI: at most this many sweeps (default 50)")
      ->check(CLI::Range(1, 100000));
  c->add_option("--hooi-tolerance", a->hooiTolerance, "HOOI: relative fit change to stop at (default 1e-8)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--blend-size", a->blendSize,
                "Budget of the truncated (HOOI) model whose blends are measured too (default 0.05)")
      ->check(CLI::Range(1e-6, 1.0));
  c->add_option("--flip-degrees", a->flipDegrees, "A joint turning more than this in one frame is a flip (default 45)")
      ->check(CLI::PositiveNumber);
  c->add_option("--contact-height", a->contactHeightCm, "Foot contact: cm above the point's floor level (default 4)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--contact-speed", a->contactSpeedCm, "Foot contact: vertical speed at most, cm/s (default 10)")
      ->check(CLI::NonNegativeNumber);
  c->add_option("--data", a->dataRoot, "Data root (default: $MODEMORPH_DATA or ../shared/mocap)");
  c->add_flag("-q,--quiet", a->quiet, "No progress on the terminal");
  c->add_flag("--force", a->force, "Allow replacing an input file");
  c->callback([a, &ctx] { ctx.exitCode = runCompare(*a); });
}

}  // namespace mm::app
