// Builds a MorphModel on a background thread (std::thread) so the interface never freezes: progress and stage
// are readable at any time, cancel() stops it between clips, and the finished model (or the error) is handed
// over under a mutex with take(). After the build the job also measures, once per mode, the error-versus-rank
// curve (the paper's Figures 3-6) on its own copy of the model before handing it over.
#pragma once

#include <functional>
#include <memory>
#include <mutex>
#include <optional>
#include <string>
#include <thread>
#include <vector>

#include "core/base/error.h"
#include "core/base/progress.h"
#include "core/dataset/manifest.h"
#include "core/morph/morph_model.h"

namespace mm::app {

// Mean errors of the model truncated to `rank` in one mode (the others at full rank).
struct RankCurve {
  std::vector<int> ranks;
  std::vector<float> meanDegrees;
  std::vector<float> meanCm;
};

struct BuiltModel {
  MorphModel model;
  std::vector<RankCurve> curves;  // one per mode (modeNames order)
  double seconds = 0.0;           // build time
};

// Makes the model: by default buildMorphModel(manifest); tests and the built-in data set pass their own.
using ModelBuilder = std::function<Result<MorphModel>(const ProgressFn&, const CancelToken*)>;

// At most this many ranks are measured per mode (evenly spread, always including 1 and the full rank).
inline constexpr int kMaxCurvePoints = 24;

// The ranks a curve samples for a mode of full rank `full`.
std::vector<int> curveRanks(int full, int maxPoints = kMaxCurvePoints);
// Measures every mode's curve; leaves the model at `ranks` on return. Polls `cancel`.
std::vector<RankCurve> measureCurves(MorphModel& model, const ProgressFn& progress, const CancelToken* cancel);

class ModelJob {
 public:
  ModelJob() = default;
  ~ModelJob();  // cancels and joins
  ModelJob(const ModelJob&) = delete;
  ModelJob& operator=(const ModelJob&) = delete;

  // Starts a build (cancelling and joining a running one). `name` is shown in the progress bar.
  void start(std::string name, ModelBuilder builder, bool measure = true);
  void startManifest(const Manifest& manifest);
  void cancel();
  // Blocks until the worker ends (headless runs wait before the first scripted frame).
  void wait();

  bool running() const;
  double progress() const;
  std::string stage() const;
  const std::string& name() const { return name_; }
  // The finished result, once (nullopt while running or after it was taken).
  std::optional<Result<std::unique_ptr<BuiltModel>>> take();

 private:
  void join();

  mutable std::mutex mutex_;
  std::thread thread_;
  std::unique_ptr<CancelToken> cancel_;
  std::string name_;
  bool running_ = false;
  double progress_ = 0.0;
  std::string stage_;
  std::optional<Result<std::unique_ptr<BuiltModel>>> result_;
};

}  // namespace mm::app
