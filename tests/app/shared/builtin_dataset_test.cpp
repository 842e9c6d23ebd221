#include "app/shared/builtin_dataset.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "core/io/clip_io.h"
#include "core/morph/morph_model.h"
#include "core/motion/kinematics.h"

namespace mm::app {
namespace {

std::filesystem::path tempDir(const std::string& name) {
  auto dir = std::filesystem::temp_directory_path() / ("modemorph_app_test_" + name);
  std::filesystem::remove_all(dir);
  return dir;
}

TEST(BuiltinDataset, WalkerStandsOnTheFloorAndWalksForward) {
  const Skeleton s = walkerSkeleton(1.0);
  const Motion m = walkerMotion(s, WalkParams{});
  ASSERT_EQ(m.frameCount(), kBuiltinFrames);
  const Eigen::MatrixXd tips = jointTips(s, m);
  const Eigen::MatrixXd origins = jointOrigins(s, m);
  for (int f = 0; f < m.frameCount(); f += 10) {
    double lowest = 1e9;
    for (int j = 0; j < s.jointCount(); ++j) lowest = std::min({lowest, tips(f, 3 * j + 1), origins(f, 3 * j + 1)});
    EXPECT_NEAR(lowest, 0.02, 1e-6) << "frame " << f;
  }
  EXPECT_GT(m.values(m.frameCount() - 1, 2), 1.0);  // walked more than a metre along +Z
  EXPECT_GT(restHeight(s), 1.5);
  EXPECT_LT(restHeight(s), 2.0);
}

TEST(BuiltinDataset, WritesFilesTheModelBuilderReads) {
  const auto dir = tempDir("builtin");
  auto manifest = writeBuiltinDataset(dir);
  ASSERT_TRUE(manifest) << manifest.error().what();
  EXPECT_EQ(manifest->cells.size(), 8u);
  auto clip = loadAsfAmc(dir / "walker_tall.asf", dir / "walker_tall_march_2.amc", kBuiltinSourceFps);
  ASSERT_TRUE(clip) << clip.error().what();
  EXPECT_EQ(clip->motion.frameCount(), kBuiltinFrames);
  auto model = buildMorphModel(*manifest);
  ASSERT_TRUE(model) << model.error().what();
  EXPECT_EQ(model->cellCount(), 8);
  EXPECT_GT(model->frameCount(), 30);
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace mm::app
