#include "core/morph/detail/morph_alignment.h"

#include <algorithm>
#include <atomic>
#include <cmath>
#include <optional>

#include "core/align/dtw_barycenter.h"
#include "core/align/feature_distance.h"
#include "core/align/imdtw.h"
#include "core/align/slope_dtw.h"
#include "core/align/warp.h"
#include "core/base/parallel.h"

namespace mm::detail {

Error cellError(const Manifest& m, const ManifestCell& c, const std::string& what) {
  return makeError(m.file.string(), c.line, 0, "cell (" + m.describe(c.at) + "): " + what);
}

Result<WarpPath> alignmentPath(const AlignmentOptions& options, const FeatureMatrix& reference,
                               const FeatureMatrix& other) {
  for (const int maxRun : {options.maxRun, 0}) {
    if (options.algorithm == "exact") {
      auto r = slopeLimitedDtw(reference, other, maxRun);
      if (r) return std::move(r->path);
      if (maxRun == 0) return r.error();
    } else {
      ImdtwOptions o;
      o.radius = options.radius;
      o.maxRun = maxRun;
      auto r = imdtw(reference, other, o);
      if (r) return std::move(r->dtw.path);
      if (maxRun == 0) return r.error();
    }
  }
  return makeError("alignment: no path");  // not reached: the unconstrained pass returns
}

std::vector<double> stretchTimes(const std::vector<double>& times, int frames) {
  std::vector<double> out(static_cast<std::size_t>(frames));
  const int n = static_cast<int>(times.size());
  for (int t = 0; t < frames; ++t) {
    const double u = frames > 1 ? t * double(n - 1) / (frames - 1) : 0.0;
    const int f0 = std::min(static_cast<int>(std::floor(u)), n - 1);
    const int f1 = std::min(f0 + 1, n - 1);
    const double w = u - f0;
    out[static_cast<std::size_t>(t)] =
        (1.0 - w) * times[static_cast<std::size_t>(f0)] + w * times[static_cast<std::size_t>(f1)];
  }
  return out;
}

namespace {

using CellTimes = std::vector<std::vector<double>>;

// The state of one alignment: the inputs, the per-cell results and errors (first failing cell reported).
struct TimelineRun {
  const AlignmentInputs& in;
  const int frames;  // the reference's: the timeline's length
  CellTimes times;
  std::vector<std::optional<Error>> failed;
  std::atomic<std::size_t> done{0};

  explicit TimelineRun(const AlignmentInputs& i)
      : in(i),
        frames(i.clips[static_cast<std::size_t>(i.referenceCell)].motion.frameCount()),
        times(i.clips.size()),
        failed(i.clips.size()) {}

  bool observed(std::size_t c) const { return in.cells[c] != nullptr; }
  int framesOf(std::size_t c) const { return in.clips[c].motion.frameCount(); }
  const AlignmentOptions& options() const { return in.manifest.alignment; }
  bool cancelled() const { return in.cancelled && in.cancelled(); }
  // Progress: one step per cell for its features and one for its path.
  void step(std::size_t c) {
    if (in.report)
      in.report(static_cast<double>(done++) / static_cast<double>(2 * in.clips.size()),
                "aligning " + in.cells[c]->motion.filename().string());
  }
  Error fail(std::size_t c, const std::string& what) const { return cellError(in.manifest, *in.cells[c], what); }
  std::optional<Error> firstFailure() const {
    for (const std::optional<Error>& e : failed)
      if (e) return e;
    return std::nullopt;
  }
  Result<CellTimes> finish() {
    if (auto e = firstFailure()) return *e;
    return std::move(times);
  }

  // Without DTW: frame k at k (none) or the clip stretched onto the timeline (linear).
  void direct() {
    for (std::size_t c = 0; c < times.size(); ++c) {
      if (!observed(c)) continue;
      const int other = framesOf(c);
      std::vector<double>& t = times[c];
      t.resize(static_cast<std::size_t>(frames));
      if (options().method == AlignmentMethod::kNone) {
        if (other != frames && !options().holdEnds)
          failed[c] = fail(c, "has " + std::to_string(other) + " frames, the reference " + std::to_string(frames) +
                                  "; alignment 'none' needs clips of equal length (use 'linear' or 'dtw')");
        for (int k = 0; k < frames; ++k) t[static_cast<std::size_t>(k)] = std::min(k, other - 1);
      } else {
        for (int k = 0; k < frames; ++k)
          t[static_cast<std::size_t>(k)] = frames > 1 ? k * double(other - 1) / (frames - 1) : 0.0;
      }
    }
  }

  // The raw feature blocks of every observed cell, on the workers.
  std::vector<std::vector<FeatureBlock>> extractAll(const FeatureSet& set) {
    const FeatureExtractor extractor = defaultFeatureExtractor();
    std::vector<std::vector<FeatureBlock>> blocks(times.size());
    parallelFor(times.size(), in.workers, [&](std::size_t c) {
      if (!observed(c)) return;
      if (cancelled()) return void(failed[c] = makeError("model build cancelled"));
      step(c);
      auto b = extractor.extract(set, in.clips[c].skeleton, in.clips[c].motion);
      if (!b) return void(failed[c] = fail(c, "features: " + b.error().what()));
      blocks[c] = std::move(*b);
    });
    return blocks;
  }

  // The paper: every cell's features normalised with the reference's, warped onto the reference take.
  void ontoReferenceTake(const std::vector<std::vector<FeatureBlock>>& blocks) {
    const std::size_t ref = static_cast<std::size_t>(in.referenceCell);
    parallelFor(times.size(), in.workers, [&](std::size_t c) {
      if (!observed(c) || !blocks[ref].size() || !blocks[c].size()) return;
      if (cancelled()) return void(failed[c] = makeError("model build cancelled"));
      step(c);
      if (c == ref) {
        times[c].resize(static_cast<std::size_t>(frames));
        for (int k = 0; k < frames; ++k) times[c][static_cast<std::size_t>(k)] = k;
        return;
      }
      auto f = combineFeatures(blocks[ref], blocks[c]);
      if (!f) return void(failed[c] = fail(c, "features: " + f.error().what()));
      auto path = alignmentPath(options(), windowFeatures(f->a, options().window, options().centreWindow),
                                windowFeatures(f->b, options().window, options().centreWindow));
      if (!path) return void(failed[c] = fail(c, path.error().what()));
      auto t = warpTimes(*path, frames, framesOf(c), Reference::kFirst);
      if (!t) return void(failed[c] = fail(c, t.error().what()));
      times[c] = std::move(*t);
    });
  }

  // The observed cells of each style (the mode named "style"; all cells as one group without it).
  std::vector<std::vector<std::size_t>> styleGroups() const {
    const Manifest& m = in.manifest;
    int styleMode = -1;
    for (std::size_t k = 0; k < m.modes.size(); ++k)
      if (m.modes[k].name == "style") styleMode = static_cast<int>(k);
    const std::size_t groups = styleMode < 0 ? 1 : m.modes[static_cast<std::size_t>(styleMode)].labels.size();
    std::vector<std::vector<std::size_t>> out(groups);
    for (std::size_t c = 0; c < times.size(); ++c)
      if (observed(c))
        out[styleMode < 0 ? 0 : static_cast<std::size_t>(m.cellLabels(c)[static_cast<std::size_t>(styleMode)])]
            .push_back(c);
    return out;
  }

  // Within the group, the cell with the reference's labels but the group's style (else the group's first cell).
  std::size_t styleTake(const std::vector<std::size_t>& group) const {
    const Manifest& m = in.manifest;
    const std::vector<int> ref = m.cellLabels(static_cast<std::size_t>(in.referenceCell));
    for (std::size_t c : group) {
      const std::vector<int> at = m.cellLabels(c);
      int differ = 0;
      for (std::size_t k = 0; k < at.size(); ++k) differ += at[k] != ref[k] && m.modes[k].name != "style";
      if (differ == 0) return c;
    }
    return group.front();
  }

  // Each style onto its take or onto a template averaged from its takes, then stretched onto the timeline.
  void withinStyles(const std::vector<std::vector<FeatureBlock>>& blocks) {
    for (const std::vector<std::size_t>& group : styleGroups()) {
      if (group.empty()) continue;
      std::vector<std::vector<FeatureBlock>> raw;
      for (std::size_t c : group) raw.push_back(blocks[c]);
      auto combined = combineFeatureSets(raw);
      if (!combined) return void(failed[group.front()] = fail(group.front(), "features: " + combined.error().what()));
      std::vector<FeatureMatrix> features;
      for (const FeatureMatrix& f : *combined)
        features.push_back(windowFeatures(f, options().window, options().centreWindow));
      const AlignFunction align = [this](const FeatureMatrix& t, const FeatureMatrix& take) {
        return alignmentPath(options(), t, take);
      };
      FeatureMatrix templ;
      std::vector<WarpPath> paths(group.size());
      if (options().reference == AlignmentReference::kMean) {
        BarycenterOptions o;
        o.threads = in.workers;
        auto b = dtwBarycenter(features, align, o);
        if (!b) return void(failed[group.front()] = fail(group.front(), "style template: " + b.error().what()));
        templ = std::move(b->mean);
        paths = std::move(b->paths);
      } else {
        const std::size_t take = styleTake(group);
        const std::size_t at = static_cast<std::size_t>(std::find(group.begin(), group.end(), take) - group.begin());
        templ = features[at];
        parallelFor(group.size(), in.workers, [&](std::size_t k) {
          auto p = align(templ, features[k]);
          if (!p) return void(failed[group[k]] = fail(group[k], p.error().what()));
          paths[k] = std::move(*p);
        });
      }
      for (std::size_t k = 0; k < group.size(); ++k) {
        const std::size_t c = group[k];
        if (failed[c]) continue;
        step(c);
        auto t = warpTimes(paths[k], static_cast<int>(templ.rows()), framesOf(c), Reference::kFirst);
        if (!t) return void(failed[c] = fail(c, t.error().what()));
        times[c] = stretchTimes(*t, frames);
      }
    }
  }
};

}  // namespace

Result<std::vector<std::vector<double>>> alignmentTimes(const AlignmentInputs& in) {
  TimelineRun run(in);
  const AlignmentOptions& a = in.manifest.alignment;
  if (a.method != AlignmentMethod::kDtw) {
    run.direct();
    return run.finish();
  }
  auto set = parseFeatureSet(a.features, in.manifest.file.string() + ": alignment.features");
  if (!set) return set.error();
  const auto blocks = run.extractAll(*set);
  if (auto e = run.firstFailure()) return *e;
  if (a.reference == AlignmentReference::kTake) run.ontoReferenceTake(blocks);
  else run.withinStyles(blocks);
  if (a.smooth > 0)
    for (std::vector<double>& t : run.times)
      if (!t.empty()) t = smoothWarpTimes(t, a.smooth);
  return run.finish();
}

}  // namespace mm::detail
