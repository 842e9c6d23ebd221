// The background model build (ModelJob): progress, stage and running() polled from the main thread while the
// worker runs, cancel, a restart while running, destruction while running, and a real build of the built-in data
// set with its error curves. These are the tests the ThreadSanitizer stage runs (ctest -L threads).
#include "app/gui/model_job.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <filesystem>
#include <thread>

#include "app/shared/builtin_dataset.h"

namespace mm::app {
namespace {

// A builder that reports progress until cancelled (or `steps` steps), then fails with `what`.
ModelBuilder slowBuilder(std::atomic<int>* steps, int maxSteps = 1000000) {
  return [steps, maxSteps](const ProgressFn& progress, const CancelToken* cancel) -> Result<MorphModel> {
    for (int i = 0; i < maxSteps; ++i) {
      if (cancel && (*cancel)()) return makeError("stopped by the token");
      if (progress) progress(static_cast<double>(i % 100) / 100.0, "step " + std::to_string(i));
      steps->fetch_add(1);
      std::this_thread::sleep_for(std::chrono::microseconds(200));
    }
    return makeError("slow builder finished");
  };
}

void waitForSteps(const std::atomic<int>& steps, int n) {
  while (steps.load() < n) std::this_thread::sleep_for(std::chrono::milliseconds(1));
}

TEST(ModelJob, CurveRanksSpreadAndIncludeTheEnds) {
  EXPECT_EQ(curveRanks(0), std::vector<int>{});
  EXPECT_EQ(curveRanks(1), std::vector<int>{1});
  EXPECT_EQ(curveRanks(4), (std::vector<int>{1, 2, 3, 4}));
  const std::vector<int> r = curveRanks(100, 5);
  EXPECT_EQ(r, (std::vector<int>{1, 26, 51, 75, 100}));
}

TEST(ModelJob, PollWhileRunningThenCancel) {
  ModelJob job;
  std::atomic<int> steps{0};
  job.start("slow", slowBuilder(&steps), /*measure=*/false);
  waitForSteps(steps, 20);
  for (int i = 0; i < 200; ++i) {  // the GUI's per-frame reads, racing the worker's writes
    EXPECT_TRUE(job.running());
    const double p = job.progress();
    EXPECT_GE(p, 0.0);
    EXPECT_LE(p, 1.0);
    EXPECT_FALSE(job.stage().empty());
    EXPECT_FALSE(job.take().has_value());
  }
  job.cancel();
  job.wait();
  EXPECT_FALSE(job.running());
  auto result = job.take();
  ASSERT_TRUE(result.has_value());
  ASSERT_FALSE(*result);
  EXPECT_NE(result->error().what().find("stopped by the token"), std::string::npos) << result->error().what();
  EXPECT_FALSE(job.take().has_value()) << "a result is handed over once";
}

TEST(ModelJob, RestartWhileRunningCancelsTheFirst) {
  ModelJob job;
  std::atomic<int> first{0}, second{0};
  job.start("first", slowBuilder(&first), false);
  waitForSteps(first, 5);
  job.start("second", slowBuilder(&second, 30), false);
  const int firstStopped = first.load();
  job.wait();
  EXPECT_EQ(first.load(), firstStopped) << "the first worker was joined before the second started";
  EXPECT_EQ(second.load(), 30);
  EXPECT_EQ(job.name(), "second");
  auto result = job.take();
  ASSERT_TRUE(result.has_value());
  ASSERT_FALSE(*result);
  EXPECT_NE(result->error().what().find("slow builder finished"), std::string::npos);
}

TEST(ModelJob, DestroyedWhileRunning) {
  std::atomic<int> steps{0};
  {
    ModelJob job;
    job.start("slow", slowBuilder(&steps), false);
    waitForSteps(steps, 5);
  }  // the destructor cancels and joins: no crash, no leak, no thread left behind
  const int after = steps.load();
  std::this_thread::sleep_for(std::chrono::milliseconds(5));
  EXPECT_EQ(steps.load(), after);
}

TEST(ModelJob, ExceptionInTheBuilderIsAnError) {
  ModelJob job;
  job.start(
      "throws",
      [](const ProgressFn&, const CancelToken*) -> Result<MorphModel> { throw std::runtime_error("out of something"); },
      false);
  job.wait();
  auto result = job.take();
  ASSERT_TRUE(result.has_value());
  ASSERT_FALSE(*result);
  EXPECT_NE(result->error().what().find("model build failed: out of something"), std::string::npos);
}

// The real thing: the built-in data set built by buildMorphModel on the worker, curves measured, while the main
// thread polls; the model handed over is usable on the main thread.
TEST(ModelJob, BuildsTheBuiltinDataSetInTheBackground) {
  const auto dir = std::filesystem::temp_directory_path() / "modemorph_model_job_test";
  auto manifest = writeBuiltinDataset(dir);
  ASSERT_TRUE(manifest) << manifest.error().what();
  ModelJob job;
  job.startManifest(*manifest);
  double last = 0.0;
  while (job.running()) {
    const double p = job.progress();
    EXPECT_GE(p + 1e-12, last);
    last = p;
    (void)job.stage();
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  job.wait();
  auto result = job.take();
  ASSERT_TRUE(result.has_value());
  ASSERT_TRUE(*result) << result->error().what();
  const BuiltModel& built = ***result;
  EXPECT_EQ(built.curves.size(), built.model.modeNames().size());
  for (size_t m = 0; m < built.curves.size(); ++m) {
    EXPECT_EQ(built.curves[m].ranks.size(), built.curves[m].meanCm.size());
    EXPECT_EQ(built.curves[m].ranks.back(), built.model.fullRanks()[m]);
  }
  EXPECT_EQ(built.model.ranks(), built.model.fullRanks()) << "curves leave the model at full rank";
  EXPECT_DOUBLE_EQ(job.progress(), 1.0);
}

}  // namespace
}  // namespace mm::app
