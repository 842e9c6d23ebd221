// The plots of the paper's Figures 3-6 for one error table (`modemorph table --plot`, the report): PNG files
// named <data set>_fig3_data_mode.png, _fig4_frame_dof.png, _fig5_natural_modes.png, _fig6_pca.png.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/base/file_io.h"
#include "core/studies/error_table.h"

namespace mm::app {

inline constexpr const char* kErrorPlotNames[] = {"fig3_data_mode.png", "fig4_frame_dof.png", "fig5_natural_modes.png",
                                                  "fig6_pca.png"};

// File names (no folder) of the four plots, in figure order.
std::vector<std::string> errorPlotNames(const ErrorTable& table);

// Writes the four plots into `dir` (created if missing), each atomically.
Status writeErrorPlots(const ErrorTable& table, const std::filesystem::path& dir, const WriteOptions& write);

}  // namespace mm::app
