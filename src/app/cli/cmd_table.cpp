// `modemorph table MANIFEST`: the paper's Tables 1-3 (errors of truncated modes) and the PCA comparison,
// as Markdown and CSV, with --plot the PNGs of Figures 3-6, with --alignment-md the alignment study
// (core/studies/alignment_study.h: key events spread over the aligned cells, linear against the manifest's).
#include <algorithm>
#include <cstdio>

#include "app/cli/commands.h"
#include "app/shared/exit_codes.h"
#include "app/shared/manifest_toml.h"
#include "app/shared/table_plots.h"
#include "app/shared/terminal_progress.h"
#include "core/dataset/data_root.h"
#include "core/studies/alignment_study.h"
#include "core/studies/error_table.h"

namespace mm::app {

namespace {

struct TableArgs {
  std::string manifest, markdown, csv, plotDir, dataRoot, alignmentMd, method = "hosvd";
  int hooiIterations = 50;
  double hooiTolerance = 1e-10;
  bool force = false;
};

int runTable(const TableArgs& a) {
  auto method = parseDecompositionMethod(a.method);
  if (!method) {
    std::fprintf(stderr, "modemorph table: --method: %s\n", method.error().message.c_str());
    return kExitUsage;
  }
  ErrorTableOptions options;
  options.decomposition.method = *method;
  options.decomposition.hooi.maxIterations = a.hooiIterations;
  options.decomposition.hooi.fitChangeTolerance = a.hooiTolerance;
  auto m = readManifest(a.manifest, a.dataRoot.empty() ? defaultDataRoot() : std::filesystem::path(a.dataRoot));
  if (!m) {
    std::fprintf(stderr, "modemorph table: %s\n", m.error().what().c_str());
    return kExitBadInput;
  }
  auto model = buildMorphModel(*m, terminalProgress("building"));
  if (!model) {
    std::fprintf(stderr, "modemorph table: %s\n", model.error().what().c_str());
    return kExitBadInput;
  }
  auto table = computeErrorTable(*model, terminalProgress("tables  "), options);
  if (!table) {
    std::fprintf(stderr, "modemorph table: %s\n", table.error().what().c_str());
    return kExitInternal;
  }
  WriteOptions w;
  w.force = a.force;
  w.inputs = {a.manifest};
  const std::string md = errorTableMarkdown(*table);
  if (a.markdown.empty()) std::fputs(md.c_str(), stdout);
  else if (Status s = writeFileAtomic(a.markdown, md, w); !s) {
    std::fprintf(stderr, "modemorph table: %s\n", s.error().what().c_str());
    return kExitWriteFailed;
  }
  if (!a.csv.empty())
    if (Status s = writeFileAtomic(a.csv, errorTableCsv(*table), w); !s) {
      std::fprintf(stderr, "modemorph table: %s\n", s.error().what().c_str());
      return kExitWriteFailed;
    }
  if (!a.plotDir.empty())
    if (Status s = writeErrorPlots(*table, a.plotDir, w); !s) {
      std::fprintf(stderr, "modemorph table: %s\n", s.error().what().c_str());
      return kExitWriteFailed;
    }
  if (!a.alignmentMd.empty()) {
    auto study = studyAlignment(*m, {1, 5, 10}, defaultAlignmentSearch(), terminalProgress("alignment"));
    if (!study) {
      std::fprintf(stderr, "modemorph table: %s\n", study.error().what().c_str());
      return kExitBadInput;
    }
    if (Status s = writeFileAtomic(a.alignmentMd, alignmentStudyMarkdown(*study), w); !s) {
      std::fprintf(stderr, "modemorph table: %s\n", s.error().what().c_str());
      return kExitWriteFailed;
    }
  }
  return kExitOk;
}

}  // namespace

void addTableCommand(CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<TableArgs>();
  CLI::App* c = app.add_subcommand("table", "Print the paper's Tables 1-3 and the PCA comparison for a data set");
  c->add_option("manifest", a->manifest, "Manifest (.toml)")->required()->check(inputFile());
  c->add_option("--md", a->markdown, "Write the Markdown here instead of standard output");
  c->add_option("--csv", a->csv, "Also write every row as CSV");
  c->add_option("--plot", a->plotDir, "Folder for the PNG plots (Figures 3-6)");
  c->add_option("--alignment-md", a->alignmentMd,
                "Also write the alignment study here: the spread of key events (hands, feet, head) over the aligned "
                "cells, linear normalisation against the manifest's alignment and DTW on other feature sets, and E at "
                "data-mode ranks 1, 5, 10");
  c->add_option("--data", a->dataRoot, "Data root (default: $MODEMORPH_DATA or ../shared/mocap)");
  c->add_flag("--force", a->force, "Allow replacing an input file");
  c->add_option("--method", a->method,
                "How each row's model is computed: hosvd (default: the lossless HOSVD truncated, the paper's), "
                "st-hosvd (computed at the row's ranks) or hooi (st-hosvd refined by Tucker ALS)");
  c->add_option("--hooi-iterations", a->hooiIterations, "HOOI: at most this many sweeps per row (default 50)")
      ->check(CLI::Range(1, 100000));
  c->add_option("--hooi-tolerance", a->hooiTolerance, "HOOI: relative fit change to stop at (default 1e-10)")
      ->check(CLI::NonNegativeNumber);
  c->callback([a, &ctx] { ctx.exitCode = runTable(*a); });
}

}  // namespace mm::app
