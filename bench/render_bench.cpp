// Offscreen frames at 1280x720 (OSMesa + llvmpipe, 4x MSAA, read back every frame) with 1, 6 and 20 walking
// skeletons, beside an empty frame (clear + read back) in the same run. Goal: 6 skeletons <= 2x the empty frame.
// The skeleton is hand-made (tests/render/test_figures.h), 25 joints like a CMU/HDM05 ASF skeleton minus fingers.
#include <benchmark/benchmark.h>

#include <cstdio>
#include <cstdlib>

#include "../tests/render/test_figures.h"
#include "render/offscreen.h"
#include "render/scene_builder.h"

namespace {

constexpr int kWidth = 1280, kHeight = 720;

mm::render::Offscreen* offscreen() {
  static auto o = mm::render::Offscreen::create(kWidth, kHeight, std::getenv("SAMPLES") ? std::atoi(std::getenv("SAMPLES")) : 4);
  if (!o) {
    std::fprintf(stderr, "render_bench: %s\n", o.error().what().c_str());
    std::exit(3);
  }
  return o->get();
}

void BM_EmptyFrame(benchmark::State& state) {
  mm::render::Offscreen* o = offscreen();
  mm::render::Style style;
  for (auto _ : state) {
    if (!o->renderEmpty(style).ok()) state.SkipWithError("render failed");
    benchmark::DoNotOptimize(o->image().pixels.data());
  }
}
BENCHMARK(BM_EmptyFrame)->Unit(benchmark::kMillisecond);

void BM_Skeletons(benchmark::State& state) {
  mm::render::Offscreen* o = offscreen();
  const int count = static_cast<int>(state.range(0));
  const mm::Skeleton skeleton = mm::render::test::handMadeSkeleton();
  const mm::Motion motion = mm::render::test::handMadeWalk(skeleton, 120);
  mm::render::Scene scene;
  for (int i = 0; i < count; ++i) {
    scene.figures.push_back(mm::render::figureAtFrame(skeleton, motion, 0, mm::render::kOrange));
    scene.figures.back().offset = glm::vec3(0.8f * static_cast<float>(i % 5 - 2), 0.0f, -1.2f * static_cast<float>(i / 5));
  }
  scene.figures.front().colour = mm::render::kRed;
  mm::render::frameScene(scene, o->aspect());
  if (std::getenv("NOFLOOR")) scene.style.drawFloor = false;
  if (std::getenv("NOSHADOW")) scene.style.shadowStrength = 0;
  mm::Pose pose;
  int frame = 0;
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
BENCHMARK(BM_Skeletons)->Arg(1)->Arg(6)->Arg(20)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
