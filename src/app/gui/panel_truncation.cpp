// Truncation panel: a rank slider per mode, live re-truncation, mean errors, stored size and the
// error-versus-rank curve of each mode with the current rank marked (paper Figures 3-6).
#include <imgui.h>

#include <cmath>
#include <limits>

#include "app/gui/panels.h"

namespace mm::app {

void drawTruncationPanel(AppState& state) {
  ModelView& v = state.view;
  MorphModel* model = v.model();
  if (!model) {
    ImGui::TextDisabled("no model yet");
    return;
  }
  const std::vector<std::string> names = model->modeNames();
  const std::vector<int> full = model->fullRanks();
  const double original = static_cast<double>(model->frameCount()) * model->skeleton().dofCount() * model->cellCount();
  ImGui::Text("mean error  %.3f deg   %.2f cm  (max %.2f cm)", v.errors.meanDegrees, v.errors.meanCm, v.errors.maxCm);
  ImGui::Text("stored  %zu numbers  (%.1f %% of the %.0f data values)", v.storedNumbers,
              original > 0 ? 100.0 * static_cast<double>(v.storedNumbers) / original : 0.0, original);
  if (ImGui::SmallButton("full ranks")) {
    v.ranks = full;
    v.ranksChanged = true;
    v.errorsStale = true;
  }
  ImGui::Spacing();
  const bool haveCurves = v.built && v.built->curves.size() == names.size();
  for (size_t m = 0; m < names.size() && m < v.ranks.size(); ++m) {
    ImGui::PushID(static_cast<int>(m));
    const bool natural = static_cast<int>(m) >= model->firstNaturalMode();
    ImGui::TextColored(natural ? ImVec4(0.98f, 0.84f, 0.18f, 1) : ImVec4(0.6f, 0.8f, 1.0f, 1), "%s", names[m].c_str());
    ImGui::SameLine(90.0f);
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 60.0f);
    int r = v.ranks[m];
    if (ImGui::SliderInt("##rank", &r, 1, std::max(1, full[m]), "rank %d")) {
      v.ranks[m] = r;
      v.ranksChanged = true;
    }
    if (ImGui::IsItemDeactivatedAfterEdit()) v.errorsStale = true;
    ImGui::SameLine();
    ImGui::TextDisabled("/ %d", full[m]);
    if (haveCurves && !v.built->curves[m].ranks.empty()) {
      const RankCurve& c = v.built->curves[m];
      std::vector<float> xs(c.ranks.begin(), c.ranks.end());
      char overlay[64];
      std::snprintf(overlay, sizeof overlay, "error (cm) vs %s rank", names[m].c_str());
      plotCurve("curve", xs, c.meanCm, static_cast<float>(v.ranks[m]), 46.0f, overlay);
    }
    ImGui::PopID();
  }
  if (!haveCurves) ImGui::TextDisabled("error curves not measured");
}

}  // namespace mm::app
