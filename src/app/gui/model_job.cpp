#include "app/gui/model_job.h"

#include <algorithm>
#include <chrono>

#include "core/base/parallel.h"

namespace mm::app {

std::vector<int> curveRanks(int full, int maxPoints) {
  std::vector<int> out;
  if (full <= 0) return out;
  const int n = std::clamp(full, 1, std::max(2, maxPoints));
  for (int i = 0; i < n; ++i) {
    const int r = n == 1 ? full : 1 + static_cast<int>(std::lround(static_cast<double>(i) * (full - 1) / (n - 1)));
    if (out.empty() || out.back() != r) out.push_back(r);
  }
  return out;
}

std::vector<RankCurve> measureCurves(MorphModel& model, const ProgressFn& progress, const CancelToken* cancel) {
  const std::vector<int> full = model.fullRanks();
  const std::vector<int> keep = model.ranks();
  std::vector<RankCurve> curves(full.size());
  size_t total = 0, done = 0;
  for (int f : full) total += curveRanks(f).size();
  for (size_t m = 0; m < full.size(); ++m) {
    curves[m].ranks = curveRanks(full[m]);
    for (int r : curves[m].ranks) {
      if (cancel && (*cancel)()) break;
      std::vector<int> ranks = full;
      ranks[m] = r;
      if (model.setRanks(ranks)) {
        const ModelErrors e = model.errors();
        curves[m].meanDegrees.push_back(static_cast<float>(e.meanDegrees));
        curves[m].meanCm.push_back(static_cast<float>(e.meanCm));
      } else {
        curves[m].meanDegrees.push_back(0.0f);
        curves[m].meanCm.push_back(0.0f);
      }
      ++done;
      if (progress)
        progress(static_cast<double>(done) / static_cast<double>(std::max<size_t>(1, total)), "error curves");
    }
  }
  (void)model.setRanks(keep);
  return curves;
}

ModelJob::~ModelJob() {
  cancel();
  join();
}

void ModelJob::join() {
  if (thread_.joinable()) thread_.join();
}

void ModelJob::cancel() {
  std::lock_guard lock(mutex_);
  if (cancel_) cancel_->cancelled = true;
}

void ModelJob::wait() { join(); }

void ModelJob::startManifest(const Manifest& manifest) {
  start(manifest.name, [manifest](const ProgressFn& progress, const CancelToken* cancel) {
    return buildMorphModel(manifest, progress, cancel, backgroundWorkerCount());  // a core left for the window
  });
}

void ModelJob::start(std::string name, ModelBuilder builder, bool measure) {
  cancel();
  join();
  auto token = std::make_unique<CancelToken>();
  const CancelToken* tokenPtr = token.get();
  {
    std::lock_guard lock(mutex_);
    cancel_ = std::move(token);
    name_ = std::move(name);
    running_ = true;
    progress_ = 0.0;
    stage_ = "starting";
    result_.reset();
  }
  thread_ = std::thread([this, builder = std::move(builder), tokenPtr, measure] {
    const auto t0 = std::chrono::steady_clock::now();
    // The build takes the first 80 % of the bar, the curves the rest.
    const double buildShare = measure ? 0.8 : 1.0;
    auto report = [this](double lo, double span) {
      return [this, lo, span](double f, const std::string& stage) {
        std::lock_guard lock(mutex_);
        progress_ = lo + span * std::clamp(f, 0.0, 1.0);
        stage_ = stage;
      };
    };
    Result<std::unique_ptr<BuiltModel>> out = makeError("cancelled");
    try {
      Result<MorphModel> built = builder(report(0.0, buildShare), tokenPtr);
      if (!built) {
        out = built.error();
      } else if ((*tokenPtr)()) {
        out = makeError("model build cancelled");
      } else {
        auto result = std::make_unique<BuiltModel>();
        result->model = std::move(built.value());
        if (measure) result->curves = measureCurves(result->model, report(buildShare, 1.0 - buildShare), tokenPtr);
        result->seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
        if ((*tokenPtr)()) {
          out = makeError("model build cancelled");
        } else {
          out = std::move(result);
        }
      }
    } catch (const std::exception& e) {
      out = makeError(std::string("model build failed: ") + e.what());
    }
    std::lock_guard lock(mutex_);
    result_ = std::move(out);
    running_ = false;
    progress_ = 1.0;
  });
}

bool ModelJob::running() const {
  std::lock_guard lock(mutex_);
  return running_;
}

double ModelJob::progress() const {
  std::lock_guard lock(mutex_);
  return progress_;
}

std::string ModelJob::stage() const {
  std::lock_guard lock(mutex_);
  return stage_;
}

std::optional<Result<std::unique_ptr<BuiltModel>>> ModelJob::take() {
  std::lock_guard lock(mutex_);
  if (running_ || !result_) return std::nullopt;
  std::optional<Result<std::unique_ptr<BuiltModel>>> out = std::move(result_);
  result_.reset();
  return out;
}

}  // namespace mm::app
