#include "core/align/dtw_barycenter.h"

#include <cmath>
#include <optional>
#include <string>

#include "core/align/feature_distance.h"
#include "core/base/parallel.h"

namespace mm {

namespace {

// Every take aligned to `templ`; the mean path cost, or the first failing take's error.
Result<double> alignTakes(const std::vector<FeatureMatrix>& takes, const FeatureMatrix& templ,
                          const AlignFunction& align, int threads, std::vector<WarpPath>& paths) {
  paths.assign(takes.size(), {});
  std::vector<std::optional<Error>> failed(takes.size());
  std::vector<double> cost(takes.size(), 0.0);
  parallelFor(takes.size(), workerCount(threads, takes.size()), [&](std::size_t k) {
    auto p = align(templ, takes[k]);
    if (!p) return void(failed[k] = p.error());
    cost[k] = pathCost(templ, takes[k], *p);
    paths[k] = std::move(*p);
  });
  double sum = 0.0;
  for (std::size_t k = 0; k < takes.size(); ++k) {
    if (failed[k]) return makeError("template take " + std::to_string(k + 1) + ": " + failed[k]->message);
    sum += cost[k];
  }
  return sum / static_cast<double>(takes.size());
}

// The take whose DTW costs to all the others sum least (ties: the first). Ranked by the plain DTW cost (steps
// (1,0), (0,1), (1,1), cost only, linear memory), whatever aligner the rounds use: k (k - 1) / 2 pairs are the
// bulk of the work, and the start only needs to be a central take.
Result<int> medoidTake(const std::vector<FeatureMatrix>& takes, int threads) {
  const std::size_t n = takes.size();
  std::vector<std::pair<std::size_t, std::size_t>> pairs;
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = a + 1; b < n; ++b) pairs.emplace_back(a, b);
  std::vector<double> cost(pairs.size(), 0.0);
  std::vector<std::optional<Error>> failed(pairs.size());
  parallelFor(pairs.size(), workerCount(threads, pairs.size()), [&](std::size_t k) {
    auto r = exactDtwCost(takes[pairs[k].first], takes[pairs[k].second]);
    if (!r) return void(failed[k] = r.error());
    cost[k] = r->cost;
  });
  std::vector<double> total(n, 0.0);
  for (std::size_t k = 0; k < pairs.size(); ++k) {
    if (failed[k]) return *failed[k];
    total[pairs[k].first] += cost[k];
    total[pairs[k].second] += cost[k];
  }
  int best = 0;
  for (std::size_t k = 1; k < n; ++k)
    if (total[k] < total[static_cast<std::size_t>(best)]) best = static_cast<int>(k);
  return best;
}

// Each template row: the normalised sum of the take rows matched with it.
FeatureMatrix averageAlong(const std::vector<FeatureMatrix>& takes, const std::vector<WarpPath>& paths,
                           const FeatureMatrix& templ) {
  FeatureMatrix sum = FeatureMatrix::Zero(templ.rows(), templ.cols());
  for (std::size_t k = 0; k < takes.size(); ++k)
    for (const PathStep& s : paths[k]) sum.row(s.i) += takes[k].row(s.j);
  for (Eigen::Index r = 0; r < sum.rows(); ++r)
    if (sum.row(r).squaredNorm() == 0.0) sum.row(r) = templ.row(r);  // rows that cancel keep their value
  normaliseRows(sum);
  return sum;
}

}  // namespace

FeatureMatrix resampleFeatures(const FeatureMatrix& f, int frames) {
  const Eigen::Index n = f.rows();
  FeatureMatrix out(frames, f.cols());
  for (int r = 0; r < frames; ++r) {
    const double t = frames > 1 ? r * double(n - 1) / (frames - 1) : 0.0;
    const Eigen::Index f0 = std::min<Eigen::Index>(static_cast<Eigen::Index>(std::floor(t)), n - 1);
    const Eigen::Index f1 = std::min<Eigen::Index>(f0 + 1, n - 1);
    const double u = t - static_cast<double>(f0);
    out.row(r) = (1.0 - u) * f.row(f0) + u * f.row(f1);
  }
  normaliseRows(out);
  return out;
}

Result<Barycenter> dtwBarycenter(const std::vector<FeatureMatrix>& takes, const AlignFunction& align,
                                 const BarycenterOptions& options) {
  if (takes.empty()) return makeError("template: no take to average");
  double frames = 0.0;
  for (const FeatureMatrix& t : takes) {
    if (t.rows() < 2 || t.cols() != takes[0].cols() || t.cols() == 0)
      return makeError("template: every take needs at least 2 frames and the same feature dimensions");
    frames += static_cast<double>(t.rows());
  }
  if (options.frames < 0 || options.maxIterations < 0 || !(options.tolerance >= 0.0))
    return makeError("template: frames, iterations and tolerance must not be negative");
  const int length =
      options.frames > 0 ? options.frames : std::max(2, static_cast<int>(std::lround(frames / double(takes.size()))));
  Barycenter out;
  auto medoid = medoidTake(takes, options.threads);
  if (!medoid) return medoid.error();
  out.medoid = *medoid;
  out.mean = resampleFeatures(takes[static_cast<std::size_t>(out.medoid)], length);
  auto cost = alignTakes(takes, out.mean, align, options.threads, out.paths);
  if (!cost) return cost.error();
  out.meanCost.push_back(*cost);
  for (int round = 0; round < options.maxIterations; ++round) {
    FeatureMatrix next = averageAlong(takes, out.paths, out.mean);
    std::vector<WarpPath> paths;
    auto c = alignTakes(takes, next, align, options.threads, paths);
    if (!c) return c.error();
    const double before = out.meanCost.back();
    if (*c >= before) break;  // no gain (the aligner is not exact: IMDTW, a slope limit): keep the last template
    out.mean = std::move(next);
    out.paths = std::move(paths);
    out.meanCost.push_back(*c);
    if (before - *c < options.tolerance * before) break;
  }
  return out;
}

}  // namespace mm
