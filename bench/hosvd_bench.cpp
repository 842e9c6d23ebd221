// Speed of the multi-mode model, each figure beside a baseline measured in the same run:
//  - ST-HOSVD of random tensors (81,62,5,4,3), (240,62,20,8,6), (120,93,40,10,5) (0.3M, 14.3M, 22.3M entries;
//    fixed seed) at ranks (I0/4, I1/2, full natural modes), beside one Gram product Y*Y^T of the largest
//    unfolding (mode 0 of the largest tensor, 120 x 186000, a plain Eigen GEMM) and our gram() of it.
//  - Synthesis of one whole clip (81 frames x 62 DOFs) after a weight change from truncated models (frame-dof
//    core 20x26x5x4x3, data core 25x5x4x3), beside copying the clip's 5022 numbers once; the goal is under a
//    tenth of a 60 Hz frame (1.667 ms): the counter "of_budget" is time / 1.667 ms.
// Ratios: run with --benchmark_format=json or read the console times; the lead's table lists them.
#include <benchmark/benchmark.h>

#include <cstring>
#include <map>
#include <random>

#include "core/tensor/hosvd.h"
#include "core/tensor/synthesis.h"
#include "core/tensor/tensor.h"

namespace {

using mm::Tensor;
using mm::TensorDims;

Tensor randomTensor(const TensorDims& dims, unsigned seed) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  Tensor t(dims);
  for (Eigen::Index i = 0; i < t.size(); ++i) t.data()[i] = u(rng);
  return t;
}

const TensorDims& sizeFor(int which) {
  static const TensorDims sizes[3] = {{81, 62, 5, 4, 3}, {240, 62, 20, 8, 6}, {120, 93, 40, 10, 5}};
  return sizes[which];
}

// One tensor alive at a time keeps memory to the largest (178 MB) plus the ST-HOSVD's first projection.
const Tensor& tensorFor(int which) {
  static int cached = -1;
  static Tensor t;
  if (cached != which) {
    t = Tensor();
    t = randomTensor(sizeFor(which), 1234u + static_cast<unsigned>(which));
    cached = which;
  }
  return t;
}

void BM_StHosvd(benchmark::State& state) {
  const Tensor& x = tensorFor(static_cast<int>(state.range(0)));
  mm::HosvdOptions o;
  o.ranks = x.dims();
  o.ranks[0] = std::max<Eigen::Index>(1, x.dim(0) / 4);
  o.ranks[1] = std::max<Eigen::Index>(1, x.dim(1) / 2);
  for (auto _ : state) {
    auto m = mm::computeHosvd(x, o);
    benchmark::DoNotOptimize(m.value().core.data());
  }
  state.SetLabel(mm::dimsString(x.dims()) + " -> " + mm::dimsString(o.ranks));
  state.counters["entries"] = static_cast<double>(x.size());
}
BENCHMARK(BM_StHosvd)->Arg(0)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_GramGemmLargestUnfolding(benchmark::State& state) {
  const Tensor& x = tensorFor(2);
  const Eigen::Map<const Eigen::MatrixXd> y(x.data(), x.dim(0), x.size() / x.dim(0));  // X_(0)
  Eigen::MatrixXd g(x.dim(0), x.dim(0));
  for (auto _ : state) {
    g.noalias() = y * y.transpose();
    benchmark::DoNotOptimize(g.data());
  }
  state.SetLabel("Eigen GEMM X_(0) X_(0)^T, 120 x 186000");
}
BENCHMARK(BM_GramGemmLargestUnfolding)->Unit(benchmark::kMillisecond)->Iterations(3);

void BM_GramOursLargestUnfolding(benchmark::State& state) {
  const Tensor& x = tensorFor(2);
  for (auto _ : state) {
    Eigen::MatrixXd g = mm::gram(x, 0);
    benchmark::DoNotOptimize(g.data());
  }
  state.SetLabel("mm::gram (symmetric rank update), mode 0");
}
BENCHMARK(BM_GramOursLargestUnfolding)->Unit(benchmark::kMillisecond)->Iterations(3);

struct SynthCase {
  mm::Synthesizer synth;
  std::vector<Eigen::VectorXd> weights;
};

SynthCase makeSynth(bool dataMode) {
  const Tensor x = randomTensor({81, 62, 5, 4, 3}, 99);
  const Tensor y = dataMode ? x.reshaped({81 * 62, 5, 4, 3}) : x;
  mm::HosvdOptions o;
  o.ranks = dataMode ? TensorDims{25, 5, 4, 3} : TensorDims{20, 26, 5, 4, 3};
  const mm::TuckerModel m = *mm::computeHosvd(y, o);
  std::vector<bool> natural(static_cast<size_t>(y.order()), true);
  natural[0] = false;
  if (!dataMode) natural[1] = false;
  SynthCase c{*mm::Synthesizer::make(m, natural), {}};
  c.weights.resize(natural.size());
  const int first = dataMode ? 1 : 2;
  c.weights[static_cast<size_t>(first)] = mm::meanWeights(5);
  c.weights[static_cast<size_t>(first + 1)] = mm::oneHotWeights(4, 1);
  c.weights[static_cast<size_t>(first + 2)] = mm::meanWeights(3);
  return c;
}

void runSynth(benchmark::State& state, bool dataMode) {
  SynthCase c = makeSynth(dataMode);
  Eigen::VectorXd out(c.synth.outputSize());
  const size_t actor = dataMode ? 1 : 2;
  double t = 0.0;
  for (auto _ : state) {
    t = t >= 1.0 ? 0.0 : t + 0.01;  // a slider move between actors 0 and 1 before every synthesis
    c.weights[actor].setZero();
    c.weights[actor](0) = 1.0 - t;
    c.weights[actor](1) = t;
    if (!c.synth.run(c.weights, out)) state.SkipWithError("synthesis failed");
    benchmark::DoNotOptimize(out.data());
    benchmark::ClobberMemory();
  }
  state.counters["of_budget"] = benchmark::Counter(
      static_cast<double>(state.iterations()) / 600.0,
      benchmark::Counter::kIsRate | benchmark::Counter::kInvert);  // seconds per iteration / (1/600 s)
  state.SetLabel(dataMode ? "data core 25x5x4x3 -> 5022" : "frame-dof core 20x26x5x4x3 -> 81x62");
}

void BM_SynthClipFrameDof(benchmark::State& state) { runSynth(state, false); }
void BM_SynthClipData(benchmark::State& state) { runSynth(state, true); }
BENCHMARK(BM_SynthClipFrameDof)->Unit(benchmark::kMicrosecond);
BENCHMARK(BM_SynthClipData)->Unit(benchmark::kMicrosecond);

void BM_CopyClipOnce(benchmark::State& state) {
  const Tensor src = randomTensor({81, 62}, 5);
  Eigen::VectorXd dst(src.size());
  for (auto _ : state) {
    std::memcpy(dst.data(), src.data(), static_cast<size_t>(src.size()) * sizeof(double));
    benchmark::DoNotOptimize(dst.data());
    benchmark::ClobberMemory();
  }
  state.SetLabel("memcpy of 81x62 doubles");
}
BENCHMARK(BM_CopyClipOnce)->Unit(benchmark::kMicrosecond);

// For contrast: reconstructing every clip of the truncated frame-dof model and picking one.
void BM_FullReconstructFrameDof(benchmark::State& state) {
  const Tensor x = randomTensor({81, 62, 5, 4, 3}, 99);
  mm::HosvdOptions o;
  o.ranks = {20, 26, 5, 4, 3};
  const mm::TuckerModel m = *mm::computeHosvd(x, o);
  for (auto _ : state) {
    Tensor r = mm::reconstruct(m);
    benchmark::DoNotOptimize(r.data());
  }
}
BENCHMARK(BM_FullReconstructFrameDof)->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
