// The run loops of `modemorph gui`: headless (wait for the model, apply --set, replay --input, N frames, the
// screenshot, the messages on the terminal) and interactive (frames until the window closes or SIGINT/SIGTERM
// arrive; the signals are blocked and polled, so no handler and no global flag are needed, and the settings
// are saved on the way out). Also the default data set and the settings file.
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <ctime>

#include <chrono>

#include "app/gui/gui_app.h"
#include "app/gui/model_view.h"
#include "app/shared/exit_codes.h"
#include "app/shared/manifest_toml.h"
#include "core/dataset/data_root.h"

#ifndef MODEMORPH_SOURCE_DIR
#define MODEMORPH_SOURCE_DIR "."
#endif

namespace mm::app {
namespace {

void printError(const Error& e) { std::fprintf(stderr, "modemorph: %s\n", e.what().c_str()); }

int runHeadless(GuiSession& s, const GuiOptions& options, std::vector<ScriptedEvent> script) {
  if (Status st = s.waitForModel(); !st) {
    printError(st.error());
    return kExitBadInput;
  }
  if (Status st = applyScripts(s.state(), options.sets); !st) {
    printError(st.error());
    return kExitUsage;
  }
  s.queueScript(std::move(script));
  for (int f = 0; f < options.frames; ++f) {
    if (f == options.frames - 1 && !options.screenshot.empty()) {
      s.state().exporting.screenshotPath = options.screenshot.string();
      s.state().exporting.screenshotRequested = true;
    }
    s.frame(1.0 / 30.0);
  }
  for (const Message& m : s.state().messages) {
    std::fprintf(m.error ? stderr : stdout, "%s%s\n", m.error ? "modemorph: " : "", m.text.c_str());
  }
  if (!options.screenshot.empty() && !std::filesystem::exists(options.screenshot)) return kExitWriteFailed;
  return kExitOk;
}

// True when SIGINT or SIGTERM is pending (they are blocked, so they wait here instead of killing the process).
bool stopRequested(const sigset_t& stop) {
  const timespec zero{0, 0};
  return sigtimedwait(&stop, nullptr, &zero) > 0;
}

}  // namespace

bool haveDisplay() {
  const char* d = std::getenv("DISPLAY");
  const char* w = std::getenv("WAYLAND_DISPLAY");
  return (d && *d) || (w && *w);
}

std::filesystem::path defaultManifest() {
  const std::filesystem::path manifest =
      std::filesystem::path(MODEMORPH_SOURCE_DIR) / "assets" / "datasets" / "hdm05-reach.toml";
  std::error_code ec;
  if (!std::filesystem::exists(manifest, ec)) return {};
  auto parsed = readManifest(manifest, defaultDataRoot());
  if (!parsed || parsed->cells.empty()) return {};
  if (!std::filesystem::exists(parsed->resolve(parsed->cells.front().motion), ec)) return {};
  return manifest;
}

std::filesystem::path settingsFile() {
  if (const char* x = std::getenv("XDG_CONFIG_HOME"); x && *x)
    return std::filesystem::path(x) / "modemorph" / "imgui.ini";
  if (const char* h = std::getenv("HOME"); h && *h)
    return std::filesystem::path(h) / ".config" / "modemorph" / "imgui.ini";
  return {};
}

int runGui(const GuiOptions& runOptions) {
  GuiOptions options = runOptions;
  const bool headless = options.frames > 0;
  if (headless) options.syncJobs = true;
  std::vector<ScriptedEvent> script;
  if (!options.inputScript.empty()) {
    auto parsed = readInputScript(options.inputScript);
    if (!parsed) {
      printError(parsed.error());
      return kExitUsage;
    }
    script = std::move(parsed.value());
  }
  // Interactive: block SIGINT/SIGTERM before any thread exists (Mesa's, the jobs'), so every thread inherits
  // the mask and the loop below picks them up.
  sigset_t stop, previous;
  sigemptyset(&stop);
  sigaddset(&stop, SIGINT);
  sigaddset(&stop, SIGTERM);
  if (!headless) pthread_sigmask(SIG_BLOCK, &stop, &previous);
  int code = kExitOk;
  {
    auto session = GuiSession::create(options);
    if (!session) {
      printError(session.error());
      if (!headless && !haveDisplay()) {
        std::fprintf(stderr,
                     "modemorph: to run without a display: xvfb-run -a modemorph ..., or headless on OSMesa:\n"
                     "  modemorph gui --frames 30 --screenshot shot.png --offscreen\n");
      }
      code = kExitInternal;
    } else if (headless) {
      GuiSession& s = **session;
      s.startBuild();
      code = runHeadless(s, options, std::move(script));
    } else {
      GuiSession& s = **session;
      s.startBuild();
      s.queueScript(std::move(script));
      auto last = std::chrono::steady_clock::now();
      while (!s.shouldClose() && !stopRequested(stop)) {
        const auto now = std::chrono::steady_clock::now();
        s.frame(std::chrono::duration<double>(now - last).count());
        last = now;
      }
    }
  }
  if (!headless) pthread_sigmask(SIG_SETMASK, &previous, nullptr);
  return code;
}

}  // namespace mm::app
