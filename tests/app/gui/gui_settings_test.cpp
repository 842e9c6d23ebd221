// Settings persist between runs: an interactive session (here on OSMesa) writes its ImGui ini, with the app's
// own section, into $XDG_CONFIG_HOME/modemorph; the next session reads them back before its first panel.
#include "app/gui/gui_settings.h"

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>

#include "app/gui/gui_app.h"
#include "core/base/file_io.h"

namespace mm::app {
namespace {

std::unique_ptr<GuiSession> interactiveOffscreen() {
  GuiOptions o;
  o.offscreen = true;  // frames = 0: not headless, so the settings persist
  o.width = 800;
  o.height = 450;
  auto s = GuiSession::create(o);
  EXPECT_TRUE(s) << s.error().what();
  return s ? std::move(s.value()) : nullptr;
}

TEST(GuiSettings, PersistBetweenRuns) {
  const auto dir = std::filesystem::temp_directory_path() / "modemorph_settings_test";
  std::filesystem::remove_all(dir);
  const char* old = std::getenv("XDG_CONFIG_HOME");
  const std::string saved = old ? old : "";
  setenv("XDG_CONFIG_HOME", dir.c_str(), 1);
  const auto ini = dir / "modemorph" / "imgui.ini";
  ASSERT_EQ(settingsFile(), ini);
  {
    auto s = interactiveOffscreen();
    ASSERT_TRUE(s);
    s->frame(1.0 / 30.0);
    AppState& st = s->state();
    st.playback.loop = false;
    st.playback.speed = 1.5;
    st.options.follow = true;
    st.options.sideBySide = true;
    st.exporting.path = "out/walk.bvh";
    st.exporting.manifestPath = "assets/datasets/x.toml";
    s->frame(1.0 / 30.0);
  }  // closing saves
  auto text = readFile(ini);
  ASSERT_TRUE(text) << text.error().what();
  EXPECT_NE(text->find("[modemorph][settings]"), std::string::npos) << *text;
  EXPECT_NE(text->find("[Window][modemorph]"), std::string::npos) << *text;  // ImGui's own layout
  {
    auto s = interactiveOffscreen();
    ASSERT_TRUE(s);
    AppState& st = s->state();
    EXPECT_TRUE(st.playback.loop);  // defaults until the first frame reads the file
    s->frame(1.0 / 30.0);
    EXPECT_FALSE(st.playback.loop);
    EXPECT_DOUBLE_EQ(st.playback.speed, 1.5);
    EXPECT_TRUE(st.options.follow);
    EXPECT_TRUE(st.options.sideBySide);
    EXPECT_EQ(st.exporting.path, "out/walk.bvh");
    EXPECT_EQ(st.exporting.manifestPath, "assets/datasets/x.toml");
  }
  // Headless runs neither read nor write it.
  std::filesystem::remove(ini);
  {
    GuiOptions o;
    o.offscreen = true;
    o.frames = 1;
    auto s = GuiSession::create(o);
    ASSERT_TRUE(s) << s.error().what();
    (*s)->frame(1.0 / 30.0);
  }
  EXPECT_FALSE(std::filesystem::exists(ini));
  if (old) setenv("XDG_CONFIG_HOME", saved.c_str(), 1);
  else unsetenv("XDG_CONFIG_HOME");
}

}  // namespace
}  // namespace mm::app
