#include "app/dtw_view.h"

#include <chrono>

#include "app/clip_files.h"
#include "core/dtw_image.h"
#include "core/feature_distance.h"
#include "core/feature_set.h"
#include "core/imdtw.h"
#include "core/manifest.h"
#include "core/physics_features.h"

namespace mm::app {
namespace {

RowMatrix toRows(const Eigen::MatrixXd& m) { return RowMatrix(m); }

Status loadInto(DtwClip& clip, const Manifest& manifest, int cell) {
  if (clip.cell == cell) return okStatus();
  auto loaded = loadCellClip(manifest, cell);
  if (!loaded) return loaded.error();
  clip.cell = cell;
  clip.skeleton = std::move(loaded->skeleton);
  clip.motion = std::move(loaded->motion);
  return okStatus();
}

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

Status computeDtw(DtwView& v, const Manifest& manifest, int imageSize) {
  const auto t0 = std::chrono::steady_clock::now();
  v.computed = false;
  v.path.clear();
  if (Status st = loadInto(v.a, manifest, v.cellA); !st) return st;
  if (Status st = loadInto(v.b, manifest, v.cellB); !st) return st;
  auto set = parseFeatureSet(v.features, "features");
  if (!set) return set.error();
  DtwFeatureOptions options;
  options.features = *set;
  options.window = std::max(1, v.window);
  auto pair = dtwFeatures(inspectorFeatures(), options, v.a.skeleton, v.a.motion, v.b.skeleton, v.b.motion);
  if (!pair) return pair.error();
  WarpPath path;
  Tube tube;
  if (v.multiscale) {
    auto r = imdtw(pair->a, pair->b);
    if (!r) return r.error();
    path = r->dtw.path;
    v.cost = r->dtw.cost;
    tube = r->tube;
  } else {
    auto r = exactDtw(pair->a, pair->b);
    if (!r) return r.error();
    path = r->path;
    v.cost = r->cost;
    tube = fullTube(static_cast<int>(pair->a.rows()), static_cast<int>(pair->b.rows()));
  }
  DtwImageOptions image;
  image.maxSize = imageSize;
  v.image = drawDtwImage(pair->a, pair->b, tube, path, image);
  v.textureStale = true;
  for (const PathStep& s : path) v.path.push_back({s.i, s.j});
  v.pathPosition = std::min(v.pathPosition, static_cast<double>(v.path.size() - 1));
  v.computed = true;
  v.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return okStatus();
}

}  // namespace mm::app
