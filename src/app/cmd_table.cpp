// `modemorph table MANIFEST`: the paper's Tables 1-3 (errors of truncated modes) and the PCA comparison,
// as Markdown and CSV, with --plot the PNGs of Figures 3-6.
#include <algorithm>
#include <cstdio>

#include "app/commands.h"
#include "app/exit_codes.h"
#include "app/manifest_toml.h"
#include "app/terminal_progress.h"
#include "core/data_root.h"
#include "core/error_table.h"
#include "core/line_plot.h"
#include "render/png.h"

namespace mm::app {

namespace {

struct TableArgs {
  std::string manifest, markdown, csv, plotDir, dataRoot;
  bool force = false;
};

PlotSeries series(const ErrorTable& t, const std::string& mode, const std::string& arr, int rankIndex,
                  const std::string& name, int colour) {
  PlotSeries s;
  s.name = name;
  s.colour = seriesColour(colour);
  for (const ErrorRow* r : t.section(mode, arr)) {
    s.x.push_back(r->ranks[static_cast<size_t>(rankIndex)]);
    s.y.push_back(r->errors.meanDegrees);
  }
  return s;
}

Status writePlots(const ErrorTable& t, const std::filesystem::path& dir, const WriteOptions& w) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string set = t.dataSet;
  LinePlot f3{set + ": truncated data mode", "size of the data mode", "mean error (degrees)",
              {series(t, "data", "data", 0, "data mode", 0)}};
  LinePlot f4{set + ": truncated frame and DOF modes", "size of the mode", "mean error (degrees)",
              {series(t, "dof", "frame-dof", 1, "DOF mode", 0), series(t, "frame", "frame-dof", 0, "frame mode", 1)}};
  LinePlot f5{set + ": truncated natural modes", "size of the mode", "mean error (degrees)", {}};
  int k = 0;
  const auto rows = t.rows;
  std::vector<std::string> natural;
  for (const ErrorRow& r : rows)
    if (r.arrangement == "frame-dof" && r.mode != "frame" && r.mode != "dof" &&
        std::find(natural.begin(), natural.end(), r.mode) == natural.end())
      natural.push_back(r.mode);
  for (size_t i = 0; i < natural.size(); ++i)
    f5.series.push_back(series(t, natural[i], "frame-dof", static_cast<int>(2 + i), natural[i], k++));
  PlotSeries pca = series(t, "pca", "", 0, "PCA", 1);
  LinePlot f6{set + ": multi-linear model against PCA", "DOF mode size / principal components", "mean error (degrees)",
              {series(t, "dof", "frame-dof", 1, "multi-mode model", 0), pca}};
  const std::pair<const char*, const LinePlot*> plots[] = {
      {"fig3_data_mode.png", &f3}, {"fig4_frame_dof.png", &f4}, {"fig5_natural_modes.png", &f5}, {"fig6_pca.png", &f6}};
  for (const auto& [name, plot] : plots)
    if (Status s = render::writePng(dir / (set + "_" + name), drawLinePlot(*plot), w); !s) return s;
  return okStatus();
}

int runTable(const TableArgs& a) {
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
  auto table = computeErrorTable(*model, terminalProgress("tables  "));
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
    if (Status s = writePlots(*table, a.plotDir, w); !s) {
      std::fprintf(stderr, "modemorph table: %s\n", s.error().what().c_str());
      return kExitWriteFailed;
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
  c->add_option("--data", a->dataRoot, "Data root (default: $MODEMORPH_DATA or ../shared/mocap)");
  c->add_flag("--force", a->force, "Allow replacing an input file");
  c->callback([a, &ctx] { ctx.exitCode = runTable(*a); });
}

}  // namespace mm::app
