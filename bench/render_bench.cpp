// Offscreen frames at 1280x720 (OSMesa + llvmpipe, read back every frame) with 1, 6 and 20 walking skeletons,
// beside an empty frame (clear + resolve + read back) in the same run, with 4x MSAA (the default target) and
// without. Goal: 6 skeletons <= 2x the empty frame. The skeleton is hand-made (tests/render/test_figures.h,
// 21 joints + tips = 27 spheres, 25 bones; a CMU ASF skeleton has 31 joints), animated every frame.
// BM_Ratio alternates an empty frame and a scene frame in one loop, so both see the same machine load, and
// reports their costs and ratios: wall clock, and process CPU time (all llvmpipe threads), which is what the
// ratio means on a shared machine.
// Run: build/bench/render_bench   (single-threaded llvmpipe, CPU cost only: LP_NUM_THREADS=0 build/bench/render_bench)
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <map>

#include "../tests/render/test_figures.h"
#include "render/offscreen.h"
#include "render/scene_builder.h"

namespace {

constexpr int kWidth = 1280, kHeight = 720;

mm::render::Offscreen* offscreen(int samples) {
  static std::map<int, std::unique_ptr<mm::render::Offscreen>> cache;
  auto& slot = cache[samples];
  if (!slot) {
    auto o = mm::render::Offscreen::create(kWidth, kHeight, samples);
    if (!o) {
      std::fprintf(stderr, "render_bench: %s\n", o.error().what().c_str());
      std::exit(3);
    }
    slot = std::move(*o);
  }
  return slot.get();
}

void BM_EmptyFrame(benchmark::State& state) {
  mm::render::Offscreen* o = offscreen(static_cast<int>(state.range(0)));
  mm::render::Style style;
  (void)o->renderEmpty(style);  // warm-up: llvmpipe compiles shader variants on first use
  for (auto _ : state) {
    if (!o->renderEmpty(style).ok()) state.SkipWithError("render failed");
    benchmark::DoNotOptimize(o->image().pixels.data());
  }
}
BENCHMARK(BM_EmptyFrame)->ArgName("samples")->Arg(4)->Arg(0)->Unit(benchmark::kMillisecond)->UseRealTime();

// `count` walking figures in rows of five, framed; animate() gives each a new pose (reusing its storage).
struct Crowd {
  mm::Skeleton skeleton = mm::render::test::handMadeSkeleton();
  mm::Motion motion = mm::render::test::handMadeWalk(skeleton, 120);
  mm::render::Scene scene;
  mm::Pose pose;
  int frame = 0;

  Crowd(int count, float aspect) {
    for (int i = 0; i < count; ++i) {
      scene.figures.push_back(mm::render::figureAtFrame(skeleton, motion, 0, mm::render::kOrange));
      scene.figures.back().offset =
          glm::vec3(0.8f * static_cast<float>(i % 5 - 2), 0.0f, -1.2f * static_cast<float>(i / 5));
    }
    scene.figures.front().colour = mm::render::kRed;
    mm::render::frameScene(scene, aspect);
  }
  void animate() {
    for (size_t i = 0; i < scene.figures.size(); ++i) {
      const int f = (frame + 7 * static_cast<int>(i)) % motion.frameCount();
      mm::computePose(skeleton, motion.values.row(f).data(), pose);
      mm::render::figureFromPose(skeleton, pose, scene.figures[i]);
    }
    ++frame;
  }
};

double processCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

double wallSeconds() {
  return std::chrono::duration<double>(std::chrono::steady_clock::now().time_since_epoch()).count();
}

void BM_Skeletons(benchmark::State& state) {
  mm::render::Offscreen* o = offscreen(static_cast<int>(state.range(1)));
  Crowd crowd(static_cast<int>(state.range(0)), o->aspect());
  (void)o->render(crowd.scene);  // warm-up: shader variants, the backdrop cache
  for (auto _ : state) {
    crowd.animate();
    if (!o->render(crowd.scene).ok()) state.SkipWithError("render failed");
    benchmark::DoNotOptimize(o->image().pixels.data());
  }
  state.counters["instances"] = o->renderer().stats().opaqueInstances;
  state.counters["buffer_growths"] = o->renderer().stats().bufferGrowths;
}
BENCHMARK(BM_Skeletons)
    ->ArgNames({"skeletons", "samples"})
    ->ArgsProduct({{1, 6, 20}, {4, 0}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();

// The goal's figure: an empty frame and a scene frame alternately, each timed on its own (wall and process CPU);
// counters in ms per frame and the ratios scene / empty.
void BM_Ratio(benchmark::State& state) {
  mm::render::Offscreen* o = offscreen(static_cast<int>(state.range(1)));
  Crowd crowd(static_cast<int>(state.range(0)), o->aspect());
  (void)o->render(crowd.scene);
  (void)o->renderEmpty(crowd.scene.style);
  double emptyWall = 0, emptyCpu = 0, sceneWall = 0, sceneCpu = 0;
  for (auto _ : state) {
    double w = wallSeconds(), c = processCpuSeconds();
    if (!o->renderEmpty(crowd.scene.style).ok()) state.SkipWithError("render failed");
    emptyWall += wallSeconds() - w;
    emptyCpu += processCpuSeconds() - c;
    w = wallSeconds();
    c = processCpuSeconds();
    crowd.animate();
    if (!o->render(crowd.scene).ok()) state.SkipWithError("render failed");
    sceneWall += wallSeconds() - w;
    sceneCpu += processCpuSeconds() - c;
    benchmark::DoNotOptimize(o->image().pixels.data());
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["empty_ms"] = 1e3 * emptyWall / n;
  state.counters["frame_ms"] = 1e3 * sceneWall / n;
  state.counters["ratio"] = sceneWall / emptyWall;
  state.counters["empty_cpu_ms"] = 1e3 * emptyCpu / n;
  state.counters["frame_cpu_ms"] = 1e3 * sceneCpu / n;
  state.counters["cpu_ratio"] = sceneCpu / emptyCpu;
  state.counters["fps"] = n / sceneWall;
  state.counters["buffer_growths"] = o->renderer().stats().bufferGrowths;
}
BENCHMARK(BM_Ratio)
    ->ArgNames({"skeletons", "samples"})
    ->ArgsProduct({{1, 6, 20}, {4}})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
