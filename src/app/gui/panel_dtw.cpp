// DTW inspector: two clips, features and weights, the cost matrix with the warping path as a texture, and a
// scrubber along the path while both clips play in sync in the 3D view (paper Figure 2, interactive).
#include <imgui.h>
#include <imgui_stdlib.h>

#include <algorithm>
#include <cmath>

#include "app/gui/model_view.h"
#include "app/gui/panels.h"

namespace mm::app {
namespace {

bool cellCombo(const char* label, const MorphModel& model, int& cell) {
  bool changed = false;
  const std::string preview = cellName(model, cell);
  if (ImGui::BeginCombo(label, preview.c_str())) {
    for (int c = 0; c < model.cellCount(); ++c) {
      if (ImGui::Selectable(cellName(model, c).c_str(), c == cell)) {
        cell = c;
        changed = true;
      }
    }
    ImGui::EndCombo();
  }
  return changed;
}

// The two clips, the features and the method; any change asks for a new computation.
void drawDtwSettings(DtwView& d, const MorphModel& model) {
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 80.0f);
  d.requested |= cellCombo("clip A", model, d.cellA);
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 80.0f);
  d.requested |= cellCombo("clip B", model, d.cellB);
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 80.0f);
  d.requested |= ImGui::InputText("features", &d.features, ImGuiInputTextFlags_EnterReturnsTrue);
  if (ImGui::IsItemHovered()) ImGui::SetTooltip("name[:weight],...  e.g. com_acc,feet_acc:2,hands_acc");
  ImGui::SetNextItemWidth(120.0f);
  if (ImGui::SliderInt("window", &d.window, 1, 16)) d.requested = true;
  ImGui::SameLine();
  d.requested |= ImGui::Checkbox("IMDTW", &d.multiscale);
  ImGui::SameLine();
  if (ImGui::Button("compute") || (!d.computed && !d.pending && !d.requested && d.error.empty())) d.requested = true;
}

// The computation runs on the worker (pollDtwJob); the last result stays on screen meanwhile.
void drawDtwProgress(AppState& state) {
  DtwView& d = state.dtw;
  if (!d.pending && !d.requested) return;
  const std::string stage = "DTW: " + state.dtwJob.stage();
  ImGui::ProgressBar(static_cast<float>(state.dtwJob.progress()), ImVec2(ImGui::GetContentRegionAvail().x - 70.0f, 0),
                     stage.c_str());
  ImGui::SameLine();
  if (ImGui::Button("cancel##dtw")) {
    d.requested = false;
    state.dtwJob.cancel();
  }
}

// Click on the matrix: jump to the path step nearest to the clicked cell.
void dtwJumpToClickedStep(DtwView& d, const ImVec2& p0, const ImVec2& size) {
  const ImVec2 m = ImGui::GetMousePos();
  const double ci = (m.y - p0.y) / size.y * d.a->motion.frameCount();
  const double cj = (m.x - p0.x) / size.x * d.b->motion.frameCount();
  double best = 1e30;
  for (size_t k = 0; k < d.path.size(); ++k) {
    const double e = std::hypot(d.path[k][0] - ci, d.path[k][1] - cj);
    if (e < best) {
      best = e;
      d.pathPosition = static_cast<double>(k);
    }
  }
}

// The matrix (rows = frames of A, down; columns = frames of B, right) with the current path step circled;
// returns that step.
size_t drawDtwMatrix(DtwView& d) {
  if (d.textureStale) {
    uploadTexture(d.image, d.texture);
    d.textureStale = false;
  }
  const float avail = ImGui::GetContentRegionAvail().x;
  const float scale = std::min(avail / static_cast<float>(d.image.width), 300.0f / static_cast<float>(d.image.height));
  const ImVec2 size(static_cast<float>(d.image.width) * scale, static_cast<float>(d.image.height) * scale);
  const ImVec2 p0 = ImGui::GetCursorScreenPos();
  ImGui::Image(reinterpret_cast<ImTextureID>(static_cast<intptr_t>(d.texture)), size);
  const size_t last = d.path.size() - 1;
  if (ImGui::IsItemHovered() && ImGui::IsMouseDown(ImGuiMouseButton_Left)) dtwJumpToClickedStep(d, p0, size);
  const size_t k = std::min(last, static_cast<size_t>(d.pathPosition));
  const float framesA = static_cast<float>(d.a->motion.frameCount());
  const float framesB = static_cast<float>(d.b->motion.frameCount());
  const ImVec2 c(p0.x + (static_cast<float>(d.path[k][1]) + 0.5f) / framesB * size.x,
                 p0.y + (static_cast<float>(d.path[k][0]) + 0.5f) / framesA * size.y);
  ImGui::GetWindowDrawList()->AddCircle(c, 6.0f, IM_COL32(255, 230, 40, 255), 16, 2.0f);
  return k;
}

// Scrubbing along the path, or playing it; both clips follow in the 3D view.
void drawDtwScrubber(DtwView& d, double speed) {
  const size_t last = d.path.size() - 1;
  float pos = static_cast<float>(d.pathPosition);
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 120.0f);
  if (ImGui::SliderFloat("##path", &pos, 0.0f, static_cast<float>(last), "step %.0f")) {
    d.pathPosition = pos;
    d.playing = false;
  }
  ImGui::SameLine();
  ImGui::Checkbox("play", &d.playing);
  ImGui::SameLine();
  ImGui::Checkbox("3D", &d.showInScene);
  if (d.playing) {
    // The path advances at the rate of clip A's frames, one real second per second.
    d.pathPosition += static_cast<double>(ImGui::GetIO().DeltaTime) * d.a->motion.fps * speed;
    if (d.pathPosition > static_cast<double>(last)) d.pathPosition = 0.0;
  }
}

// The two frames of path step k, with the colours of the two clips in the 3D view.
void drawDtwFrameLabels(const DtwView& d, size_t k) {
  ImGui::Text("A frame %d  <->  B frame %d", d.path[k][0], d.path[k][1]);
  ImGui::SameLine();
  colourSwatch(0.86f, 0.20f, 0.17f);
  ImGui::Text("A");
  ImGui::SameLine();
  colourSwatch(0.22f, 0.47f, 0.82f);
  ImGui::Text("B");
}

}  // namespace

void drawDtwPanel(AppState& state) {
  DtwView& d = state.dtw;
  const MorphModel* model = state.view.model();
  if (!model) {
    ImGui::TextDisabled("no model yet");
    return;
  }
  drawDtwSettings(d, *model);
  drawDtwProgress(state);
  if (!d.error.empty()) {
    ImGui::TextColored(ImVec4(1, 0.4f, 0.4f, 1), "%s", d.error.c_str());
    return;
  }
  if (!d.computed || d.path.empty() || !d.a || !d.b) return;
  ImGui::Text("cost %.3f   path %zu steps   %d x %d frames   %.0f ms", d.cost, d.path.size(), d.a->motion.frameCount(),
              d.b->motion.frameCount(), d.seconds * 1000.0);
  const size_t k = drawDtwMatrix(d);
  drawDtwScrubber(d, state.playback.speed);
  drawDtwFrameLabels(d, k);
}

}  // namespace mm::app
