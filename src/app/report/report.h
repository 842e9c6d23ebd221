// `modemorph report`: regenerates every table and figure of docs/results.md from the data root in one run.
//
// The report is a list of sections (reportSections(), in the order of results.md). Each has a name (the key of
// `--only`), a title, a line saying what it writes, and a function that computes its results, writes its files
// into the output folder (each atomically, through ReportContext) and returns its Markdown: tables, image links,
// fixed prose, and for every figure the exact command that reproduces it and the data files it read.
// runReport() runs the chosen sections with progress on the terminal, then writes results.md: a generated
// header (command, git revision, data root and its INDEX.tsv, time taken) and each section between
// `<!-- section: NAME -->` markers, so a run with --only replaces those sections and keeps the others as they
// were. When a section fails, the run names it, goes on with the others and exits non-zero without touching
// results.md (files written by sections that succeeded are complete: every file is written atomically).
#pragma once

#include <filesystem>
#include <functional>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/morph/morph_model.h"
#include "core/plot/image.h"

namespace mm::app {

struct ReportSettings {
  std::filesystem::path outDir = "docs/results";
  std::filesystem::path markdown;   // results.md; empty: beside outDir (outDir/../results.md)
  std::filesystem::path dataRoot;   // the mocap folder
  std::filesystem::path sourceDir;  // the checkout: assets/datasets, tests/data and the git revision
  std::vector<std::string> only;    // section names; empty: all
  bool quick = false;               // small data sets and images (tests, CI): seconds, not minutes
};

// What a section produced.
struct SectionOutput {
  std::string markdown;               // body under the section's heading
  std::vector<std::string> files;     // written into outDir (names relative to it)
  std::vector<std::string> commands;  // each reproduces one figure or table on its own
  std::vector<std::string> data;      // data files read (relative to the data root, or to the checkout)
};

// What sections share: the settings, atomic writes into the output folder, relative links from results.md,
// and models built once per manifest.
class ReportContext {
 public:
  explicit ReportContext(ReportSettings settings);
  ~ReportContext();

  const ReportSettings& settings() const { return settings_; }
  bool quick() const { return settings_.quick; }
  std::filesystem::path markdownPath() const;

  // Writes into the output folder and records the file in `out`. A failed write sets writeFailed().
  Status writeText(const std::string& name, const std::string& content, SectionOutput& out);
  Status writeImage(const std::string& name, const Image& image, SectionOutput& out);
  // Records a file written by someone else (e.g. the plots of table_plots.h); `failed` marks a write failure.
  void recordWrite(const std::string& name, bool failed, SectionOutput& out);
  bool writeFailed() const { return writeFailed_; }
  void clearWriteFailed() { writeFailed_ = false; }

  // The link to a file of the output folder, relative to results.md ("results/x.png").
  std::string link(const std::string& name) const;
  // "![alt](results/x.png)".
  std::string image(const std::string& name, const std::string& alt) const;

  // A model built from a manifest (path relative to the checkout, e.g. "assets/datasets/hdm05-reach.toml"),
  // once per run; its progress goes to the terminal.
  Result<const MorphModel*> model(const std::string& manifest);
  // A model of its own (not shared), for studies that truncate it.
  Result<MorphModel> freshModel(const std::string& manifest) const;

  // The command prefix for reproducing commands ("./build/src/app/modemorph") and the data root as written in
  // them ("../shared/mocap" when it is the default).
  std::string cli() const { return "./build/src/app/modemorph"; }
  std::string dataArg() const;
  std::string outArg() const;  // the output folder as written in commands

 private:
  ReportSettings settings_;
  bool writeFailed_ = false;
  std::map<std::string, std::unique_ptr<MorphModel>> models_;
};

struct ReportSection {
  std::string name;    // --only key
  std::string title;   // heading in results.md
  std::string writes;  // what it writes, one line (for the terminal and --list)
  std::function<Result<SectionOutput>(ReportContext&)> run;
};

// Every section, in results.md order (the factories are in report_sections.h).
std::vector<ReportSection> reportSections();

// Runs the report; returns the exit code (exit_codes.h) after printing what failed.
int runReport(const ReportSettings& settings);

// Helpers for sections: a Markdown fenced block of shell commands, and a number with `digits` decimals.
std::string shellBlock(const std::vector<std::string>& commands);
std::string fixedNumber(double value, int digits);

}  // namespace mm::app
