// `modemorph report --out docs/results/ [--data ROOT] [--only SECTION,...] [--quick]`: regenerates every table
// and figure of docs/results.md (app/report/report.h).
#include <cstdio>
#include <memory>

#include "app/cli/commands.h"
#include "app/report/report.h"
#include "app/shared/model_open.h"

#ifndef MODEMORPH_SOURCE_DIR
#define MODEMORPH_SOURCE_DIR "."
#endif

namespace mm::app {
namespace {

struct ReportArgs {
  std::string out = "docs/results";
  std::string markdown;
  std::string dataRoot;
  std::string source = MODEMORPH_SOURCE_DIR;
  std::vector<std::string> only;
  bool quick = false;
  bool list = false;
};

int runReportCommand(const ReportArgs& a) {
  if (a.list) {
    for (const ReportSection& s : reportSections())
      std::printf("%-15s %s\n  writes: %s\n", s.name.c_str(), s.title.c_str(), s.writes.c_str());
    return 0;
  }
  ReportSettings s;
  s.outDir = a.out;
  s.markdown = a.markdown;
  s.dataRoot = dataRootOr(a.dataRoot);
  s.sourceDir = a.source;
  s.only = a.only;
  s.quick = a.quick;
  return runReport(s);
}

}  // namespace

void addReportCommand(CLI::App& app, CommandContext& ctx) {
  auto a = std::make_shared<ReportArgs>();
  CLI::App* c = app.add_subcommand("report", "Regenerate every table and figure of docs/results.md in one run");
  c->add_option("--out", a->out, "Folder for the figures and tables (results.md is written beside it)")
      ->capture_default_str();
  c->add_option("--md", a->markdown, "Where to write results.md (default: beside --out)");
  c->add_option("--data", a->dataRoot, "Data root (default: $MODEMORPH_DATA or ../shared/mocap)");
  c->add_option("--source", a->source, "The checkout with assets/datasets and tests/data")->capture_default_str();
  c->add_option("--only", a->only, "Sections to regenerate (the others keep their text), e.g. tables,blends")
      ->delimiter(',');
  c->add_flag("--quick", a->quick, "Small data sets and images (seconds): for tests and CI, not the real results");
  c->add_flag("--list", a->list, "List the sections and exit");
  c->callback([a, &ctx] { ctx.exitCode = runReportCommand(*a); });
}

}  // namespace mm::app
