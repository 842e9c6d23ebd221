#include "app/gui/gui_settings.h"

#include <imgui.h>
#include <imgui_internal.h>

#include <cstdio>
#include <cstring>
#include <string>

namespace mm::app {
namespace {

void* readOpen(ImGuiContext*, ImGuiSettingsHandler* handler, const char* name) {
  return std::strcmp(name, "settings") == 0 ? handler->UserData : nullptr;
}

void readLine(ImGuiContext*, ImGuiSettingsHandler*, void* entry, const char* line) {
  auto* s = static_cast<AppState*>(entry);
  const char* eq = std::strchr(line, '=');
  if (!s || !eq) return;
  const std::string key(line, eq);
  const std::string value(eq + 1);
  auto flag = [&](bool& b) { b = value == "1"; };
  double d = 0.0;
  if (key == "loop") flag(s->playback.loop);
  else if (key == "follow") flag(s->options.follow);
  else if (key == "side_by_side") flag(s->options.sideBySide);
  else if (key == "onion_skin") flag(s->options.onionSkin);
  else if (key == "trails") flag(s->options.trails);
  else if (key == "speed" && std::sscanf(value.c_str(), "%lf", &d) == 1 && d >= -4.0 && d <= 4.0) s->playback.speed = d;
  else if (key == "export_path" && !value.empty()) s->exporting.path = value;
  else if (key == "screenshot_path" && !value.empty()) s->exporting.screenshotPath = value;
  else if (key == "manifest_path") s->exporting.manifestPath = value;
}

void writeAll(ImGuiContext*, ImGuiSettingsHandler* handler, ImGuiTextBuffer* out) {
  const auto* s = static_cast<const AppState*>(handler->UserData);
  out->appendf("[%s][settings]\n", handler->TypeName);
  out->appendf("loop=%d\nfollow=%d\nside_by_side=%d\nonion_skin=%d\ntrails=%d\nspeed=%.3f\n", s->playback.loop ? 1 : 0,
               s->options.follow ? 1 : 0, s->options.sideBySide ? 1 : 0, s->options.onionSkin ? 1 : 0,
               s->options.trails ? 1 : 0, s->playback.speed);
  out->appendf("export_path=%s\nscreenshot_path=%s\nmanifest_path=%s\n\n", s->exporting.path.c_str(),
               s->exporting.screenshotPath.c_str(), s->exporting.manifestPath.c_str());
}

}  // namespace

void registerSettingsHandler(AppState& state) {
  ImGuiSettingsHandler h;
  h.TypeName = "modemorph";
  h.TypeHash = ImHashStr("modemorph");
  h.ReadOpenFn = readOpen;
  h.ReadLineFn = readLine;
  h.WriteAllFn = writeAll;
  h.UserData = &state;
  ImGui::GetCurrentContext()->SettingsHandlers.push_back(h);
}

}  // namespace mm::app
