// Files panel: export of the synthesized clip (AMC + ASF, or BVH, atomically), the screenshot button, opening
// a manifest, and the clips dropped on the window.
#include <imgui.h>
#include <imgui_stdlib.h>

#include "app/gui/model_view.h"
#include "app/gui/panels.h"
#include "app/shared/clip_files.h"

namespace mm::app {

void drawFilesPanel(AppState& state) {
  ModelView& v = state.view;
  ExportState& e = state.exporting;
  ImGui::Text("Export the synthesized motion");
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 70.0f);
  ImGui::InputText("##export", &e.path);
  ImGui::SameLine();
  const bool canExport = v.model() && v.synthesizedOk;
  if (!canExport) ImGui::BeginDisabled();
  if (ImGui::Button("export")) {
    auto written = exportClip(e.path, v.model()->skeleton(), v.synthesized);
    if (!written) {
      state.error("export: " + written.error().what());
    } else {
      for (const auto& p : *written) state.info("wrote " + p.string());
    }
  }
  if (!canExport) ImGui::EndDisabled();
  ImGui::TextDisabled(".amc writes the ASF beside it; .bvh converts the skeleton");
  ImGui::Spacing();
  ImGui::Text("Screenshot (PNG of the whole window)");
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 70.0f);
  ImGui::InputText("##shot", &e.screenshotPath);
  ImGui::SameLine();
  if (ImGui::Button("save")) e.screenshotRequested = true;
  ImGui::Spacing();
  ImGui::Text("Open a data set manifest (.toml)");
  ImGui::SetNextItemWidth(ImGui::GetContentRegionAvail().x - 70.0f);
  ImGui::InputText("##manifest", &e.manifestPath);
  ImGui::SameLine();
  if (ImGui::Button("build")) openManifest(state, e.manifestPath);
  ImGui::Spacing();
  ImGui::Separator();
  ImGui::TextWrapped(
      "Drop ASF/AMC/BVH files on the window to show them (an ASF dropped with its AMCs pairs "
      "with them), or a .toml manifest to build its model.");
  int remove = -1;
  for (size_t i = 0; i < state.clips.size(); ++i) {
    LoadedClip& c = state.clips[i];
    ImGui::PushID(static_cast<int>(i));
    colourSwatch(0.25f, 0.68f, 0.35f);
    ImGui::Checkbox(c.name.c_str(), &c.visible);
    ImGui::SameLine();
    ImGui::TextDisabled("%d frames, %.0f fps", c.motion.frameCount(), c.motion.fps);
    ImGui::SameLine();
    if (ImGui::SmallButton("remove")) remove = static_cast<int>(i);
    ImGui::PopID();
  }
  if (remove >= 0) state.clips.erase(state.clips.begin() + remove);
}

}  // namespace mm::app
