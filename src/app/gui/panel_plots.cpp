// Plots: the centre-of-mass acceleration of the selected cell's original clip with its flight phases shaded
// (paper Figure 1, drawn by core/plot/feature_plot.h and shown as a texture), and the per-frame reconstruction error
// of that cell under the current truncation, with the playback frame marked.
#include <imgui.h>

#include <cmath>
#include <limits>

#include "app/gui/com_plot.h"
#include "app/gui/model_view.h"
#include "app/gui/panels.h"

namespace mm::app {
void drawPlotsPanel(AppState& state) {
  ModelView& v = state.view;
  const MorphModel* model = v.model();
  if (!model) {
    ImGui::TextDisabled("no model yet");
    return;
  }
  const std::string preview = cellName(*model, v.selectedCell);
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 60.0f);
  if (ImGui::BeginCombo("clip", preview.c_str())) {
    for (int c = 0; c < model->cellCount(); ++c) {
      if (ImGui::Selectable(cellName(*model, c).c_str(), c == v.selectedCell)) v.selectedCell = c;
    }
    ImGui::EndCombo();
  }
  if (state.plots.cell != v.selectedCell)
    makeComPlot(state.plots, model->manifest(), v.selectedCell, cellName(*model, v.selectedCell));
  PlotsView& p = state.plots;
  ImGui::Text("Centre-of-mass acceleration (m/s^2), flight phases shaded");
  if (!p.error.empty()) {
    ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", p.error.c_str());
  } else if (p.comPlot.width > 0) {
    if (p.textureStale) {
      uploadTexture(p.comPlot, p.texture);
      p.textureStale = false;
    }
    const float w = ImGui::GetContentRegionAvail().x;
    const float h = w * static_cast<float>(p.comPlot.height) / static_cast<float>(p.comPlot.width);
    ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(p.texture)), ImVec2(w, h));
    ImGui::TextDisabled("%.2f s, %d flight phase(s) (original clip, x y z components)", p.duration, p.flightPhases);
  }
  ImGui::Spacing();
  ImGui::Text("Reconstruction error per frame (cm), current truncation");
  std::vector<float> xs(v.frameErrorCm.size());
  for (size_t i = 0; i < xs.size(); ++i) xs[i] = static_cast<float>(i);
  float mean = 0.0f;
  for (float e : v.frameErrorCm) mean += e;
  if (!v.frameErrorCm.empty()) mean /= static_cast<float>(v.frameErrorCm.size());
  char overlay[48];
  std::snprintf(overlay, sizeof overlay, "mean %.2f cm", static_cast<double>(mean));
  plotCurve("frame-error", xs, v.frameErrorCm, static_cast<float>(state.playback.frame()), 70.0f, overlay);
}

}  // namespace mm::app
