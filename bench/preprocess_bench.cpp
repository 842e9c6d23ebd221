// The preprocessing chain (Lee-Shin filter binomial 5, normalise, resample 120 -> 30 Hz, channels -> quaternions ->
// channels) over every HDM05 clip, beside parsing the same clips from in-memory AMC text (readAmc, the one-pass
// reader loadAmc uses, with the already built skeleton; also the slower two-step parseAmc + buildMotion),
// measured in the same run. Counter `frames_per_second` counts input frames.
// BM_ChainVsParse times both in each iteration and reports chain_over_parse = chain time / parse time (goal < 1),
// wall-clock and (chain_over_parse_cpu) in CPU time of the thread;
// with Arg(1) the chain also computes the physics features (physics_features.h, defaults) on the filtered,
// normalised 120 Hz clip (one extra quaternion -> channel conversion at 120 Hz) before resampling, with Arg(2) on
// the 30 Hz result. The features use each skeleton's body model (anthropometry.h), built once with the skeleton.
// BM_ChainVsParsePerClip runs the Arg(2) chain clip by clip right after parsing that clip, as the tool loads and
// preprocesses a cell (the fresh Motion still in cache; in BM_ChainVsParse the chain reads every clip from memory).
// BM_ToMotion30VsParse times the quaternion -> channel conversion at 30 Hz alone.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <ctime>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "core/base/file_io.h"
#include "core/dataset/data_root.h"
#include "core/io/amc.h"
#include "core/io/asf.h"
#include "core/io/clip_io.h"
#include "core/io/skeleton_builder.h"
#include "core/physics/physics_features.h"
#include "core/preprocess/preprocess.h"

namespace {

namespace fs = std::filesystem;

struct Corpus {
  std::vector<mm::Skeleton> skeletons;
  std::vector<mm::BodyModel> bodies;  // per skeleton, built once like the skeleton (the parse gets it built too)
  std::vector<std::string> amcText;   // in-memory AMC files
  std::vector<int> skeletonOf;        // index into skeletons per clip
  std::vector<mm::Motion> motions;    // parsed once, input of the chain
  long frames = 0;
};

const Corpus& corpus() {
  static const Corpus c = [] {
    Corpus k;
    const fs::path root = mm::defaultDataRoot() / "hdm05" / "amc";
    std::vector<fs::path> files;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(root, ec); !ec && it != fs::recursive_directory_iterator(); ++it)
      if (it->path().extension() == ".amc") files.push_back(it->path());
    std::sort(files.begin(), files.end());
    std::map<std::string, int> asfIndex;
    for (const fs::path& f : files) {
      auto asf = mm::pairedAsf(f);
      if (!asf) continue;
      auto found = asfIndex.find(asf->string());
      if (found == asfIndex.end()) {
        auto s = mm::loadAsf(*asf);
        if (!s) continue;
        found = asfIndex.emplace(asf->string(), static_cast<int>(k.skeletons.size())).first;
        auto body = mm::buildBodyModel(*s);
        if (!body) continue;
        k.bodies.push_back(std::move(*body));
        k.skeletons.push_back(std::move(*s));
      }
      auto text = mm::readFile(f);
      if (!text) continue;
      auto raw = mm::parseAmc(*text, f.string());
      if (!raw) continue;
      auto m = mm::buildMotion(*raw, k.skeletons[static_cast<size_t>(found->second)], 120.0, f.stem().string());
      if (!m) continue;
      k.frames += m->frameCount();
      k.amcText.push_back(std::move(*text));
      k.skeletonOf.push_back(found->second);
      k.motions.push_back(std::move(*m));
    }
    std::fprintf(stderr, "HDM05 corpus: %zu clips, %ld frames, %zu skeletons\n", k.motions.size(), k.frames,
                 k.skeletons.size());
    return k;
  }();
  return c;
}

double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

// The parse that loadAmc does: the one-pass reader.
double parseAll(const Corpus& c) {
  double sum = 0.0;
  for (size_t i = 0; i < c.amcText.size(); ++i) {
    auto m = mm::readAmc(c.amcText[i], "bench.amc", c.skeletons[static_cast<size_t>(c.skeletonOf[i])], 120.0);
    sum += m->values(0, 0);
  }
  return sum;
}

// The two-step path (text -> RawAmc -> Motion), which readAmc falls back to on anything unusual.
double parseAllTwoStep(const Corpus& c) {
  double sum = 0.0;
  for (size_t i = 0; i < c.amcText.size(); ++i) {
    auto raw = mm::parseAmc(c.amcText[i], "bench.amc");
    auto m = mm::buildMotion(*raw, c.skeletons[static_cast<size_t>(c.skeletonOf[i])], 120.0);
    sum += m->values(0, 0);
  }
  return sum;
}

double chainWithFeatures(const Corpus& c, const mm::PreprocessOptions& o) {
  double sum = 0.0;
  for (size_t i = 0; i < c.motions.size(); ++i) {
    const mm::Skeleton& s = c.skeletons[static_cast<size_t>(c.skeletonOf[i])];
    auto q = mm::toQuatMotion(s, c.motions[i]);
    (void)mm::filterLeeShin(*q, o.filterOptions);
    (void)mm::normalizeRootAndFacing(s, *q, o.normalizeOptions);
    const mm::Motion m120 = mm::toMotion(*q, c.motions[i].values.row(0).data());
    auto features = mm::computePhysicsFeatures(c.bodies[static_cast<size_t>(c.skeletonOf[i])], s, m120);
    auto r = mm::resample(*q, o.fps);
    const mm::Motion m30 = mm::toMotion(*r, m120.values.row(0).data());
    sum += m30.values(0, 0) + features->com(0, 1);
  }
  return sum;
}

// The chain as preprocess runs it (filter at the kept frames, resample, normalise), then the physics features of
// the 30 Hz clip (where the paper's DTW uses them).
double chainWithFeatures30(const Corpus& c, const mm::PreprocessOptions& o) {
  double sum = 0.0;
  for (size_t i = 0; i < c.motions.size(); ++i) {
    const mm::Skeleton& s = c.skeletons[static_cast<size_t>(c.skeletonOf[i])];
    auto m30 = mm::preprocess(s, c.motions[i], o);
    auto features = mm::computePhysicsFeatures(c.bodies[static_cast<size_t>(c.skeletonOf[i])], s, *m30);
    sum += m30->values(0, 0) + features->com(0, 1);
  }
  return sum;
}

double chainAll(const Corpus& c, const mm::PreprocessOptions& o) {
  double sum = 0.0;
  for (size_t i = 0; i < c.motions.size(); ++i) {
    auto m = mm::preprocess(c.skeletons[static_cast<size_t>(c.skeletonOf[i])], c.motions[i], o);
    sum += m->values(0, 0);
  }
  return sum;
}

void report(benchmark::State& state, const Corpus& c) {
  state.counters["frames_per_second"] =
      benchmark::Counter(static_cast<double>(c.frames), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["clips"] = static_cast<double>(c.motions.size());
}

void BM_ParseHdm05(benchmark::State& state) {
  const Corpus& c = corpus();
  if (c.motions.empty()) return state.SkipWithError("no HDM05 clips found (set MODEMORPH_DATA)");
  for (auto _ : state) benchmark::DoNotOptimize(state.range(0) ? parseAllTwoStep(c) : parseAll(c));
  report(state, c);
}
BENCHMARK(BM_ParseHdm05)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_ChainHdm05(benchmark::State& state) {
  const Corpus& c = corpus();
  if (c.motions.empty()) return state.SkipWithError("no HDM05 clips found (set MODEMORPH_DATA)");
  mm::PreprocessOptions o;
  o.filter = state.range(0) & 1;
  o.normalize = state.range(0) & 2;
  o.resample = state.range(0) & 4;
  for (auto _ : state) benchmark::DoNotOptimize(chainAll(c, o));
  report(state, c);
}
// 7: filter + normalise + resample; 1, 2, 4: one step each; 0: conversions only (channels -> quaternions -> channels).
BENCHMARK(BM_ChainHdm05)->Arg(7)->Arg(1)->Arg(2)->Arg(4)->Arg(0)->Unit(benchmark::kMillisecond);

void BM_ChainVsParse(benchmark::State& state) {
  const Corpus& c = corpus();
  if (c.motions.empty()) return state.SkipWithError("no HDM05 clips found (set MODEMORPH_DATA)");
  const mm::PreprocessOptions o;
  double parse = 0.0, chain = 0.0, parseCpu = 0.0, chainCpu = 0.0, twoStepCpu = 0.0;
  using Clock = std::chrono::steady_clock;
  for (auto _ : state) {
    const double s0 = threadCpuSeconds();
    benchmark::DoNotOptimize(parseAllTwoStep(c));
    twoStepCpu += threadCpuSeconds() - s0;
    const auto t0 = Clock::now();
    const double c0 = threadCpuSeconds();
    benchmark::DoNotOptimize(parseAll(c));
    const auto t1 = Clock::now();
    const double c1 = threadCpuSeconds();
    benchmark::DoNotOptimize(state.range(0) == 1   ? chainWithFeatures(c, o)
                             : state.range(0) == 2 ? chainWithFeatures30(c, o)
                                                   : chainAll(c, o));
    const auto t2 = Clock::now();
    const double c2 = threadCpuSeconds();
    parse += std::chrono::duration<double>(t1 - t0).count();
    chain += std::chrono::duration<double>(t2 - t1).count();
    parseCpu += c1 - c0;
    chainCpu += c2 - c1;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["parse_frames_per_second"] = static_cast<double>(c.frames) * n / parse;
  state.counters["chain_frames_per_second"] = static_cast<double>(c.frames) * n / chain;
  state.counters["chain_over_parse"] = chain / parse;            // wall-clock
  state.counters["chain_over_parse_cpu"] = chainCpu / parseCpu;  // CPU time of this thread (the figure to quote)
  state.counters["chain_over_two_step_parse_cpu"] = chainCpu / twoStepCpu;  // against parseAmc + buildMotion
}
// Clip by clip as the tool loads and preprocesses (morph_build: load a cell, preprocess it): each clip parsed,
// then the chain of Arg 2 run on the Motion just made (in cache), each part timed on its own.
void BM_ChainVsParsePerClip(benchmark::State& state) {
  const Corpus& c = corpus();
  if (c.motions.empty()) return state.SkipWithError("no HDM05 clips found (set MODEMORPH_DATA)");
  const mm::PreprocessOptions o;
  double parseCpu = 0.0, chainCpu = 0.0;
  for (auto _ : state) {
    double sum = 0.0;
    for (size_t i = 0; i < c.amcText.size(); ++i) {
      const size_t k = static_cast<size_t>(c.skeletonOf[i]);
      const double t0 = threadCpuSeconds();
      auto m = mm::readAmc(c.amcText[i], "bench.amc", c.skeletons[k], 120.0);
      const double t1 = threadCpuSeconds();
      auto m30 = mm::preprocess(c.skeletons[k], *m, o);
      auto features = mm::computePhysicsFeatures(c.bodies[k], c.skeletons[k], *m30);
      const double t2 = threadCpuSeconds();
      sum += m30->values(0, 0) + features->com(0, 1);
      parseCpu += t1 - t0;
      chainCpu += t2 - t1;
    }
    benchmark::DoNotOptimize(sum);
  }
  state.counters["chain_over_parse_cpu"] = chainCpu / parseCpu;
}
BENCHMARK(BM_ChainVsParsePerClip)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// Arg 0: preprocess only; 1: features on the filtered, normalised 120 Hz clip; 2: features on the 30 Hz result.
BENCHMARK(BM_ChainVsParse)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->MinTime(2.0);

// toMotion (quaternions -> channels with continuity) alone, on every HDM05 clip preprocessed to 30 Hz (the
// QuatMotions made once, outside the timing, seeded with each clip's first frame as preprocess does), beside the
// one-pass parse in the same iteration: tomotion_over_parse_cpu = toMotion time / parse time (CPU of the thread).
void BM_ToMotion30VsParse(benchmark::State& state) {
  const Corpus& c = corpus();
  if (c.motions.empty()) return state.SkipWithError("no HDM05 clips found (set MODEMORPH_DATA)");
  const mm::PreprocessOptions o;
  std::vector<mm::QuatMotion> clips;
  long frames30 = 0;
  for (size_t i = 0; i < c.motions.size(); ++i) {
    const mm::Skeleton& s = c.skeletons[static_cast<size_t>(c.skeletonOf[i])];
    auto q = mm::toQuatMotion(s, c.motions[i]);
    auto p = mm::preprocess(s, std::move(*q), o);
    frames30 += p->frameCount();
    clips.push_back(std::move(*p));
  }
  double parseCpu = 0.0, convertCpu = 0.0;
  for (auto _ : state) {
    const double c0 = threadCpuSeconds();
    benchmark::DoNotOptimize(parseAll(c));
    const double c1 = threadCpuSeconds();
    double sum = 0.0;
    for (size_t i = 0; i < clips.size(); ++i) {
      const mm::Motion m = mm::toMotion(clips[i], c.motions[i].values.row(0).data());
      sum += m.values(m.frameCount() - 1, 5);
    }
    benchmark::DoNotOptimize(sum);
    convertCpu += threadCpuSeconds() - c1;
    parseCpu += c1 - c0;
  }
  const double n = static_cast<double>(state.iterations());
  state.counters["tomotion_frames_per_second"] = static_cast<double>(frames30) * n / convertCpu;
  state.counters["tomotion_ms"] = 1e3 * convertCpu / n;
  state.counters["parse_ms"] = 1e3 * parseCpu / n;
  state.counters["tomotion_over_parse_cpu"] = convertCpu / parseCpu;
}
BENCHMARK(BM_ToMotion30VsParse)->Unit(benchmark::kMillisecond)->MinTime(2.0);

}  // namespace

BENCHMARK_MAIN();
