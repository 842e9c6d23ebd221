// Report sections on the studies beyond the paper: sparse data sets completed by low-rank tensor
// completion (core/studies/holdout_study.h) and the comparison of decompositions (core/studies/decomposition_study.h,
// through app/shared/compare_job.h: the same work as `modemorph compare`).
//
// The seam: each study is one section here. Its run function builds the set's model (ctx.model, or
// ctx.freshModel when the study truncates it), calls the study, writes its tables (ctx.writeText, Markdown and
// CSV) and returns the Markdown with the command that reproduces it.
#include <cstdio>

#include "app/report/report_sections.h"
#include "app/shared/compare_job.h"
#include "app/shared/terminal_progress.h"
#include "core/studies/holdout_study.h"

namespace mm::app {
namespace {

std::string joined(const std::vector<double>& v) {
  std::string s;
  for (size_t i = 0; i < v.size(); ++i) {
    if (i) s += ",";
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v[i]);
    s += buf;
  }
  return s;
}

Result<SectionOutput> runDecomposition(ReportContext& ctx) {
  SectionOutput out;
  CompareSettings settings;
  if (ctx.quick()) {
    settings.study.sizeFractions = {0.1, 0.02};
    settings.study.targetDegrees = {2.0};
  }
  const std::vector<std::string> manifests =
      ctx.quick()
          ? std::vector<std::string>{"tests/data/app-tiny-reach.toml"}
          : std::vector<std::string>{"assets/datasets/hdm05-reach.toml", "assets/datasets/hdm05-reach-quat.toml",
                                     "assets/datasets/hdm05-classes.toml", "assets/datasets/hdm05-kick.toml",
                                     "assets/datasets/cmu-131-walks.toml"};
  CompareResults results;
  std::string command = ctx.cli() + " compare";
  for (const std::string& manifest : manifests) {
    auto model = ctx.freshModel(manifest);
    if (!model) return model.error();
    std::fprintf(stderr, "  comparing decompositions of %s\n", dataSetName(manifest).c_str());
    if (Status s = compareModel(*model, settings, terminalProgress("  comparing"), results); !s) return s.error();
    command += " " + manifest;
    out.data.push_back(manifest + " (" + std::to_string(model->manifest().cells.size()) + " clips)");
  }
  const std::string md = decompositionStudyMarkdown(results.studies);
  const std::string skating = blendStudyMarkdown(results.blends);
  if (Status s = ctx.writeText("decomposition.md", md, out); !s) return s.error();
  if (Status s = ctx.writeText("decomposition.csv", decompositionStudyCsv(results.studies), out); !s) return s.error();
  if (Status s = ctx.writeText("skating.md", skating, out); !s) return s.error();
  if (Status s = ctx.writeText("skating.csv", blendStudyCsv(results.blends), out); !s) return s.error();
  if (ctx.quick())
    command +=
        " --sizes " + joined(settings.study.sizeFractions) + " --targets " + joined(settings.study.targetDegrees);
  command += " --md " + ctx.outArg() + "/decomposition.md --csv " + ctx.outArg() + "/decomposition.csv --skating-md " +
             ctx.outArg() + "/skating.md --skating-csv " + ctx.outArg() + "/skating.csv";
  out.commands.push_back(command);
  out.markdown =
      "Truncated HOSVD, ST-HOSVD and HOOI at equal stored size (core + factors) and PCA beside them, "
      "the smallest model of each reaching a target error, Euler against quaternions on the same "
      "cells; then joint flips and foot skating of the originals and of blends (lossless and HOOI-"
      "truncated models). Tables as [Markdown](" +
      ctx.link("decomposition.md") + ") / [CSV](" + ctx.link("decomposition.csv") + "), synthesis as [Markdown](" +
      ctx.link("skating.md") + ") / [CSV](" + ctx.link("skating.csv") + ").\n\n" + md +
      "\n### Joint flips and foot skating of blends\n\n" + skating;
  return out;
}

// One holdout design on one set: the study, its Markdown and CSV, the command that reproduces them.
struct HoldoutDesign {
  std::string file;  // output stem, e.g. "sparse-reach-each"
  std::string args;  // the design's command-line options
  HoldoutOptions options;
};

Result<SectionOutput> runSparse(ReportContext& ctx) {
  SectionOutput out;
  const std::string manifest = ctx.quick() ? "tests/data/app-tiny-reach.toml" : "assets/datasets/hdm05-reach.toml";
  std::vector<HoldoutDesign> designs;
  if (ctx.quick()) {
    HoldoutDesign each{"sparse-each", " --cells 2", {}};
    each.options.maxCells = 2;
    designs.push_back(each);
  } else {
    designs.push_back({"sparse-reach-each", "", {}});
    HoldoutDesign tenth{"sparse-reach-10pct", " --fraction 0.1", {}};
    tenth.options.fraction = 0.1;
    designs.push_back(tenth);
    HoldoutDesign groups{"sparse-reach-groups", " --groups", {}};
    groups.options.groups = true;
    designs.push_back(groups);
  }
  auto model = ctx.model(manifest);
  if (!model) return model.error();
  out.data.push_back(manifest + " (" + std::to_string((*model)->manifest().cells.size()) + " clips)");
  std::string md =
      "Cells that exist are hidden, estimated by low-rank Tucker completion (alternating imputation with ST-HOSVD "
      "at the default completion ranks: full except 1 in the repetition mode) and compared with the real aligned "
      "clip, beside the baseline of averaging the same actor's other takes of the same style (falling back to the "
      "style's other actors when the actor has none left). E in degrees (the paper's measure), joint positions in "
      "cm.\n\n| design | hidden cells | completion E / cm | baseline E / cm | first guess E | completion better (E) |\n"
      "|---|---:|---:|---:|---:|---:|\n";
  for (const HoldoutDesign& d : designs) {
    std::fprintf(stderr, "  holdout %s\n", d.file.c_str());
    auto report = runHoldoutStudy(**model, d.options, terminalProgress("  completing"));
    if (!report) return report.error();
    if (Status s = ctx.writeText(d.file + ".md", holdoutMarkdown(*report), out); !s) return s.error();
    if (Status s = ctx.writeText(d.file + ".csv", holdoutCsv(*report), out); !s) return s.error();
    std::string cmd = ctx.cli() + " holdout " + manifest + " --data " + ctx.dataArg();
    cmd += d.args;
    cmd += " --md " + ctx.outArg() + "/" + d.file + ".md --csv " + ctx.outArg() + "/" + d.file + ".csv";
    out.commands.push_back(cmd);
    const HoldoutSummary& m = report->summary;
    char row[512];
    std::snprintf(row, sizeof row, "| %s ([table](%s)) | %d | %.2f / %.1f | %.2f / %.1f | %.2f | %d of %d |\n",
                  report->design.c_str(), ctx.link(d.file + ".md").c_str(), m.cells, m.completed.meanDegrees,
                  m.completed.meanCm, m.baseline.meanDegrees, m.baseline.meanCm, m.firstGuess.meanDegrees,
                  m.completionBetterDegrees, m.cells);
    md += row;
  }
  md +=
      "\nOn this data completion is a safe way to fill a missing take, not a better predictor than averaging the "
      "actor's other takes; with a whole actor+style pair hidden it is worse than the style's mean over the other "
      "actors. The per-cell tables give every hidden cell.\n";
  out.markdown = md;
  return out;
}

}  // namespace

ReportSection sparseSection() {
  return {"sparse", "Sparse data sets: hidden cells completed (beyond the paper)",
          "sparse-*.md/.csv: the error of each hidden cell against the real clip, beside averaging", runSparse};
}

ReportSection decompositionSection() {
  return {"decomposition", "Decompositions and representations compared (beyond the paper)",
          "decomposition.md/.csv (HOSVD, ST-HOSVD, HOOI, PCA; Euler against quaternions), skating.md/.csv",
          runDecomposition};
}

}  // namespace mm::app
