// Offscreen frames at 1280x720 (OSMesa + llvmpipe, read back every frame) with 1, 6 and 20 walking skeletons,
// beside an empty frame (clear + resolve + read back) in the same run, with 4x MSAA (the default target) and
// without. Goal: 6 skeletons <= 2x the empty frame. The skeleton is hand-made (tests/render/test_figures.h,
// 21 joints + tips = 27 spheres, 25 bones; a CMU ASF skeleton has 31 joints), animated every frame.
// Run: build/bench/render_bench   (single-threaded llvmpipe, CPU cost only: LP_NUM_THREADS=0 build/bench/render_bench)
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>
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

void BM_Skeletons(benchmark::State& state) {
  const int count = static_cast<int>(state.range(0));
  mm::render::Offscreen* o = offscreen(static_cast<int>(state.range(1)));
  const mm::Skeleton skeleton = mm::render::test::handMadeSkeleton();
  const mm::Motion motion = mm::render::test::handMadeWalk(skeleton, 120);
  mm::render::Scene scene;
  for (int i = 0; i < count; ++i) {
    scene.figures.push_back(mm::render::figureAtFrame(skeleton, motion, 0, mm::render::kOrange));
    scene.figures.back().offset =
        glm::vec3(0.8f * static_cast<float>(i % 5 - 2), 0.0f, -1.2f * static_cast<float>(i / 5));
  }
  scene.figures.front().colour = mm::render::kRed;
  mm::render::frameScene(scene, o->aspect());
  mm::Pose pose;
  int frame = 0;
  (void)o->render(scene);  // warm-up: shader variants, the backdrop cache
  for (auto _ : state) {
    // Animate: every figure gets a new pose each frame (figureFromPose reuses the figure's storage).
    for (int i = 0; i < count; ++i) {
      const int f = (frame + 7 * i) % motion.frameCount();
      mm::computePose(skeleton, motion.values.row(f).data(), pose);
      mm::render::figureFromPose(skeleton, pose, scene.figures[static_cast<size_t>(i)]);
    }
    ++frame;
    if (!o->render(scene).ok()) state.SkipWithError("render failed");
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

}  // namespace

BENCHMARK_MAIN();
