// Building the HDM05 reach model (5 actors x {grabHighR, depositFloorR} x 4 takes, 40 clips) from files, beside
// the time to parse its clips from the same files in the same run. Goal: the build costs at most three times
// the parse (BM_BuildVsParse: the ratio in wall-clock and in CPU time, with the build on one thread and on
// all). The mean-template alignment (each style's takes onto a template averaged from them, the shipped reach
// manifest's) against today's alignment onto the reference take: goal at most 3x (BM_MeanTemplateVsTake). Also:
// one re-truncation (setRanks) and one synthesis after a slider move, plain and as `synth` writes it.
// Run: build/bench/model_build_bench
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdio>
#include <ctime>
#include <optional>

#include "core/base/parallel.h"
#include "core/dataset/data_root.h"
#include "core/dataset/mocap_index.h"
#include "core/io/clip_io.h"
#include "core/morph/clip_synthesis.h"
#include "core/morph/morph_model.h"

namespace {

const mm::Manifest* reachManifest() {
  static const mm::Manifest* m = []() -> const mm::Manifest* {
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

// The reach manifest, or the benchmark skipped with a message saying where the data is looked for.
const mm::Manifest* reachOrSkip(benchmark::State& state) {
  const mm::Manifest* m = reachManifest();
  if (!m) state.SkipWithError("no data: set MODEMORPH_DATA");
  return m;
}

// Every clip of the manifest read from its files (ASF and AMC), one after the other: the baseline.
long parseClips(const mm::Manifest& m) {
  long frames = 0;
  for (const mm::ManifestCell& c : m.cells) {
    auto clip = mm::loadAsfAmc(m.resolve(c.skeleton), m.resolve(c.motion));
    frames += clip ? clip->motion.frameCount() : 0;
  }
  return frames;
}

void BM_ParseReachClips(benchmark::State& state) {
  const mm::Manifest* m = reachOrSkip(state);
  if (!m) return;
  for (auto _ : state) benchmark::DoNotOptimize(parseClips(*m));
}
BENCHMARK(BM_ParseReachClips)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

// Arg: worker threads of the build (1: everything on one thread; 0: one per hardware thread).
void BM_BuildReachModel(benchmark::State& state) {
  const mm::Manifest* m = reachOrSkip(state);
  if (!m) return;
  for (auto _ : state) {
    auto model = mm::buildMorphModel(*m, {}, nullptr, static_cast<int>(state.range(0)));
    if (!model) {
      state.SkipWithError(model.error().what().c_str());
      return;
    }
    benchmark::DoNotOptimize(model->frameCount());
  }
}
BENCHMARK(BM_BuildReachModel)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->MeasureProcessCPUTime()->UseRealTime();

double processCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// Runs `first` then `second` in every iteration and returns their wall-clock and CPU ratios (second over first);
// a failing step (returning false) stops the benchmark with its message.
struct AlternateRatios {
  double wall = 0.0, cpu = 0.0;
};
template <class First, class Second>
AlternateRatios alternate(benchmark::State& state, First&& first, Second&& second) {
  using Clock = std::chrono::steady_clock;
  double a = 0.0, b = 0.0, aCpu = 0.0, bCpu = 0.0;
  for (auto _ : state) {
    const auto t0 = Clock::now();
    const double c0 = processCpuSeconds();
    const bool okA = first();
    const auto t1 = Clock::now();
    const double c1 = processCpuSeconds();
    const bool okB = second();
    const auto t2 = Clock::now();
    const double c2 = processCpuSeconds();
    if (!okA || !okB) return {};
    a += std::chrono::duration<double>(t1 - t0).count();
    b += std::chrono::duration<double>(t2 - t1).count();
    aCpu += c1 - c0;
    bCpu += c2 - c1;
  }
  return {b / a, bCpu / aCpu};
}

// A model build as a benchmark step: false (and the benchmark skipped with the build's error) when it fails.
bool buildStep(benchmark::State& state, const mm::Manifest& m, int threads) {
  auto model = mm::buildMorphModel(m, {}, nullptr, threads);
  if (!model) state.SkipWithError(model.error().what().c_str());
  return model.ok();
}

// The goal's ratio, parse and build timed alternately in each iteration: build_over_parse (wall-clock) and
// build_over_parse_cpu (CPU time of the process: all the build's threads). Arg: the build's worker threads as
// above. With one thread both ratios are the same work; with more, the wall-clock ratio falls, the CPU one not.
void BM_BuildVsParse(benchmark::State& state) {
  const mm::Manifest* m = reachOrSkip(state);
  if (!m) return;
  const int threads = static_cast<int>(state.range(0));
  const AlternateRatios r = alternate(
      state,
      [&] {
        benchmark::DoNotOptimize(parseClips(*m));
        return true;
      },
      [&] { return buildStep(state, *m, threads); });
  state.counters["build_over_parse"] = r.wall;
  state.counters["build_over_parse_cpu"] = r.cpu;
  state.counters["threads"] = mm::workerCount(threads, m->cells.size());
}
BENCHMARK(BM_BuildVsParse)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The shipped reach manifest's alignment (scripts/regenerate-manifests.sh): DTW barycenter template per style.
mm::Manifest meanTemplateManifest(const mm::Manifest& m) {
  mm::Manifest out = m;
  out.alignment.reference = mm::AlignmentReference::kMean;
  out.alignment.maxRun = 2;
  out.alignment.centreWindow = true;
  out.alignment.smooth = 2;
  return out;
}

// Builds with the paper's alignment (every clip onto the reference take) and with the mean template, timed
// alternately in each iteration: mean_over_take (wall-clock) and mean_over_take_cpu. Arg: worker threads.
void BM_MeanTemplateVsTake(benchmark::State& state) {
  const mm::Manifest* m = reachOrSkip(state);
  if (!m) return;
  const mm::Manifest mean = meanTemplateManifest(*m);
  const int threads = static_cast<int>(state.range(0));
  const AlternateRatios r = alternate(
      state, [&] { return buildStep(state, *m, threads); }, [&] { return buildStep(state, mean, threads); });
  state.counters["mean_over_take"] = r.wall;
  state.counters["mean_over_take_cpu"] = r.cpu;
}
BENCHMARK(BM_MeanTemplateVsTake)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// The model a slider drags: built, truncated to frame rank 20 and DOF rank 30; empty (benchmark skipped) on error.
std::optional<mm::MorphModel> slidingModel(benchmark::State& state, const mm::Manifest& m) {
  auto model = mm::buildMorphModel(m);
  if (!model) {
    state.SkipWithError(model.error().what().c_str());
    return std::nullopt;
  }
  std::vector<int> ranks = model->fullRanks();
  ranks[0] = 20;
  ranks[1] = 30;
  (void)model->setRanks(ranks);
  return std::move(*model);
}

void BM_SliderMove(benchmark::State& state) {
  const mm::Manifest* m = reachOrSkip(state);
  if (!m) return;
  auto model = slidingModel(state, *m);
  if (!model) return;
  double t = 0.0;
  for (auto _ : state) {
    t += 0.01;
    const double w = 0.5 + 0.5 * std::sin(t);
    auto clip = model->synthesize(
        {Eigen::VectorXd::Constant(5, 0.2), Eigen::Vector2d(w, 1.0 - w), Eigen::VectorXd::Constant(4, 0.25)});
    benchmark::DoNotOptimize(clip->values.data());
  }
}
BENCHMARK(BM_SliderMove)->Unit(benchmark::kMicrosecond);

// A slider move as `synth` and the export make it (morph/clip_synthesis.h): blended timing and skeleton, the
// contact vote and the footplant cleanup at 120 Hz, beside the plain synthesis in the same iteration:
// usable_over_plain, and usable_ms against the 1.7 ms (a tenth of a 60 Hz frame) a live slider drag allows.
void BM_UsableSliderMove(benchmark::State& state) {
  const mm::Manifest* m = reachOrSkip(state);
  if (!m) return;
  auto model = slidingModel(state, meanTemplateManifest(*m));
  if (!model) return;
  using Clock = std::chrono::steady_clock;
  double plain = 0.0, usable = 0.0, t = 0.0;
  long n = 0;
  for (auto _ : state) {
    t += 0.01;
    const double w = 0.5 + 0.5 * std::sin(t);
    const std::vector<Eigen::VectorXd> weights = {Eigen::VectorXd::Constant(5, 0.2), Eigen::Vector2d(w, 1.0 - w),
                                                  Eigen::VectorXd::Constant(4, 0.25)};
    const auto t0 = Clock::now();
    auto a = model->synthesize(weights);
    const auto t1 = Clock::now();
    auto b = mm::synthesizeClip(*model, weights);
    const auto t2 = Clock::now();
    if (!a || !b) {
      state.SkipWithError("synthesis failed");
      return;
    }
    benchmark::DoNotOptimize(b->motion.values.data());
    plain += std::chrono::duration<double>(t1 - t0).count();
    usable += std::chrono::duration<double>(t2 - t1).count();
    ++n;
  }
  state.counters["usable_over_plain"] = usable / plain;
  state.counters["usable_ms"] = 1e3 * usable / static_cast<double>(std::max(1L, n));
}
BENCHMARK(BM_UsableSliderMove)->Unit(benchmark::kMicrosecond);

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
