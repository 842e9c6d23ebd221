// Building the HDM05 reach model (5 actors x {grabHighR, depositFloorR} x 4 takes, 40 clips) from files, beside
// the time to parse its clips from the same files in the same run. Goal: the build costs at most three times
// the parse. Also: one re-truncation (setRanks) and one synthesis after a slider move.
// Run: build/bench/model_build_bench
#include <benchmark/benchmark.h>

#include <cstdio>

#include "core/clip_io.h"
#include "core/data_root.h"
#include "core/mocap_index.h"
#include "core/morph_model.h"

namespace {

const mm::Manifest* reachManifest() {
  static const mm::Manifest* m = [] () -> const mm::Manifest* {
    auto index = mm::readIndex(mm::defaultDataRoot());
    if (!index) return nullptr;
    mm::ManifestRequest r;
    r.database = "HDM05";
    r.styles = {"grabHighR", "depositFloorR"};
    r.repetitions = 4;
    auto made = mm::manifestFromIndex(*index, r);
    if (!made) return nullptr;
    auto* out = new mm::Manifest(std::move(*made));
    out->dataRoot = mm::defaultDataRoot();
    return out;
  }();
  return m;
}

void BM_ParseReachClips(benchmark::State& state) {
  const mm::Manifest* m = reachManifest();
  if (!m) { state.SkipWithError("no data: set MODEMORPH_DATA"); return; }
  for (auto _ : state) {
    long frames = 0;
    for (const mm::ManifestCell& c : m->cells) {
      auto clip = mm::loadAsfAmc(m->resolve(c.skeleton), m->resolve(c.motion));
      if (!clip) { state.SkipWithError(clip.error().what().c_str()); return; }
      frames += clip->motion.frameCount();
    }
    benchmark::DoNotOptimize(frames);
  }
}
BENCHMARK(BM_ParseReachClips)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_BuildReachModel(benchmark::State& state) {
  const mm::Manifest* m = reachManifest();
  if (!m) { state.SkipWithError("no data: set MODEMORPH_DATA"); return; }
  for (auto _ : state) {
    auto model = mm::buildMorphModel(*m);
    if (!model) { state.SkipWithError(model.error().what().c_str()); return; }
    benchmark::DoNotOptimize(model->frameCount());
  }
}
BENCHMARK(BM_BuildReachModel)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

void BM_SliderMove(benchmark::State& state) {
  const mm::Manifest* m = reachManifest();
  if (!m) { state.SkipWithError("no data: set MODEMORPH_DATA"); return; }
  auto model = mm::buildMorphModel(*m);
  if (!model) { state.SkipWithError(model.error().what().c_str()); return; }
  std::vector<int> ranks = model->fullRanks();
  ranks[0] = 20;
  ranks[1] = 30;
  (void)model->setRanks(ranks);
  double t = 0.0;
  for (auto _ : state) {
    t += 0.01;
    const double w = 0.5 + 0.5 * std::sin(t);
    auto clip = model->synthesize({Eigen::VectorXd::Constant(5, 0.2), Eigen::Vector2d(w, 1.0 - w),
                                   Eigen::VectorXd::Constant(4, 0.25)});
    benchmark::DoNotOptimize(clip->values.data());
  }
}
BENCHMARK(BM_SliderMove)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
