// The DTW inspector off the UI thread: the computation on real clips in the background job, clip reuse, bad
// requests as errors (pollDtwJob never blocking a frame: gui_app_test.cpp).
#include "app/gui/dtw_view.h"

#include <gtest/gtest.h>

#include <atomic>
#include <chrono>
#include <thread>

#include "app/gui/app_state.h"
#include "app/shared/builtin_dataset.h"
#include "app/shared/manifest_toml.h"
#include "core/dataset/data_root.h"
#include "support/test_data.h"

namespace mm::app {
namespace {

using namespace std::chrono_literals;

Manifest tinyReach() {
  auto m = readManifest(test::fixture("app-tiny-reach.toml"), defaultDataRoot());
  EXPECT_TRUE(m) << m.error().what();
  return m ? *m : Manifest{};
}

TEST(DtwView, RealPairInTheBackgroundWithProgressAndReuse) {
  MM_REQUIRE_DATA();
  DtwRequest r;
  r.manifest = tinyReach();
  r.cellA = 0;
  r.cellB = 3;
  r.features = "feet_acc:2,hands_acc";
  DtwJob job;
  std::vector<std::string> stages;  // seen by the polling (UI) thread
  ASSERT_TRUE(job.start("DTW", [r](const ProgressFn& p, const CancelToken& c) { return computeDtw(r, p, c); }));
  while (job.running()) {
    if (stages.empty() || stages.back() != job.stage()) stages.push_back(job.stage());
    std::this_thread::sleep_for(1ms);
  }
  EXPECT_GE(stages.size(), 2u);
  auto result = job.take();
  ASSERT_TRUE(result && result->ok()) << result->error().what();
  const DtwOutcome& out = result->value();
  ASSERT_TRUE(out.a && out.b);
  EXPECT_GT(out.a->motion.frameCount(), 200);
  ASSERT_FALSE(out.path.empty());
  EXPECT_EQ(out.path.front()[0], 0);
  EXPECT_EQ(out.path.front()[1], 0);
  EXPECT_GT(out.path.back()[0], 0);
  EXPECT_GT(out.cost, 0.0);
  EXPECT_GT(out.image.width, 0);
  // Same clips, other features: the loaded clips are reused, not reloaded (also when A and B swap).
  DtwRequest again = r;
  again.cellA = 3;
  again.cellB = 0;
  again.features = "hands_acc";
  again.loadedA = out.a;
  again.loadedB = out.b;
  auto swapped = computeDtw(again, nullptr, CancelToken{});
  ASSERT_TRUE(swapped) << swapped.error().what();
  EXPECT_EQ(swapped->a.get(), out.b.get());
  EXPECT_EQ(swapped->b.get(), out.a.get());
}

TEST(DtwView, BadRequestsAreErrorsNotCrashes) {
  auto manifest = writeBuiltinDataset(std::filesystem::temp_directory_path() / "modemorph_dtw_view_test");
  ASSERT_TRUE(manifest) << manifest.error().what();
  DtwRequest r;
  r.manifest = *manifest;
  r.features = "feet_acc,no_such_feature";
  auto bad = computeDtw(r, nullptr, CancelToken{});
  ASSERT_FALSE(bad);
  EXPECT_NE(bad.error().what().find("no_such_feature"), std::string::npos) << bad.error().what();
  r.features = "feet_acc";
  r.cellB = 99;
  EXPECT_FALSE(computeDtw(r, nullptr, CancelToken{}));
  r.cellB = 1;
  CancelToken cancelled;
  cancelled.cancelled = true;
  auto stopped = computeDtw(r, nullptr, cancelled);
  ASSERT_FALSE(stopped);
  EXPECT_NE(stopped.error().what().find("cancelled"), std::string::npos);
  auto good = computeDtw(r, nullptr, CancelToken{});
  ASSERT_TRUE(good) << good.error().what();
  EXPECT_EQ(good->path.back()[0], good->a->motion.frameCount() - 1);
  EXPECT_EQ(good->path.back()[1], good->b->motion.frameCount() - 1);
}

}  // namespace
}  // namespace mm::app
