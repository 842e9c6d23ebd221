// Determinism: the same manifest built twice gives a bit-identical model file, and the same synthesis from it
// gives identical AMC text. 2 actors x 1 style x 2 repetitions of HDM05 rotateArmsBothBackward1Reps.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>

#include "core/base/file_io.h"
#include "core/io/amc.h"
#include "core/morph/morph_model.h"
#include "support/small_manifest.h"
#include "support/test_data.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

Manifest rotateArms() {
  Manifest m = test::rotateArmsManifest();
  m.name = "determinism";
  return m;
}

struct BuildRun {
  std::string modelBytes, amc;
};

BuildRun buildAndSynthesize(const fs::path& dir, const std::string& tag, int threads = 0) {
  BuildRun out;
  Result<MorphModel> model = buildMorphModel(rotateArms(), {}, nullptr, threads);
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

// The cells are loaded, preprocessed and aligned on worker threads: one thread or five (more than the cells'
// share of the machine, so items finish in varying order) give the same model file bit for bit.
TEST(Determinism, ThreadCountDoesNotChangeTheModel) {
  MM_REQUIRE_DATA();
  const fs::path dir = fs::temp_directory_path() / ("modemorph-threads-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const BuildRun one = buildAndSynthesize(dir, "one", 1);
  const BuildRun five = buildAndSynthesize(dir, "five", 5);
  fs::remove_all(dir);
  ASSERT_FALSE(one.modelBytes.empty());
  EXPECT_TRUE(one.modelBytes == five.modelBytes) << "model files differ between 1 and 5 threads";
  EXPECT_TRUE(one.amc == five.amc) << "synthesised AMC differs between 1 and 5 threads";
}

}  // namespace
}  // namespace mm
