// AMC parsing speed over every AMC file of the data root (about 90 MB, read into memory first), against two
// baselines measured in the same run: counting '\n' over the same bytes in memory (a `wc -l` equivalent) and the
// real `wc -l` over the files (through popen). Goal: parsing at least a third of the speed of `wc -l`.
// Run: build/bench/parse_bench [--benchmark_filter=...]; the summary with the ratios is printed at the end.
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include <sys/resource.h>

#include "core/base/file_io.h"
#include "core/io/amc.h"
#include "core/io/clip_io.h"

namespace {

namespace fs = std::filesystem;

struct AmcFile {
  fs::path path;
  std::string bytes;
  const mm::Skeleton* skeleton = nullptr;
};

struct Corpus {
  std::map<std::string, mm::Skeleton> skeletons;
  std::vector<AmcFile> files;
  size_t totalBytes = 0;
  std::string wcCommand;
};

fs::path dataRoot() {
  if (const char* env = std::getenv("MODEMORPH_DATA"); env && *env) return env;
  return fs::path(MODEMORPH_SOURCE_DIR) / ".." / "shared" / "mocap";
}

const Corpus& corpus() {
  static const Corpus c = [] {
    Corpus out;
    std::vector<fs::path> paths;
    std::error_code ec;
    for (auto it = fs::recursive_directory_iterator(dataRoot(), ec); !ec && it != fs::recursive_directory_iterator();
         it.increment(ec))
      if (it->is_regular_file() && mm::lowerExtension(it->path()) == ".amc") paths.push_back(it->path());
    std::sort(paths.begin(), paths.end());
    out.wcCommand = "wc -l";
    for (const fs::path& p : paths) {
      mm::Result<fs::path> asf = mm::pairedAsf(p);
      if (!asf) continue;
      auto sk = out.skeletons.find(asf->string());
      if (sk == out.skeletons.end()) {
        mm::Result<mm::Skeleton> s = mm::loadAsf(*asf);
        if (!s) continue;
        sk = out.skeletons.emplace(asf->string(), std::move(s).value()).first;
      }
      mm::Result<std::string> bytes = mm::readFile(p);
      if (!bytes) continue;
      out.totalBytes += bytes->size();
      out.files.push_back({p, std::move(bytes).value(), &sk->second});
      out.wcCommand += " '" + p.string() + "'";
    }
    out.wcCommand += " > /dev/null";
    return out;
  }();
  return c;
}

// The one-pass reader that loadAmc uses (with `code`: the best this CPU has, or the x86-64 baseline only).
size_t parseAll(const Corpus& c, mm::AmcReadCode code = mm::AmcReadCode::kBest) {
  size_t frames = 0;
  for (const AmcFile& f : c.files) {
    mm::Result<mm::Motion> m = mm::readAmc(f.bytes, f.path.string(), *f.skeleton, 120.0, "", mm::kMaxAmcFrames, code);
    if (m) frames += static_cast<size_t>(m->frameCount());
  }
  return frames;
}

// The two-step path (text -> RawAmc -> validate -> Motion) that readAmc falls back to on anything unusual.
size_t parseAllTwoStep(const Corpus& c) {
  size_t frames = 0;
  for (const AmcFile& f : c.files) {
    mm::Result<mm::RawAmc> raw = mm::parseAmc(f.bytes, f.path.string());
    if (!raw) continue;
    mm::Result<mm::Motion> m = mm::buildMotion(*raw, *f.skeleton);
    if (m) frames += static_cast<size_t>(m->frameCount());
  }
  return frames;
}

size_t countLines(const Corpus& c) {
  size_t n = 0;
  for (const AmcFile& f : c.files) {
    const char* p = f.bytes.data();
    const char* end = p + f.bytes.size();
    while ((p = static_cast<const char*>(std::memchr(p, '\n', static_cast<size_t>(end - p)))) != nullptr) {
      ++n;
      ++p;
    }
  }
  return n;
}

bool runWc(const Corpus& c) {
  std::FILE* pipe = popen(c.wcCommand.c_str(), "r");
  if (!pipe) return false;
  char buf[256];
  while (std::fread(buf, 1, sizeof buf, pipe) > 0) {}
  return pclose(pipe) == 0;
}

void BM_ParseAmc(benchmark::State& state) {
  const Corpus& c = corpus();
  if (c.files.empty()) {
    state.SkipWithError("no AMC files found under the data root");
    return;
  }
  for (auto _ : state) benchmark::DoNotOptimize(parseAll(c));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(c.totalBytes));
}
BENCHMARK(BM_ParseAmc)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ParseAmcBaselineCode(benchmark::State& state) {
  const Corpus& c = corpus();
  for (auto _ : state) benchmark::DoNotOptimize(parseAll(c, mm::AmcReadCode::kBaseline));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(c.totalBytes));
}
BENCHMARK(BM_ParseAmcBaselineCode)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_ParseAmcTwoStep(benchmark::State& state) {
  const Corpus& c = corpus();
  for (auto _ : state) benchmark::DoNotOptimize(parseAllTwoStep(c));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(c.totalBytes));
}
BENCHMARK(BM_ParseAmcTwoStep)->Unit(benchmark::kMillisecond)->UseRealTime();

// Only the text -> RawAmc step (no validation, no Motion).
void BM_ParseRawAmcOnly(benchmark::State& state) {
  const Corpus& c = corpus();
  for (auto _ : state)
    for (const AmcFile& f : c.files) benchmark::DoNotOptimize(mm::parseAmc(f.bytes, "x").ok());
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(c.totalBytes));
}
BENCHMARK(BM_ParseRawAmcOnly)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_CountLinesInMemory(benchmark::State& state) {
  const Corpus& c = corpus();
  for (auto _ : state) benchmark::DoNotOptimize(countLines(c));
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(c.totalBytes));
}
BENCHMARK(BM_CountLinesInMemory)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_WcL(benchmark::State& state) {
  const Corpus& c = corpus();
  for (auto _ : state)
    if (!runWc(c)) state.SkipWithError("wc -l failed");
  state.SetBytesProcessed(static_cast<int64_t>(state.iterations()) * static_cast<int64_t>(c.totalBytes));
}
BENCHMARK(BM_WcL)->Unit(benchmark::kMillisecond)->UseRealTime();

double cpuSeconds(int who, bool userOnly = false) {
  rusage u{};
  getrusage(who, &u);
  if (userOnly) return static_cast<double>(u.ru_utime.tv_sec) + 1e-6 * static_cast<double>(u.ru_utime.tv_usec);
  return static_cast<double>(u.ru_utime.tv_sec + u.ru_stime.tv_sec) +
         1e-6 * static_cast<double>(u.ru_utime.tv_usec + u.ru_stime.tv_usec);
}

struct Timing {
  double wall = 1e300;  // best of the runs, seconds
  double cpu = 1e300;   // user + system of this process (or of the children, for wc)
  double user = 1e300;  // user only
};

// Best of `runs`; the machine may be shared, so CPU time is reported beside wall-clock time.
template <class F>
Timing best(int runs, int who, F f) {
  Timing t;
  for (int i = 0; i < runs; ++i) {
    const double c0 = cpuSeconds(who), u0 = cpuSeconds(who, true);
    const auto t0 = std::chrono::steady_clock::now();
    f();
    t.wall = std::min(t.wall, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    t.cpu = std::min(t.cpu, cpuSeconds(who) - c0);
    t.user = std::min(t.user, cpuSeconds(who, true) - u0);
  }
  return t;
}

void printSummary() {
  const Corpus& c = corpus();
  if (c.files.empty()) return;
  const double mb = static_cast<double>(c.totalBytes) / 1e6;
  size_t frames = 0, lines = 0;
  size_t framesTwoStep = 0;
  const Timing parse = best(5, RUSAGE_SELF, [&] { frames = parseAll(c); });
  const Timing baseline = best(5, RUSAGE_SELF, [&] { parseAll(c, mm::AmcReadCode::kBaseline); });
  const Timing twoStep = best(5, RUSAGE_SELF, [&] { framesTwoStep = parseAllTwoStep(c); });
  const Timing memLines = best(5, RUSAGE_SELF, [&] { lines = countLines(c); });
  const Timing wc = best(5, RUSAGE_CHILDREN, [&] { runWc(c); });
  std::printf("\nsummary (best of 5): %zu AMC files, %.1f MB, %zu lines, %zu frames\n", c.files.size(), mb, lines,
              frames);
  std::printf("  %-24s %9s %9s %11s %10s %8s\n", "", "wall s", "MB/s", "cpu s", "MB/cpu-s", "user s");
  auto row = [&](const char* name, const Timing& t) {
    std::printf("  %-24s %9.3f %9.1f %11.3f %10.1f %8.3f\n", name, t.wall, mb / t.wall, t.cpu,
                t.cpu > 0 ? mb / t.cpu : 0.0, t.user);
  };
  row("readAmc (one pass)", parse);
  row("readAmc, baseline code", baseline);
  row("parseAmc + buildMotion", twoStep);
  row("'\\n' count in memory", memLines);
  row("wc -l over the files", wc);
  std::printf("  parse speed / wc -l speed: %.3f wall-clock, %.3f cpu (goal >= 0.333 wall-clock)\n",
              wc.wall / parse.wall, parse.cpu > 0 ? wc.cpu / parse.cpu : 0.0);
  std::printf("  parse speed / wc -l speed, user cpu only: %.3f\n", parse.user > 0 ? wc.user / parse.user : 0.0);
  std::printf("  parse speed / wc -l speed, x86-64 baseline code only: %.3f wall-clock\n", wc.wall / baseline.wall);
  std::printf("  parse speed / in-memory line count: %.3f wall-clock\n", memLines.wall / parse.wall);
  std::printf("  two-step path / wc -l speed: %.3f wall-clock, %.3f cpu (%zu frames)\n", wc.wall / twoStep.wall,
              twoStep.cpu > 0 ? wc.cpu / twoStep.cpu : 0.0, framesTwoStep);
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  printSummary();
  return 0;
}
