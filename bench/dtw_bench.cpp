// Exact DTW against IMDTW on two feature sequences of 1 000, 10 000 and 100 000 frames, in one run.
//
// Inputs (dtw_bench_data.h): window features (com_acc, feet_acc, hands_acc) of real clips from ../shared/mocap,
// looped with a small perturbation to reach n frames; synthetic smooth signals when the data is absent (said on
// stdout). Reported per benchmark: time, `cells` (local costs evaluated per run), `cells_per_s`, `peak_bytes`
// (bytes held by the DTW's own structures), `cost`. Exact DTW with the full matrix runs at 1 000 only; the
// linear-memory cost-only exact DTW at 1 000 and 10 000 (at 100 000 it would take 10^10 cells: its time is
// estimated from its cells/s at 10 000). Baselines: `PlainSum` sums the same local costs with the same row
// kernel (no recurrence). After the runs a summary prints the ratios.
// Ratios use CPU time (single-threaded code; the machine is shared, so wall time is noisier).
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <string>

#include "core/align/dtw.h"
#include "core/align/imdtw.h"
#include "dtw_bench_data.h"

namespace {

using mm::FeatureMatrix;

const mm::bench::SequencePair& pairOf(int n) {
  static std::map<int, mm::bench::SequencePair> cache;
  auto it = cache.find(n);
  if (it == cache.end()) it = cache.emplace(n, mm::bench::makeSequences(n)).first;
  return it->second;
}

void report(benchmark::State& state, const mm::DtwResult& r) {
  state.counters["cells"] = static_cast<double>(r.cellsEvaluated);
  state.counters["cells_per_s"] =
      benchmark::Counter(static_cast<double>(r.cellsEvaluated), benchmark::Counter::kIsIterationInvariantRate);
  state.counters["peak_bytes"] = static_cast<double>(r.bytesAllocated);
  state.counters["cost"] = r.cost;
}

void BM_ExactFull(benchmark::State& state) {
  const auto& p = pairOf(static_cast<int>(state.range(0)));
  mm::DtwResult last;
  for (auto _ : state) {
    auto r = mm::exactDtw(p.a, p.b);
    benchmark::DoNotOptimize(r);
    last = std::move(r).value();
  }
  report(state, last);
}

void BM_ExactCost(benchmark::State& state) {
  const auto& p = pairOf(static_cast<int>(state.range(0)));
  mm::DtwResult last;
  for (auto _ : state) {
    auto r = mm::exactDtwCost(p.a, p.b);
    benchmark::DoNotOptimize(r);
    last = std::move(r).value();
  }
  report(state, last);
}

void BM_Imdtw(benchmark::State& state) {
  const auto& p = pairOf(static_cast<int>(state.range(0)));
  mm::ImdtwOptions opt;
  opt.radius = static_cast<int>(state.range(1));
  opt.coarsestFrames = static_cast<int>(state.range(2));
  mm::DtwResult last;
  for (auto _ : state) {
    auto r = mm::imdtw(p.a, p.b, opt);
    benchmark::DoNotOptimize(r);
    last = std::move(r).value().dtw;
  }
  report(state, last);
}

// The baseline: the same local costs, computed by the same row kernel, only summed.
void BM_PlainSum(benchmark::State& state) {
  const auto& p = pairOf(static_cast<int>(state.range(0)));
  const int n = static_cast<int>(p.a.rows()), m = static_cast<int>(p.b.rows());
  Eigen::VectorXd row(m);
  double sum = 0.0;
  for (auto _ : state) {
    sum = 0.0;
    for (int i = 0; i < n; ++i) {
      row.noalias() = p.b * p.a.row(i).transpose();
      row = (1.0 - row.array()).matrix();
      sum += row.sum();
    }
    benchmark::DoNotOptimize(sum);
  }
  mm::DtwResult r;
  r.cellsEvaluated = std::int64_t{n} * m;
  r.cost = sum;
  report(state, r);
}

BENCHMARK(BM_PlainSum)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExactFull)->Arg(1000)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_ExactCost)->Arg(1000)->Arg(10000)->Unit(benchmark::kMillisecond);
// IMDTW at tube radius 8 (the library default), 16 and 32; coarsest level of at least 32 or 256 windows.
BENCHMARK(BM_Imdtw)->ArgsProduct({{1000, 10000, 100000}, {8, 16, 32}, {32, 256}})->Unit(benchmark::kMillisecond);

// Collects every run so the summary can form the ratios of the issue.
class SummaryReporter : public benchmark::ConsoleReporter {
 public:
  struct Row {
    double seconds = 0.0;
    std::map<std::string, double> counters;
  };
  std::map<std::string, Row> rows;
  void ReportRuns(const std::vector<Run>& runs) override {
    for (const Run& r : runs) {
      Row row;
      row.seconds = r.GetAdjustedCPUTime() / benchmark::GetTimeUnitMultiplier(r.time_unit);
      for (const auto& [k, c] : r.counters) row.counters[k] = c.value;
      rows[r.benchmark_name()] = row;
    }
    ConsoleReporter::ReportRuns(runs);
  }
  const Row* get(const std::string& name) const {
    auto it = rows.find(name);
    return it == rows.end() ? nullptr : &it->second;
  }
};

void printSummary(const SummaryReporter& rep) {
  const auto* exact1 = rep.get("BM_ExactCost/1000");
  const auto* exact10 = rep.get("BM_ExactCost/10000");
  const auto* plain10 = rep.get("BM_PlainSum/10000");
  std::printf("\n== DTW summary (inputs: %s; CPU time)\n", mm::bench::sourceDescription().c_str());
  for (int coarsest : {32, 256})
    for (int radius : {8, 16, 32}) {
      const auto name = [radius, coarsest](int n) {
        char buf[64];
        std::snprintf(buf, sizeof(buf), "BM_Imdtw/%d/%d/%d", n, radius, coarsest);
        return std::string(buf);
      };
      const auto* im1 = rep.get(name(1000));
      const auto* im10 = rep.get(name(10000));
      const auto* im100 = rep.get(name(100000));
      std::printf("-- IMDTW radius %d, coarsest level >= %d windows\n", radius, coarsest);
      if (exact1 && im1)
        std::printf("n=1000:   IMDTW cost / exact cost - 1 = %+.4f%%, cells ratio %.1fx, time ratio %.1fx\n",
                    100.0 * (im1->counters.at("cost") / exact1->counters.at("cost") - 1.0),
                    exact1->counters.at("cells") / im1->counters.at("cells"), exact1->seconds / im1->seconds);
      if (exact10 && im10) {
        std::printf("n=10000:  IMDTW cost / exact cost - 1 = %+.4f%% (goal within 1%%)\n",
                    100.0 * (im10->counters.at("cost") / exact10->counters.at("cost") - 1.0));
        std::printf("n=10000:  exact/IMDTW cells %.1fx (goal >= 50x), time %.1fx (goal >= 20x)\n",
                    exact10->counters.at("cells") / im10->counters.at("cells"), exact10->seconds / im10->seconds);
      }
      if (im10 && im100)
        std::printf("10000 -> 100000: IMDTW time x%.2f, peak memory x%.2f (goal <= 12x); %.3g cells/s at 100000\n",
                    im100->seconds / im10->seconds, im100->counters.at("peak_bytes") / im10->counters.at("peak_bytes"),
                    im100->counters.at("cells_per_s"));
    }
  if (exact10) {
    const double rate = exact10->counters.at("cells_per_s");
    std::printf(
        "n=100000: exact DTW not run (1e10 cells); estimated from its cells/s %.3g: %.1f s, full matrix %.0f GB\n",
        rate, 1e10 / rate, 1e10 * 8 / 1e9);
  }
  if (exact10 && plain10)
    std::printf("n=10000:  exact DTW cost-only %.3g cells/s, plain sum %.3g cells/s: speed ratio %.2f (goal > 0.5)\n",
                exact10->counters.at("cells_per_s"), plain10->counters.at("cells_per_s"),
                exact10->counters.at("cells_per_s") / plain10->counters.at("cells_per_s"));
}

}  // namespace

int main(int argc, char** argv) {
  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 1;
  std::printf("DTW bench inputs: %s\n", mm::bench::sourceDescription().c_str());
  SummaryReporter rep;
  benchmark::RunSpecifiedBenchmarks(&rep);
  printSummary(rep);
  benchmark::Shutdown();
  return 0;
}
