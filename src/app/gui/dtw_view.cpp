#include "app/gui/dtw_view.h"

#include <algorithm>
#include <chrono>

#include "app/shared/clip_files.h"
#include "core/align/feature_distance.h"
#include "core/align/feature_set.h"
#include "core/align/imdtw.h"
#include "core/physics/physics_features.h"
#include "core/plot/dtw_image.h"

namespace mm::app {
namespace {

RowMatrix toRows(const Eigen::MatrixXd& m) { return RowMatrix(m); }

// The clip of `cell`: one the request already holds (either side, so swapping A and B reloads nothing), else
// loaded from its file.
Result<std::shared_ptr<const DtwClip>> loadClip(const DtwRequest& r, int cell) {
  for (const auto* loaded : {&r.loadedA, &r.loadedB}) {
    if (*loaded && (*loaded)->cell == cell) return *loaded;
  }
  const Manifest& manifest = r.manifest;
  auto clip = loadCellClip(manifest, cell);
  if (!clip) return clip.error();
  auto out = std::make_shared<DtwClip>();
  out->cell = cell;
  out->skeleton = std::move(clip->skeleton);
  out->motion = std::move(clip->motion);
  return std::shared_ptr<const DtwClip>(std::move(out));
}

Error cancelled() { return makeError("cancelled"); }

}  // namespace

FeatureExtractor inspectorFeatures() {
  FeatureExtractor ex = defaultFeatureExtractor();
  auto physics = [](int which) {
    return [which](const Skeleton& s, const Motion& m) -> Result<RowMatrix> {
      auto f = computePhysicsFeatures(s, m);
      if (!f) return f.error();
      return toRows(which == 0 ? f->com : which == 1 ? f->localComVelocity : f->localComAcceleration);
    };
  };
  if (!ex.has("com_pos")) ex.registerFeature("com_pos", physics(0));
  if (!ex.has("com_vel")) ex.registerFeature("com_vel", physics(1));
  if (!ex.has("com_acc")) ex.registerFeature("com_acc", physics(2));
  return ex;
}

Result<DtwOutcome> computeDtw(const DtwRequest& r, const ProgressFn& progress, const CancelToken& cancel) {
  const auto t0 = std::chrono::steady_clock::now();
  auto report = [&progress](double f, const char* stage) {
    if (progress) progress(f, stage);
  };
  const int cells = static_cast<int>(r.manifest.cells.size());
  for (int c : {r.cellA, r.cellB}) {
    if (c < 0 || c >= cells) return makeError("DTW: no clip " + std::to_string(c) + " in the data set");
  }
  auto set = parseFeatureSet(r.features, "features");  // first: a typo fails at once, before any loading
  if (!set) return set.error();
  DtwOutcome out;
  out.generation = r.generation;
  report(0.0, "loading clip A");
  auto a = loadClip(r, r.cellA);
  if (!a) return a.error();
  out.a = std::move(a.value());
  if (cancel()) return cancelled();
  report(0.2, "loading clip B");
  auto b = r.cellB == r.cellA ? Result<std::shared_ptr<const DtwClip>>(out.a) : loadClip(r, r.cellB);
  if (!b) return b.error();
  out.b = std::move(b.value());
  if (cancel()) return cancelled();
  report(0.4, "features");
  DtwFeatureOptions options;
  options.features = *set;
  options.window = std::max(1, r.window);
  auto pair = dtwFeatures(inspectorFeatures(), options, out.a->skeleton, out.a->motion, out.b->skeleton, out.b->motion);
  if (!pair) return pair.error();
  if (cancel()) return cancelled();
  report(0.6, r.multiscale ? "IMDTW" : "exact DTW");
  WarpPath path;
  Tube tube;
  if (r.multiscale) {
    auto d = imdtw(pair->a, pair->b);
    if (!d) return d.error();
    path = std::move(d->dtw.path);
    out.cost = d->dtw.cost;
    tube = std::move(d->tube);
  } else {
    auto d = exactDtw(pair->a, pair->b);
    if (!d) return d.error();
    path = std::move(d->path);
    out.cost = d->cost;
    tube = fullTube(static_cast<int>(pair->a.rows()), static_cast<int>(pair->b.rows()));
  }
  if (cancel()) return cancelled();
  report(0.9, "drawing");
  DtwImageOptions image;
  image.maxSize = r.imageSize;
  out.image = drawDtwImage(pair->a, pair->b, tube, path, image);
  out.path.reserve(path.size());
  for (const PathStep& s : path) out.path.push_back({s.i, s.j});
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return out;
}

DtwRequest makeDtwRequest(const DtwView& v, const Manifest& manifest, long generation) {
  DtwRequest r;
  r.manifest = manifest;
  r.cellA = v.cellA;
  r.cellB = v.cellB;
  r.features = v.features;
  r.window = v.window;
  r.multiscale = v.multiscale;
  r.loadedA = v.a;
  r.loadedB = v.b;
  r.generation = generation;
  return r;
}

void installDtw(DtwView& v, DtwOutcome outcome) {
  v.a = std::move(outcome.a);
  v.b = std::move(outcome.b);
  v.path = std::move(outcome.path);
  v.cost = outcome.cost;
  v.seconds = outcome.seconds;
  v.image = std::move(outcome.image);
  v.textureStale = true;
  v.pathPosition = v.path.empty() ? 0.0 : std::min(v.pathPosition, static_cast<double>(v.path.size() - 1));
  v.computed = !v.path.empty();
  v.error.clear();
}

}  // namespace mm::app
