#include "app/shared/clip_files.h"

#include <gtest/gtest.h>

#include <filesystem>

#include "app/shared/builtin_dataset.h"
#include "core/motion/kinematics.h"
#include "support/tolerances.h"

namespace mm::app {
namespace {

namespace fs = std::filesystem;

fs::path tempDir() {
  const fs::path d = fs::temp_directory_path() / "modemorph_app_clip_files";
  fs::remove_all(d);
  fs::create_directories(d);
  return d;
}

double worstPositionError(const Skeleton& a, const Motion& ma, const Skeleton& b, const Motion& mb) {
  const Eigen::MatrixXd pa = jointOrigins(a, ma), pb = jointOrigins(b, mb);
  if (pa.rows() != pb.rows() || pa.cols() != pb.cols()) return 1e9;
  return (pa - pb).cwiseAbs().maxCoeff();
}

TEST(ClipFiles, ExportsAmcWithItsAsfAndBvh) {
  const fs::path dir = tempDir();
  const Skeleton s = walkerSkeleton(1.0);
  const Motion m = walkerMotion(s, WalkParams{}, 20);
  auto amc = exportClip(dir / "synth.amc", s, m);
  ASSERT_TRUE(amc) << amc.error().what();
  ASSERT_EQ(amc->size(), 2u);
  EXPECT_TRUE(fs::exists(dir / "synth.asf"));
  auto pair = loadClipFile(dir / "synth.asf", dir / "synth.amc", m.fps);
  ASSERT_TRUE(pair) << pair.error().what();
  EXPECT_LT(worstPositionError(s, m, pair->skeleton, pair->motion), test::kBvhPositionMetres);
  auto bvh = exportClip(dir / "synth.bvh", s, m);
  ASSERT_TRUE(bvh) << bvh.error().what();
  auto loaded = loadClipFile(dir / "synth.bvh", std::nullopt, m.fps);
  ASSERT_TRUE(loaded) << loaded.error().what();
  EXPECT_EQ(loaded->motion.frameCount(), 20);
  EXPECT_LT(worstPositionError(s, m, loaded->skeleton, loaded->motion), test::kBvhPositionMetres);
  EXPECT_FALSE(exportClip(dir / "synth.txt", s, m));
  fs::remove_all(dir);
}

TEST(ClipFiles, PlansDrops) {
  const DropPlan p = planDrop({"a/x.asf", "a/x_1.amc", "a/x_2.AMC", "b/set.toml", "c/walk.bvh", "d/notes.txt"});
  ASSERT_EQ(p.manifests.size(), 1u);
  ASSERT_EQ(p.clips.size(), 3u);  // the BVH, then each AMC paired with the one ASF
  EXPECT_EQ(p.clips[0].first, fs::path("c/walk.bvh"));
  EXPECT_EQ(p.clips[1].first, fs::path("a/x.asf"));
  EXPECT_EQ(*p.clips[2].second, fs::path("a/x_2.AMC"));
  ASSERT_EQ(p.ignored.size(), 1u);
  const DropPlan alone = planDrop({"HDM_bd_01.amc"});
  ASSERT_EQ(alone.clips.size(), 1u);
  EXPECT_FALSE(alone.clips[0].second);  // its ASF is found by name when loading
}

// Cells are the model's linear indices (mode 0 fastest): a manifest listing its cells in another order, or
// leaving one out, still loads the right clip for each index.
TEST(ClipFiles, LoadsCellsByLinearIndexWhateverTheManifestOrder) {
  const fs::path dir = tempDir();
  const Skeleton s = walkerSkeleton(1.0);
  ASSERT_TRUE(exportClip(dir / "short.amc", s, walkerMotion(s, WalkParams{}, 20)));
  ASSERT_TRUE(exportClip(dir / "long.amc", s, walkerMotion(s, WalkParams{}, 30)));
  Manifest m;
  m.dataRoot = dir;
  m.modes = {{"actor", {"a", "b", "c"}}, {"style", {"x"}}};
  m.cells.push_back({{1, 0}, "long.amc", "long.asf", 1, false});    // linear index 1, listed first
  m.cells.push_back({{0, 0}, "short.amc", "short.asf", 2, false});  // linear index 0; index 2 (actor c) left empty
  m.sourceFps = 30.0;
  auto first = loadCellClip(m, 0);
  ASSERT_TRUE(first) << first.error().what();
  EXPECT_EQ(first->motion.frameCount(), 20);
  auto second = loadCellClip(m, 1);
  ASSERT_TRUE(second) << second.error().what();
  EXPECT_EQ(second->motion.frameCount(), 30);
  auto empty = loadCellClip(m, 2);
  ASSERT_FALSE(empty);
  EXPECT_NE(std::string(empty.error().what()).find("actor=c"), std::string::npos) << empty.error().what();
  EXPECT_FALSE(loadCellClip(m, 3));
  EXPECT_EQ(cellLabels(m, 2), (std::vector<int>{2, 0}));
  EXPECT_EQ(manifestCellAt(m, 1)->motion, fs::path("long.amc"));
  EXPECT_EQ(manifestCellAt(m, 2), nullptr);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mm::app
