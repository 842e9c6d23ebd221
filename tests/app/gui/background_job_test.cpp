// The generic background job the app's workers use (background_job.h): progress, one hand-over, cancel
// instead of blocking, exceptions as errors. Header-only, so it also runs alone under ThreadSanitizer.
#include "app/gui/background_job.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <stdexcept>
#include <thread>

namespace mm::app {
namespace {

using namespace std::chrono_literals;

// Spins (politely) until `done` or 20 s pass.
template <class F>
bool eventually(F done) {
  const auto until = std::chrono::steady_clock::now() + 20s;
  while (!done()) {
    if (std::chrono::steady_clock::now() > until) return false;
    std::this_thread::sleep_for(1ms);
  }
  return true;
}

TEST(BackgroundJob, ReportsProgressAndHandsTheResultOverOnce) {
  BackgroundJob<int> job;
  std::atomic<bool> release{false};
  ASSERT_TRUE(job.start("test", [&release](const ProgressFn& progress, const CancelToken&) -> Result<int> {
    progress(0.5, "half way");
    while (!release) std::this_thread::sleep_for(1ms);
    return 42;
  }));
  ASSERT_TRUE(eventually([&] { return job.stage() == "half way"; }));
  EXPECT_TRUE(job.running());
  EXPECT_DOUBLE_EQ(job.progress(), 0.5);
  EXPECT_FALSE(job.take());  // nothing while running
  release = true;
  job.wait();
  auto result = job.take();
  ASSERT_TRUE(result);
  ASSERT_TRUE(result->ok());
  EXPECT_EQ(result->value(), 42);
  EXPECT_FALSE(job.take());  // once
}

TEST(BackgroundJob, StartWhileRunningCancelsInsteadOfBlocking) {
  BackgroundJob<int> job;
  auto untilCancelled = [](const ProgressFn&, const CancelToken& cancel) -> Result<int> {
    while (!cancel()) std::this_thread::sleep_for(1ms);
    return 1;
  };
  ASSERT_TRUE(job.start("first", untilCancelled));
  EXPECT_FALSE(job.start("second", untilCancelled));  // returns at once, the first is told to stop
  job.wait();
  auto result = job.take();
  ASSERT_TRUE(result);
  ASSERT_FALSE(result->ok());
  EXPECT_NE(result->error().what().find("cancelled"), std::string::npos);
  EXPECT_TRUE(job.start("third", [](const ProgressFn&, const CancelToken&) -> Result<int> { return 3; }));
}

TEST(BackgroundJob, AnExceptionBecomesAnError) {
  BackgroundJob<int> job;
  ASSERT_TRUE(job.start(
      "thrower", [](const ProgressFn&, const CancelToken&) -> Result<int> { throw std::runtime_error("boom"); }));
  job.wait();
  auto result = job.take();
  ASSERT_TRUE(result && !result->ok());
  EXPECT_NE(result->error().what().find("boom"), std::string::npos);
}

}  // namespace
}  // namespace mm::app
