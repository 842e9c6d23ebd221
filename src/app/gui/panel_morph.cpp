// Morph panel: per natural mode a slider for each label's weight, interpolation or extrapolation, presets;
// overlay panel: which figures are drawn.
#include <imgui.h>

#include <cmath>

#include "app/gui/model_view.h"
#include "app/gui/panels.h"
#include "app/gui/scene_view.h"
#include "app/shared/clip_files.h"

namespace mm::app {
namespace {

void modeWeights(AppState& state, size_t m) {
  ModelView& v = state.view;
  const NaturalMode& mode = v.model()->manifest().modes[m];
  Eigen::VectorXd& w = v.weights[m];
  WeightMode& wm = v.weightModes[m];
  const int n = static_cast<int>(mode.labels.size());
  ImGui::PushID(static_cast<int>(m));
  ImGui::TextColored(ImVec4(0.98f, 0.84f, 0.18f, 1.0f), "%s", mode.name.c_str());
  ImGui::SameLine(110.0f);
  int interp = wm == WeightMode::kInterpolate ? 0 : 1;
  bool modeChanged = ImGui::RadioButton("interpolate", &interp, 0);
  ImGui::SameLine();
  modeChanged |= ImGui::RadioButton("extrapolate", &interp, 1);
  if (modeChanged) {
    wm = interp == 0 ? WeightMode::kInterpolate : WeightMode::kExtrapolate;
    if (wm == WeightMode::kInterpolate) {
      normalize(w);
      v.weightsChanged = true;
    }
  }
  const double lo = wm == WeightMode::kInterpolate ? 0.0 : -1.0;
  const double hi = wm == WeightMode::kInterpolate ? 1.0 : 2.0;
  for (int i = 0; i < n; ++i) {
    double value = w[i];
    ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 110.0f);
    if (ImGui::SliderScalar(mode.labels[static_cast<size_t>(i)].c_str(), ImGuiDataType_Double, &value, &lo, &hi,
                            "%.2f")) {
      setWeight(w, i, value, wm);
      v.weightsChanged = true;
    }
  }
  // Presets: the mean, one label, halfway between two. Their own ID scope: a preset button named like a label
  // must not share the ID of that label's slider (ImGui asserts when a click on the slider reaches the button).
  ImGui::PushID("presets");
  if (ImGui::SmallButton("mean")) {
    w = meanWeights(n);
    v.weightsChanged = true;
  }
  for (int i = 0; i < n; ++i) {
    ImGui::SameLine();
    if (ImGui::GetContentRegionAvail().x < 60.0f) ImGui::NewLine();
    if (ImGui::SmallButton(mode.labels[static_cast<size_t>(i)].c_str())) {
      w = oneHot(n, i);
      v.weightsChanged = true;
    }
  }
  if (n >= 2) {
    static constexpr const char* kHalfway = "halfway";
    ImGui::SameLine();
    if (ImGui::GetContentRegionAvail().x < 70.0f) ImGui::NewLine();
    if (ImGui::SmallButton(kHalfway)) ImGui::OpenPopup("halfway-popup");
    if (ImGui::BeginPopup("halfway-popup")) {
      for (int a = 0; a < n; ++a) {
        for (int b = a + 1; b < n; ++b) {
          const std::string item = mode.labels[static_cast<size_t>(a)] + " | " + mode.labels[static_cast<size_t>(b)];
          if (ImGui::Selectable(item.c_str())) {
            w = halfway(n, a, b);
            v.weightsChanged = true;
          }
        }
      }
      ImGui::EndPopup();
    }
  }
  ImGui::PopID();
  if (wm == WeightMode::kExtrapolate) ImGui::TextDisabled("sum of weights %.2f", w.sum());
  ImGui::PopID();
  ImGui::Spacing();
}

}  // namespace

void drawMorphPanel(AppState& state) {
  ModelView& v = state.view;
  if (!v.model()) {
    ImGui::TextDisabled("no model yet");
    return;
  }
  for (size_t m = 0; m < v.weights.size(); ++m) modeWeights(state, m);
}

void drawOverlayPanel(AppState& state) {
  ModelView& v = state.view;
  const MorphModel* model = v.model();
  if (!model) return;
  ImGui::Separator();
  ImGui::Text("Figures");
  colourSwatch(0.98f, 0.84f, 0.18f);
  ImGui::Checkbox("synthesized", &v.showSynthesized);
  ImGui::SameLine();
  ImGui::Checkbox("side by side", &state.options.sideBySide);
  ImGui::SameLine();
  ImGui::Checkbox("onion", &state.options.onionSkin);
  ImGui::SameLine();
  if (ImGui::Checkbox("trail", &state.options.trails)) v.weightsChanged = true;
  ImGui::SameLine();
  if (ImGui::Checkbox("flight", &state.options.markFlight)) v.weightsChanged = true;
  ImGui::Checkbox("originals it blends", &v.showBlended);
  if (!v.showBlended) return;
  const std::vector<int> cells = blendedCells(*model, v.weights);
  const Manifest& man = model->manifest();
  int k = 0;
  for (int cell : cells) {
    if (k >= kMaxOverlay) {
      ImGui::TextDisabled("... and %d more", static_cast<int>(cells.size()) - k);
      break;
    }
    const glm::vec3 c = originalColour(k);
    colourSwatch(c.r, c.g, c.b);
    double w = 1.0;
    const std::vector<int> at = cellLabels(man, cell);  // `cell` is the model's linear index
    for (size_t m = 0; m < v.weights.size(); ++m) w *= v.weights[m][at[m]];
    const std::string label = cellName(*model, cell);
    bool shown = v.showCell[static_cast<size_t>(cell)] != 0;
    ImGui::PushID(cell);
    if (ImGui::Checkbox(label.c_str(), &shown)) v.showCell[static_cast<size_t>(cell)] = shown ? 1 : 0;
    ImGui::SameLine();
    ImGui::TextDisabled("weight %.2f", w);
    ImGui::PopID();
    ++k;
  }
}

}  // namespace mm::app
