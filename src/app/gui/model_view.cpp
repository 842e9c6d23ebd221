#include "app/gui/model_view.h"

#include <algorithm>
#include <cmath>

#include "app/shared/clip_files.h"
#include "app/shared/manifest_toml.h"
#include "core/dataset/data_root.h"
#include "core/motion/kinematics.h"
#include "render/scene_builder.h"

namespace mm::app {

void installModel(AppState& state, std::unique_ptr<BuiltModel> built) {
  ModelView& v = state.view;
  v.built = std::move(built);
  const MorphModel& m = v.built->model;
  const Manifest& man = m.manifest();
  v.weights.clear();
  v.weightModes.assign(man.modes.size(), WeightMode::kInterpolate);
  for (size_t i = 0; i < man.modes.size(); ++i) {
    const int n = static_cast<int>(man.modes[i].labels.size());
    const int ref = i < man.reference.size() ? man.reference[i] : 0;
    v.weights.push_back(oneHot(n, ref));
  }
  v.ranks = m.ranks();
  v.showCell.assign(static_cast<size_t>(m.cellCount()), 1);
  v.selectedCell = std::clamp(static_cast<int>(man.linearIndex(man.reference)), 0, std::max(0, m.cellCount() - 1));
  v.frameErrorCell = -1;
  v.weightsChanged = true;
  v.ranksChanged = false;
  v.errorsStale = true;
  state.options.framed = false;
  ++state.modelGeneration;
  state.dtwJob.cancel();  // its result belongs to the old model (pollDtwJob drops it)
  const unsigned dtwTexture = state.dtw.texture;
  state.dtw = DtwView{};
  state.dtw.texture = dtwTexture;  // the GL texture is reused, not leaked
  state.dtw.cellB = std::min(1, std::max(0, m.cellCount() - 1));
  setClip(state.playback, m.frameCount(), m.fps());
  state.datasetName = man.name;
  state.info("model '" + man.name + "': " + std::to_string(m.cellCount()) + " clips, " +
             std::to_string(m.frameCount()) + " frames, built in " +
             std::to_string(static_cast<int>(std::lround(v.built->seconds * 1000.0))) + " ms");
}

void pollModelJob(AppState& state) {
  auto result = state.job.take();
  if (!result) return;
  if (!result->ok()) {
    state.error("model '" + state.job.name() + "' failed: " + result->error().what());
    return;
  }
  installModel(state, std::move(result->value()));
  if (!state.pendingScripts.empty()) {
    if (Status st = applyScripts(state, state.pendingScripts); !st) state.error(st.error().what());
    state.pendingScripts.clear();
  }
}

void pollDtwJob(AppState& state) {
  DtwView& d = state.dtw;
  if (auto result = state.dtwJob.take()) {
    d.pending = false;
    const bool superseded = d.requested || state.dtwGeneration != state.modelGeneration;
    if (superseded) {
      // a newer request follows, or the model changed: nothing to show
    } else if (result->ok()) {
      installDtw(d, std::move(result->value()));
    } else {
      d.computed = false;
      d.error = result->error().what();
      state.error("DTW: " + d.error);
    }
  }
  if (!d.requested) return;
  const MorphModel* model = state.view.model();
  if (!model) {
    d.requested = false;
    return;
  }
  if (state.dtwJob.running()) {
    state.dtwJob.cancel();  // its result is stale; start the new one once it stops
    return;
  }
  DtwRequest request = makeDtwRequest(d, model->manifest(), state.modelGeneration);
  if (!state.dtwJob.start("DTW", [request = std::move(request)](const ProgressFn& p, const CancelToken& c) {
        return computeDtw(request, p, c);
      })) {
    return;
  }
  d.requested = false;
  d.pending = true;
  d.error.clear();
  state.dtwGeneration = state.modelGeneration;
}

bool updateModel(AppState& state) {
  ModelView& v = state.view;
  MorphModel* m = v.model();
  if (!m) return false;
  if (v.ranksChanged) {
    v.ranksChanged = false;
    if (Status st = m->setRanks(v.ranks); !st) {
      state.error("truncation: " + st.error().what());
    }
    v.ranks = m->ranks();
    v.weightsChanged = true;
    v.frameErrorCell = -1;
  }
  v.storedNumbers = m->storedNumbers();
  if (v.errorsStale && m->cellCount() == 0) v.errorsStale = false;  // a loaded model file keeps no originals
  if (v.errorsStale) {
    v.errors = m->errors();
    v.errorsStale = false;
  }
  if (v.frameErrorCell != v.selectedCell) {
    v.frameErrorCm = frameErrorsCm(*m, v.selectedCell);
    v.frameErrorCell = v.selectedCell;
  }
  if (!v.weightsChanged) return false;
  v.weightsChanged = false;
  Result<Motion> synth = m->synthesize(v.weights);
  ++v.synthesisCount;
  if (!synth) {
    v.synthesizedOk = false;
    state.error("synthesis: " + synth.error().what());
    return false;
  }
  v.synthesized = std::move(synth.value());
  v.synthesizedOk = true;
  if (state.options.trails) {
    const int last = v.synthesized.frameCount() - 1;
    v.trail = render::jointTrail(m->skeleton(), v.synthesized, 0, 0, last, 2, render::kYellow);
    v.trail.radius = 0.006f;
    v.trail.opacity = 0.6f;
  }
  return true;
}

std::vector<float> frameErrorsCm(const MorphModel& model, int cell) {
  std::vector<float> out;
  if (cell < 0 || cell >= model.cellCount()) return out;
  const Skeleton& s = model.cellSkeleton(cell);
  const Motion& orig = model.alignedClip(cell);
  const Motion rec = model.reconstructCell(cell);
  const int frames = std::min(orig.frameCount(), rec.frameCount());
  if (rec.values.cols() != orig.values.cols()) return out;
  Pose a, b;
  for (int f = 0; f < frames; ++f) {
    computePose(s, orig.values.row(f).data(), a);
    computePose(s, rec.values.row(f).data(), b);
    double sum = 0.0;
    for (size_t j = 0; j < a.origin.size(); ++j) sum += (a.origin[j] - b.origin[j]).norm();
    out.push_back(static_cast<float>(100.0 * sum / static_cast<double>(std::max<size_t>(1, a.origin.size()))));
  }
  return out;
}

void openManifest(AppState& state, const std::filesystem::path& path) {
  if (lowerExtension(path) == ".mmm") {  // a saved model: synthesis only (no aligned clips, no errors)
    state.manifestPath = path;
    state.info("loading model file " + path.string());
    state.job.start(
        path.stem().string(), [path](const ProgressFn&, const CancelToken*) { return MorphModel::load(path); },
        /*measure=*/false);
    return;
  }
  auto manifest = readManifest(path, defaultDataRoot());
  if (!manifest) {
    state.error(manifest.error().what());
    return;
  }
  state.manifestPath = path;
  state.info("building model '" + manifest->name + "' (" + std::to_string(manifest->cells.size()) + " clips)");
  state.job.startManifest(*manifest);
}

void handleDrops(AppState& state) {
  if (state.dropQueue.empty()) return;
  const DropPlan plan = planDrop(state.dropQueue);
  state.dropQueue.clear();
  for (const auto& p : plan.ignored) {
    state.error(p.string() + ": not a clip or a manifest (expected .asf, .amc, .bvh or .toml)");
  }
  for (const auto& [first, second] : plan.clips) {
    auto clip = loadClipFile(first, second, 120.0);
    if (!clip) {
      state.error(clip.error().what());
      continue;
    }
    if (clip->motion.frameCount() == 0) {
      state.error(first.string() + ": a skeleton without motion; drop its AMC together with it");
      continue;
    }
    LoadedClip c;
    c.name = clip->motion.name;
    c.skeleton = std::move(clip->skeleton);
    c.motion = std::move(clip->motion);
    state.info("loaded " + c.name + " (" + std::to_string(c.motion.frameCount()) + " frames)");
    state.clips.push_back(std::move(c));
  }
  for (const auto& m : plan.manifests) openManifest(state, m);
}

Status applyScripts(AppState& state, const std::vector<std::string>& scripts) {
  MorphModel* m = state.view.model();
  if (!m) return makeError("--set: no model is loaded");
  const Manifest& man = m->manifest();
  for (const std::string& text : scripts) {
    auto script = parseWeightScript(text);
    if (!script) return script.error();
    int mode = -1;
    for (size_t i = 0; i < man.modes.size(); ++i) {
      if (man.modes[i].name == script->mode) mode = static_cast<int>(i);
    }
    if (mode < 0) return makeError("--set", 0, 0, "the data set has no mode '" + script->mode + "'");
    if (Status st = applyWeightScript(*script, man.modes[static_cast<size_t>(mode)].labels,
                                      state.view.weights[static_cast<size_t>(mode)]);
        !st) {
      return st;
    }
    if (std::abs(state.view.weights[static_cast<size_t>(mode)].sum() - 1.0) > 1e-9) {
      state.view.weightModes[static_cast<size_t>(mode)] = WeightMode::kExtrapolate;
    }
    state.view.weightsChanged = true;
  }
  return okStatus();
}

}  // namespace mm::app
