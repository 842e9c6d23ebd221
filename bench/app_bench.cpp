// Frame time of the app, headless on OSMesa at 1280x720: the panel, six skeletons (the synthesized one and five
// originals it blends) and a style weight slider moving every frame, beside the same scene with nothing moving.
// Both are measured interleaved, frame by frame, in the same run (the machine's load hits both alike); the
// counters give frames per second of each and the ratio moving / static (the target: at most 1.20).
#include <benchmark/benchmark.h>
#include <glad/gl.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

#include "app/gui/gui_app.h"
#include "app/gui/weights.h"

namespace {

using Clock = std::chrono::steady_clock;

std::unique_ptr<mm::app::GuiSession> makeSession() {
  setenv("XDG_CACHE_HOME", (std::filesystem::temp_directory_path() / "modemorph_app_bench").c_str(), 1);
  mm::app::GuiOptions o;
  o.builtin = true;
  o.width = 1280;
  o.height = 720;
  o.frames = 1;
  o.offscreen = true;
  o.persistSettings = false;
  auto s = mm::app::GuiSession::create(o);
  if (!s) {
    std::fprintf(stderr, "%s\n", s.error().what().c_str());
    return nullptr;
  }
  (*s)->startBuild();
  if (!(*s)->waitForModel()) return nullptr;
  mm::app::AppState& st = (*s)->state();
  for (auto& w : st.view.weights) w = mm::app::meanWeights(static_cast<int>(w.size()));  // 8 cells blend
  st.view.weightsChanged = true;
  return std::move(s.value());
}

int styleMode(const mm::app::AppState& s) {
  const auto& modes = s.view.model()->manifest().modes;
  for (size_t i = 0; i < modes.size(); ++i) {
    if (modes[i].name == "style") return static_cast<int>(i);
  }
  return 0;
}

double timedFrame(mm::app::GuiSession& s) {
  const auto t0 = Clock::now();
  s.frame(1.0 / 60.0);
  glFinish();  // the frame's GL work is done, not only queued
  return std::chrono::duration<double>(Clock::now() - t0).count();
}

void BM_AppFrame_SliderVsStatic(benchmark::State& state) {
  static std::unique_ptr<mm::app::GuiSession> session = makeSession();
  if (!session) {
    state.SkipWithError("could not start the app headless");
    return;
  }
  mm::app::AppState& s = session->state();
  const int style = styleMode(s);
  for (int i = 0; i < 5; ++i) timedFrame(*session);  // warm-up: buffers grown, textures made
  double staticSeconds = 0.0, movingSeconds = 0.0;
  long frames = 0, synthBefore = s.view.synthesisCount;
  int drawnFigures = 0;
  for (auto _ : state) {
    staticSeconds += timedFrame(*session);  // nothing changes: no synthesis
    const double v = 0.5 + 0.45 * std::sin(0.1 * static_cast<double>(frames));
    mm::app::setWeight(s.view.weights[static_cast<size_t>(style)], 0, v, mm::app::WeightMode::kInterpolate);
    s.view.weightsChanged = true;  // what the slider does while it is dragged
    movingSeconds += timedFrame(*session);
    drawnFigures = static_cast<int>(s.drawn.size());
    ++frames;
  }
  const double staticFps = static_cast<double>(frames) / staticSeconds;
  const double movingFps = static_cast<double>(frames) / movingSeconds;
  state.counters["static_fps"] = staticFps;
  state.counters["moving_fps"] = movingFps;
  state.counters["ratio"] = movingSeconds / staticSeconds;
  state.counters["figures"] = drawnFigures;
  state.counters["syntheses"] = static_cast<double>(s.view.synthesisCount - synthBefore);
}
BENCHMARK(BM_AppFrame_SliderVsStatic)->Iterations(100)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
