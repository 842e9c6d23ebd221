// The app without a window for tests (app_tests): a GuiSession on OSMesa that has built its model, and the
// options of the built-in walking data set (its files kept out of the user's cache).
#pragma once

#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <memory>

#include "app/gui/gui_app.h"

namespace mm::test {

inline app::GuiOptions builtinOptions(int width, int height) {
  app::GuiOptions o;
  o.builtin = true;
  o.width = width;
  o.height = height;
  setenv("XDG_CACHE_HOME", (std::filesystem::temp_directory_path() / "modemorph_app_tests").c_str(), 1);
  return o;
}

// One frame per run() call, settings never written; `syncJobs` makes background jobs finish within the frame.
inline std::unique_ptr<app::GuiSession> headless(app::GuiOptions o, bool syncJobs = true) {
  o.frames = 1;
  o.offscreen = true;
  o.persistSettings = false;
  o.syncJobs = syncJobs;
  auto s = app::GuiSession::create(o);
  EXPECT_TRUE(s) << s.error().what();
  if (!s) return nullptr;
  (*s)->startBuild();
  Status st = (*s)->waitForModel();
  EXPECT_TRUE(st) << st.error().what();
  return st ? std::move(s.value()) : nullptr;
}

}  // namespace mm::test
