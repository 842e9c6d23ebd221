// Report sections on the studies beyond the paper (issue 9): sparse data sets completed by low-rank tensor
// completion (core/holdout_study.h) and the comparison of decompositions (core/decomposition_study.h, through
// app/compare_job.h: the same work as `modemorph compare`).
//
// The seam: each study is one section here. Its run function builds the set's model (ctx.model, or
// ctx.freshModel when the study truncates it), calls the study, writes its tables (ctx.writeText, Markdown and
// CSV) and returns the Markdown with the command that reproduces it. A study not merged yet says so.
#include "app/compare_job.h"
#include "app/report_sections.h"
#include "app/terminal_progress.h"

namespace mm::app {
namespace {

Result<SectionOutput> notYetMerged(const std::string& what, const std::string& header, const std::string& branch) {
  SectionOutput out;
  out.markdown = "**Not measured yet.** " + what + " is being written on branch `" + branch + "` (`" + header +
                 "`); this section of the report is its place, and fills when that branch is merged and wired in "
                 "`src/app/report_studies.cpp`.\n";
  return out;
}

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
      ctx.quick() ? std::vector<std::string>{"tests/data/app-tiny-reach.toml"}
                  : std::vector<std::string>{"assets/datasets/hdm05-reach.toml", "assets/datasets/hdm05-reach-quat.toml"};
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
    command += " --sizes " + joined(settings.study.sizeFractions) + " --targets " + joined(settings.study.targetDegrees);
  command += " --md " + ctx.outArg() + "/decomposition.md --csv " + ctx.outArg() + "/decomposition.csv --skating-md " +
             ctx.outArg() + "/skating.md --skating-csv " + ctx.outArg() + "/skating.csv";
  out.commands.push_back(command);
  out.markdown = "Truncated HOSVD, ST-HOSVD and HOOI at equal stored size (core + factors) and PCA beside them, "
                 "the smallest model of each reaching a target error, Euler against quaternions on the same "
                 "cells; then joint flips and foot skating of the originals and of blends (lossless and HOOI-"
                 "truncated models). Tables as [Markdown](" + ctx.link("decomposition.md") + ") / [CSV](" +
                 ctx.link("decomposition.csv") + "), synthesis as [Markdown](" + ctx.link("skating.md") + ") / [CSV](" +
                 ctx.link("skating.csv") + ").\n\n" + md + "\n### Joint flips and foot skating of blends\n\n" + skating;
  return out;
}

}  // namespace

ReportSection sparseSection() {
  return {"sparse", "Sparse data sets: hidden cells completed (beyond the paper)",
          "the error of each hidden cell against the real clip, beside averaging (pending: branch sparse)",
          [](ReportContext&) {
            return notYetMerged("Low-rank completion of missing cells, checked on hidden real cells",
                                "core/holdout_study.h", "sparse");
          }};
}

ReportSection decompositionSection() {
  return {"decomposition", "Decompositions and representations compared (beyond the paper)",
          "decomposition.md/.csv (HOSVD, ST-HOSVD, HOOI, PCA; Euler against quaternions), skating.md/.csv",
          runDecomposition};
}

}  // namespace mm::app
