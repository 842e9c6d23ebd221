// Determinism: the same manifest built twice gives a bit-identical model file, and the same synthesis from it
// gives identical AMC text. 2 actors x 1 style x 2 repetitions of HDM05 rotateArmsBothBackward1Reps.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/amc.h"
#include "core/file_io.h"
#include "core/morph_model.h"
#include "support/test_data.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

Manifest rotateArms() {
  Manifest m;
  m.name = "determinism";
  m.dataRoot = test::dataRoot();
  m.modes = {{"actor", {"bd", "bk"}}, {"style", {"rotateArms"}}, {"repetition", {"1", "2"}}};
  const char* files[2][2] = {{"HDM_bd_rotateArmsBothBackward1Reps_001_120.amc", "HDM_bd_rotateArmsBothBackward1Reps_002_120.amc"},
                             {"HDM_bk_rotateArmsBothBackward1Reps_005_120.amc", "HDM_bk_rotateArmsBothBackward1Reps_006_120.amc"}};
  const char* asf[2] = {"hdm05/asf/HDM_bd.asf", "hdm05/asf/HDM_bk.asf"};
  for (int a = 0; a < 2; ++a)
    for (int r = 0; r < 2; ++r) {
      ManifestCell c;
      c.at = {a, 0, r};
      c.motion = std::string("hdm05/amc/rotateArmsBothBackward1Reps/") + files[a][r];
      c.skeleton = asf[a];
      m.cells.push_back(c);
    }
  m.reference = {0, 0, 0};
  m.alignment.method = AlignmentMethod::kDtw;
  m.alignment.features = "feet_acc:2,hands_acc";
  return m;
}

struct BuildRun {
  std::string modelBytes, amc;
};

BuildRun buildAndSynthesize(const fs::path& dir, const std::string& tag) {
  BuildRun out;
  Result<MorphModel> model = buildMorphModel(rotateArms());
  EXPECT_TRUE(model.ok()) << (model ? "" : model.error().what());
  if (!model) return out;
  const fs::path file = dir / (tag + ".mmm");
  Status saved = model->save(file);
  EXPECT_TRUE(saved.ok()) << (saved ? "" : saved.error().what());
  Result<std::string> bytes = readFile(file);
  EXPECT_TRUE(bytes.ok());
  if (bytes) out.modelBytes = *bytes;
  // Weights half way between the two actors, the mean repetition.
  Eigen::VectorXd actor(2), style(1), rep(2);
  actor << 0.5, 0.5;
  style << 1.0;
  rep << 0.5, 0.5;
  Result<Motion> clip = model->synthesize({actor, style, rep});
  EXPECT_TRUE(clip.ok()) << (clip ? "" : clip.error().what());
  if (clip) out.amc = writeAmc(model->skeleton(), *clip);
  return out;
}

TEST(Determinism, SameManifestGivesTheSameModelFileAndClip) {
  MM_REQUIRE_DATA();
  const fs::path dir = fs::temp_directory_path() / ("modemorph-determinism-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const BuildRun a = buildAndSynthesize(dir, "a");
  const BuildRun b = buildAndSynthesize(dir, "b");
  fs::remove_all(dir);
  ASSERT_FALSE(a.modelBytes.empty());
  ASSERT_FALSE(a.amc.empty());
  EXPECT_EQ(a.modelBytes.size(), b.modelBytes.size());
  EXPECT_TRUE(a.modelBytes == b.modelBytes) << "model files differ";
  EXPECT_TRUE(a.amc == b.amc) << "synthesised AMC differs";
}

}  // namespace
}  // namespace mm
