// The left column (status with the build's progress bar, the tabs, the message area) and the playback bar
// under the 3D view.
#include <imgui.h>

#include <algorithm>

#include "app/gui/panels.h"

namespace mm::app {
namespace {

void status(AppState& state) {
  const MorphModel* model = state.view.model();
  if (model) {
    ImGui::Text("%s", state.datasetName.c_str());
    ImGui::SameLine();
    ImGui::TextDisabled("%d clips, %d frames at %.0f fps, %d DOF", model->cellCount(), model->frameCount(),
                        model->fps(), model->skeleton().dofCount());
  }
  if (state.job.running()) {
    const std::string text = state.job.name() + ": " + state.job.stage();
    ImGui::ProgressBar(static_cast<float>(state.job.progress()), ImVec2(ImGui::GetContentRegionAvail().x - 70.0f, 0),
                       text.c_str());
    ImGui::SameLine();
    if (ImGui::Button("cancel")) state.job.cancel();
  } else if (!model) {
    ImGui::TextDisabled("no model: open a manifest in Files or drop one here");
  }
}

void tab(AppState& state, const char* label, AppState::Tab which, void (*draw)(AppState&)) {
  const bool select = state.requestedTab && *state.requestedTab == which;
  if (ImGui::BeginTabItem(label, nullptr, select ? ImGuiTabItemFlags_SetSelected : 0)) {
    if (select) state.requestedTab.reset();
    state.activeTab = which;
    ImGui::BeginChild("tab-body", ImVec2(0, 0), false);
    draw(state);
    ImGui::EndChild();
    ImGui::EndTabItem();
  }
}

void morphAndOverlay(AppState& state) {
  drawMorphPanel(state);
  drawOverlayPanel(state);
}

}  // namespace

void drawMainPanel(AppState& state, float /*displayWidth*/, float displayHeight) {
  ImGui::SetNextWindowPos(ImVec2(0, 0), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(static_cast<float>(state.panelWidth), displayHeight), ImGuiCond_FirstUseEver);
  ImGui::SetNextWindowSizeConstraints(ImVec2(320, displayHeight), ImVec2(900, displayHeight));
  ImGui::Begin("modemorph", nullptr, ImGuiWindowFlags_NoMove | ImGuiWindowFlags_NoCollapse);
  state.panelWidth = static_cast<int>(ImGui::GetWindowWidth());
  status(state);
  ImGui::Separator();
  const float messagesHeight = 96.0f;
  ImGui::BeginChild("tabs", ImVec2(0, -messagesHeight), false);
  if (ImGui::BeginTabBar("panels")) {
    tab(state, "Morph", AppState::Tab::kMorph, morphAndOverlay);
    tab(state, "Truncation", AppState::Tab::kTruncation, drawTruncationPanel);
    tab(state, "DTW", AppState::Tab::kDtw, drawDtwPanel);
    tab(state, "Plots", AppState::Tab::kPlots, drawPlotsPanel);
    tab(state, "Files", AppState::Tab::kFiles, drawFilesPanel);
    ImGui::EndTabBar();
  }
  ImGui::EndChild();
  drawMessages(state);
  ImGui::End();
}

void drawMessages(AppState& state) {
  ImGui::Separator();
  ImGui::TextDisabled("messages");
  ImGui::SameLine(ImGui::GetContentRegionAvail().x - 30.0f);
  if (ImGui::SmallButton("clear")) state.messages.clear();
  ImGui::BeginChild("messages", ImVec2(0, 0), true);
  for (const Message& m : state.messages) {
    if (m.error) {
      ImGui::PushStyleColor(ImGuiCol_Text, ImVec4(1.0f, 0.45f, 0.4f, 1.0f));
      ImGui::TextWrapped("%s", m.text.c_str());
      ImGui::PopStyleColor();
    } else {
      ImGui::TextWrapped("%s", m.text.c_str());
    }
  }
  if (ImGui::GetScrollY() >= ImGui::GetScrollMaxY()) ImGui::SetScrollHereY(1.0f);
  ImGui::EndChild();
}

void drawTimeline(AppState& state, float displayWidth, float displayHeight) {
  Playback& p = state.playback;
  const float x = static_cast<float>(state.panelWidth);
  const float h = static_cast<float>(state.timelineHeight);
  ImGui::SetNextWindowPos(ImVec2(x, displayHeight - h), ImGuiCond_Always);
  ImGui::SetNextWindowSize(ImVec2(std::max(100.0f, displayWidth - x), h), ImGuiCond_Always);
  ImGui::Begin("timeline", nullptr,
               ImGuiWindowFlags_NoTitleBar | ImGuiWindowFlags_NoResize | ImGuiWindowFlags_NoMove |
                   ImGuiWindowFlags_NoSavedSettings | ImGuiWindowFlags_NoScrollbar);
  if (ImGui::Button("|<")) scrub(p, 0.0);
  ImGui::SameLine();
  if (ImGui::Button("<")) step(p, -1);
  ImGui::SameLine();
  if (ImGui::Button(p.playing ? "pause" : "play ", ImVec2(52, 0))) togglePlay(p);
  ImGui::SameLine();
  if (ImGui::Button(">")) step(p, 1);
  ImGui::SameLine();
  if (ImGui::Button(">|")) scrub(p, p.frameCount - 1);
  ImGui::SameLine();
  ImGui::Checkbox("loop", &p.loop);
  ImGui::SameLine();
  ImGui::SetNextItemWidth(110.0f);
  float speed = static_cast<float>(p.speed);
  if (ImGui::SliderFloat("speed", &speed, -2.0f, 2.0f, "%.2fx")) p.speed = speed;
  ImGui::SameLine();
  ImGui::Checkbox("follow", &state.options.follow);
  ImGui::SameLine();
  if (ImGui::Button("frame view")) state.options.framed = false;
  ImGui::SameLine();
  ImGui::Text("frame %d / %d   %.2f s", p.frame(), p.frameCount - 1, p.position / p.fps);
  float pos = static_cast<float>(p.position);
  ImGui::SetNextItemWidth(-1.0f);
  if (ImGui::SliderFloat("##scrub", &pos, 0.0f, static_cast<float>(std::max(1, p.frameCount - 1)), "")) {
    scrub(p, pos);
  }
  ImGui::End();
}

}  // namespace mm::app
