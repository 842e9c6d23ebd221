#include "app/shared/table_plots.h"

#include <algorithm>

#include "core/plot/line_plot.h"
#include "render/png.h"

namespace mm::app {
namespace {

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

}  // namespace

Status writeErrorPlots(const ErrorTable& t, const std::filesystem::path& dir, const WriteOptions& w) {
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  const std::string set = t.dataSet;
  LinePlot f3{set + ": truncated data mode",
              "size of the data mode",
              "mean error (degrees)",
              {series(t, "data", "data", 0, "data mode", 0)}};
  LinePlot f4{set + ": truncated frame and DOF modes",
              "size of the mode",
              "mean error (degrees)",
              {series(t, "dof", "frame-dof", 1, "DOF mode", 0), series(t, "frame", "frame-dof", 0, "frame mode", 1)}};
  LinePlot f5{set + ": truncated natural modes", "size of the mode", "mean error (degrees)", {}};
  int k = 0;
  const auto rows = t.rows;
  std::vector<std::string> natural;
  for (const ErrorRow& r : rows)
    if (r.arrangement == "frame-dof" && r.mode != "frame" && r.mode != "dof" && r.mode != "frame+dof" &&
        std::find(natural.begin(), natural.end(), r.mode) == natural.end())
      natural.push_back(r.mode);
  for (size_t i = 0; i < natural.size(); ++i)
    f5.series.push_back(series(t, natural[i], "frame-dof", static_cast<int>(2 + i), natural[i], k++));
  PlotSeries pca = series(t, "pca", "", 0, "PCA", 1);
  LinePlot f6{set + ": multi-linear model against PCA",
              "DOF mode size / principal components",
              "mean error (degrees)",
              {series(t, "dof", "frame-dof", 1, "multi-mode model", 0), pca}};
  const LinePlot* plots[] = {&f3, &f4, &f5, &f6};
  const std::vector<std::string> names = errorPlotNames(t);
  for (size_t i = 0; i < names.size(); ++i)
    if (Status s = render::writePng(dir / names[i], drawLinePlot(*plots[i]), w); !s) return s;
  return okStatus();
}

std::vector<std::string> errorPlotNames(const ErrorTable& t) {
  std::vector<std::string> out;
  for (const char* name : kErrorPlotNames) out.push_back(t.dataSet + "_" + name);
  return out;
}

}  // namespace mm::app
