// Physics features (CoM, its acceleration, angular momentum, flight phases) over every HDM05 clip, in frames per
// second, beside the baseline of parsing the same clips from in-memory bytes (AMC text -> Motion) in the same run.
// After the runs it prints "features cost / parse cost" (CPU time: the machine may be shared).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/base/file_io.h"
#include "core/io/amc.h"
#include "core/io/asf.h"
#include "core/io/clip_io.h"
#include "core/io/skeleton_builder.h"
#include "core/motion/kinematics.h"
#include "core/physics/physics_features.h"

namespace {

namespace fs = std::filesystem;

struct Corpus {
  std::vector<mm::Skeleton> skeletons;  // one per actor
  std::vector<std::string> amcText;     // every clip's bytes
  std::vector<size_t> skeletonOf;       // clip -> skeleton
  std::vector<mm::Motion> motions;      // parsed once, for the features benchmark
  long long frames = 0;
};

fs::path dataRoot() {
  if (const char* e = std::getenv("MODEMORPH_DATA"); e && *e) return e;
  return fs::path(MODEMORPH_SOURCE_DIR) / ".." / "shared" / "mocap";
}

const Corpus& corpus() {
  static const Corpus c = [] {
    Corpus k;
    const fs::path root = dataRoot() / "hdm05";
    std::map<std::string, size_t> byAsf;
    std::vector<fs::path> amcs;
    if (fs::exists(root / "amc"))
      for (const auto& e : fs::recursive_directory_iterator(root / "amc"))
        if (e.path().extension() == ".amc") amcs.push_back(e.path());
    std::sort(amcs.begin(), amcs.end());
    for (const fs::path& amc : amcs) {
      auto asf = mm::pairedAsf(amc);
      if (!asf) continue;
      const std::string key = asf->string();
      if (!byAsf.count(key)) {
        auto s = mm::loadAsf(*asf);
        if (!s) continue;
        byAsf[key] = k.skeletons.size();
        k.skeletons.push_back(std::move(*s));
      }
      auto text = mm::readFile(amc);
      if (!text) continue;
      const size_t si = byAsf[key];
      auto raw = mm::parseAmc(*text, amc.string());
      if (!raw) continue;
      auto motion = mm::buildMotion(*raw, k.skeletons[si], 120.0);
      if (!motion) continue;
      k.frames += motion->frameCount();
      k.motions.push_back(std::move(*motion));
      k.amcText.push_back(std::move(*text));
      k.skeletonOf.push_back(si);
    }
    std::fprintf(stderr, "HDM05 corpus: %zu clips, %lld frames, %zu skeletons\n", k.amcText.size(), k.frames,
                 k.skeletons.size());
    return k;
  }();
  return c;
}

double gParseSecondsPerFrame = 0.0, gFeatureSecondsPerFrame = 0.0;

void BM_ParseAmcFromMemory(benchmark::State& state) {
  const Corpus& c = corpus();
  if (c.amcText.empty()) {
    state.SkipWithError("no HDM05 data");
    return;
  }
  for (auto _ : state) {
    for (size_t i = 0; i < c.amcText.size(); ++i) {
      auto raw = mm::parseAmc(c.amcText[i], "bench.amc");
      auto motion = mm::buildMotion(*raw, c.skeletons[c.skeletonOf[i]], 120.0);
      benchmark::DoNotOptimize(motion);
    }
  }
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(c.frames), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_PhysicsFeatures(benchmark::State& state) {
  const Corpus& c = corpus();
  if (c.motions.empty()) {
    state.SkipWithError("no HDM05 data");
    return;
  }
  mm::PhysicsOptions options;
  options.segmentMomenta = state.range(0) != 0;
  for (auto _ : state) {
    for (size_t i = 0; i < c.motions.size(); ++i) {
      auto f = mm::computePhysicsFeatures(c.skeletons[c.skeletonOf[i]], c.motions[i], options);
      benchmark::DoNotOptimize(f);
    }
  }
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(c.frames), benchmark::Counter::kIsIterationInvariantRate);
}

// Forward kinematics alone (every joint's world pose, every frame): the part of the features that is not physics.
void BM_ForwardKinematics(benchmark::State& state) {
  const Corpus& c = corpus();
  if (c.motions.empty()) {
    state.SkipWithError("no HDM05 data");
    return;
  }
  mm::Pose pose;
  for (auto _ : state) {
    for (size_t i = 0; i < c.motions.size(); ++i) {
      const mm::Motion& m = c.motions[i];
      for (int f = 0; f < m.frameCount(); ++f) {
        mm::computePose(c.skeletons[c.skeletonOf[i]], m.values.row(f).data(), pose);
        benchmark::DoNotOptimize(pose.origin.data());
      }
    }
  }
  state.counters["frames/s"] =
      benchmark::Counter(static_cast<double>(c.frames), benchmark::Counter::kIsIterationInvariantRate);
}

BENCHMARK(BM_ParseAmcFromMemory)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_ForwardKinematics)->Unit(benchmark::kMillisecond)->MinTime(2.0);
BENCHMARK(BM_PhysicsFeatures)->Arg(0)->Arg(1)->ArgName("segments")->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Records the per-frame costs so main() can print the ratio.
class RatioReporter : public benchmark::ConsoleReporter {
 public:
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      const double perFrame = r.GetAdjustedCPUTime() / benchmark::GetTimeUnitMultiplier(r.time_unit) /
                              static_cast<double>(std::max<long long>(1, corpus().frames));
      const std::string name = r.benchmark_name();
      if (name.find("ParseAmc") != std::string::npos) gParseSecondsPerFrame = perFrame;
      if (name.find("PhysicsFeatures/segments:1") != std::string::npos) gFeatureSecondsPerFrame = perFrame;
    }
    ConsoleReporter::ReportRuns(runs);
  }
};

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  RatioReporter reporter;
  benchmark::RunSpecifiedBenchmarks(&reporter);
  if (gParseSecondsPerFrame > 0.0 && gFeatureSecondsPerFrame > 0.0)
    std::printf(
        "features (CoM, acceleration, angular momentum with segments, flight) / AMC parse from memory: "
        "%.3f  (%.0f vs %.0f frames/s)\n",
        gFeatureSecondsPerFrame / gParseSecondsPerFrame, 1.0 / gFeatureSecondsPerFrame, 1.0 / gParseSecondsPerFrame);
  benchmark::Shutdown();
  return 0;
}
