// Sparse data sets on real HDM05 clips: manifests with empty cells, models that estimate them, the model file's
// estimated flags, and the hidden-cell study against the averaging baseline.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>

#include "core/morph/detail/morph_model_data.h"
#include "core/morph/morph_completion.h"
#include "core/morph/morph_model.h"
#include "core/studies/holdout_study.h"
#include "core/tensor/tucker_file.h"
#include "support/test_data.h"
#include "support/tolerances.h"

namespace mm {
namespace {

// actors x rotateArmsBothBackward1Reps x 3 takes; dg has only 2 takes, so (dg, 3) is empty in HDM05 itself.
Manifest rotateArms3(const std::vector<std::string>& actors) {
  Manifest m;
  m.name = "test-rotate-arms-3";
  m.dataRoot = test::dataRoot();
  m.modes = {{"actor", actors}, {"style", {"rotateArms"}}, {"repetition", {"1", "2", "3"}}};
  auto first = [](const std::string& a) { return a == "bd" ? 1 : a == "bk" ? 5 : a == "dg" ? 9 : a == "mm" ? 11 : 14; };
  for (size_t a = 0; a < actors.size(); ++a) {
    const int takes = actors[a] == "dg" ? 2 : 3;
    for (int r = 0; r < takes; ++r) {
      char file[128];
      std::snprintf(file, sizeof file,
                    "hdm05/amc/rotateArmsBothBackward1Reps/HDM_%s_rotateArmsBothBackward1Reps_%03d_120.amc",
                    actors[a].c_str(), first(actors[a]) + r);
      ManifestCell c;
      c.at = {static_cast<int>(a), 0, r};
      c.motion = file;
      c.skeleton = "hdm05/asf/HDM_" + actors[a] + ".asf";
      m.cells.push_back(c);
    }
  }
  m.reference = {0, 0, 0};
  m.alignment.features = "feet_acc:2,hands_acc";
  return m;
}

class SparseModelTest : public ::testing::Test {
 protected:
  void SetUp() override { MM_REQUIRE_DATA(); }
};

TEST(SparseManifest, EmptyCellsValidateButLabelsNeedAnObservedCell) {
  Manifest m = rotateArms3({"bd", "bk", "dg"});
  m.file = "sets/sparse.toml";
  ASSERT_TRUE(m.validate().ok()) << m.validate().error().what();
  EXPECT_EQ(m.missingCellCount(), 1u);
  EXPECT_FALSE(m.observedCells()[static_cast<size_t>(m.linearIndex({2, 0, 2}))]);
  // An explicit missing cell counts as empty too; it may not name a clip.
  ManifestCell explicitMissing;
  explicitMissing.at = {2, 0, 2};
  explicitMissing.missing = true;
  m.cells.push_back(explicitMissing);
  EXPECT_TRUE(m.validate().ok());
  m.cells.back().motion = "hdm05/amc/x.amc";
  EXPECT_FALSE(m.validate().ok());
  m.cells.pop_back();
  // Every take of dg gone: the label has no observed cell.
  Manifest noDg = m;
  std::erase_if(noDg.cells, [](const ManifestCell& c) { return c.at[0] == 2; });
  auto s = noDg.validate();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().what().find("sets/sparse.toml"), std::string::npos);
  EXPECT_NE(s.error().message.find("label 'dg' of mode 'actor' has no observed cell"), std::string::npos)
      << s.error().message;
  // The reference must be observed.
  Manifest noRef = m;
  noRef.reference = {2, 0, 2};
  s = noRef.validate();
  ASSERT_FALSE(s.ok());
  EXPECT_NE(s.error().message.find("reference cell (actor=dg, style=rotateArms, repetition=3) is missing"),
            std::string::npos)
      << s.error().message;
  // Completion ranks: one per natural mode, or frames, dofs and the natural modes.
  m.completion.ranks = {2, 1};
  EXPECT_FALSE(m.validate().ok());
  m.completion.ranks = {2, 1, 2};
  EXPECT_TRUE(m.validate().ok());
}

TEST(SparseManifest, DefaultRanksKeepOneRepetitionComponent) {
  EXPECT_EQ(defaultCompletionRanks({60, 62, 5, 2, 4}), (std::vector<int>{60, 62, 5, 2, 1}));
  EXPECT_EQ(defaultCompletionRanks({20, 62, 1, 3, 2}), (std::vector<int>{20, 62, 1, 3, 1}));
  CompletionSettings s;
  s.ranks = {9, 1, 2};
  auto r = resolveCompletionRanks(s, {20, 62, 3, 1, 3});
  ASSERT_TRUE(r.ok());
  EXPECT_EQ(*r, (std::vector<int>{20, 62, 3, 1, 2}));  // clamped to the mode sizes
}

TEST_F(SparseModelTest, ManifestWithAnEmptyCellBuildsAndMarksItEstimated) {
  const Manifest m = rotateArms3({"bd", "bk", "dg"});
  std::vector<std::pair<double, std::string>> stages;
  auto model = buildMorphModel(m, [&](double f, const std::string& s) { stages.push_back({f, s}); });
  ASSERT_TRUE(model.ok()) << model.error().what();
  const int missing = static_cast<int>(m.linearIndex({2, 0, 2}));
  EXPECT_EQ(model->estimatedCellCount(), 1);
  EXPECT_TRUE(model->cellEstimated(missing));
  EXPECT_FALSE(model->cellEstimated(0));
  const CompletionReport& c = model->completion();
  EXPECT_EQ(c.missingCells, 1);
  EXPECT_EQ(c.ranks, (std::vector<int>{model->frameCount(), 62, 3, 1, 1}));
  EXPECT_GE(c.iterations, 1);
  EXPECT_TRUE(c.converged);
  std::printf("[ figures ] rotateArms 3x1x3 with (dg, 3) empty: %d iterations, residual %.4f\n", c.iterations,
              c.residual);
  EXPECT_GT(c.residual, 0.0);  // rank 1 in the repetitions cannot fit 8 real takes exactly
  EXPECT_LT(c.residual, 0.5);
  bool sawCompletion = false;
  for (const auto& [f, s] : stages) sawCompletion = sawCompletion || s.find("complet") != std::string::npos;
  EXPECT_TRUE(sawCompletion);
  // The estimated clip is a plausible pose sequence on the reference's timeline.
  EXPECT_EQ(model->alignedClip(missing).frameCount(), model->frameCount());
  EXPECT_TRUE(model->alignedClip(missing).values.allFinite());
  // Full ranks reproduce the observed clips; the error counts them only.
  EXPECT_LT(model->errors().maxCm, 1e-6);
}

TEST_F(SparseModelTest, ModelFileKeepsTheEstimatedFlagsAndOldFilesLoad) {
  auto model = buildMorphModel(rotateArms3({"bd", "bk", "dg"}));
  ASSERT_TRUE(model.ok()) << model.error().what();
  const auto path =
      std::filesystem::temp_directory_path() / ("modemorph-sparse-" + std::to_string(::getpid()) + ".mmm");
  ASSERT_TRUE(model->save(path).ok());
  auto back = MorphModel::load(path);
  ASSERT_TRUE(back.ok()) << back.error().what();
  EXPECT_EQ(back->estimatedCellCount(), 1);
  EXPECT_TRUE(back->cellEstimated(static_cast<int>(back->manifest().linearIndex({2, 0, 2}))));
  // A version-1 file (written before sparse data sets: no `estimated=` line) still loads, every cell observed.
  auto stored = loadModelFile(path);
  ASSERT_TRUE(stored.ok());
  std::string& meta = stored->metadata;
  ASSERT_EQ(meta.rfind("modemorph-morph 3\n", 0), 0u);
  meta.replace(0, std::string("modemorph-morph 3").size(), "modemorph-morph 1");
  for (const char* key : {"\nestimated=", "\nsource-fps=", "\ncell-"})  // what versions 2 and 3 added
    for (size_t e; (e = meta.find(key)) != std::string::npos;) meta.erase(e, meta.find('\n', e + 1) - e);
  const auto old = path.string() + ".v1";
  ASSERT_TRUE(saveModelFile(old, *stored).ok());
  auto v1 = MorphModel::load(old);
  ASSERT_TRUE(v1.ok()) << v1.error().what();
  EXPECT_EQ(v1->estimatedCellCount(), 0);
  EXPECT_EQ(v1->fullRanks(), model->fullRanks());
  const std::vector<Eigen::VectorXd> w = {Eigen::Vector3d(0.2, 0.3, 0.5), Eigen::VectorXd::Ones(1),
                                          Eigen::Vector3d(1, 0, 0)};
  auto a = v1->synthesize(w);
  auto b = model->synthesize(w);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_LT((a->values - b->values).cwiseAbs().maxCoeff(), 1e-9);
  std::filesystem::remove(path);
  std::filesystem::remove(old);
}

// The honest check on a small real set: 3 actors x 3 takes, each cell but the reference hidden in turn.
TEST_F(SparseModelTest, HiddenCellsAgainstTheAveragingBaseline) {
  auto model = buildMorphModel(rotateArms3({"bd", "bk", "tr"}));
  ASSERT_TRUE(model.ok()) << model.error().what();
  HoldoutOptions o;
  auto r = runHoldoutStudy(*model, o);
  ASSERT_TRUE(r.ok()) << r.error().what();
  ASSERT_EQ(r->hidden.size(), 8u);
  const HoldoutSummary& s = r->summary;
  std::printf(
      "[ figures ] rotateArms 3x1x3 holdout: completion E %.3f deg / %.3f cm, baseline %.3f deg / %.3f cm, "
      "first guess %.3f deg, completion better in %d / %d of 8\n",
      s.completed.meanDegrees, s.completed.meanCm, s.baseline.meanDegrees, s.baseline.meanCm, s.firstGuess.meanDegrees,
      s.completionBetterDegrees, s.completionBetterCm);
  for (const HoldoutCell& h : r->hidden) {
    EXPECT_EQ(h.baselineClips, 2) << h.label;            // the same actor's two other takes
    EXPECT_GT(h.completed.meanDegrees, 0.0) << h.label;  // a hidden cell is never known exactly
  }
  EXPECT_LE(s.completed.meanDegrees, s.baseline.meanDegrees * test::kHoldoutBaselineSlack);
  // Several at once: two random draws of 3 cells, reproducible from the seed.
  o.hide = 3;
  o.trials = 2;
  auto many = runHoldoutStudy(*model, o);
  ASSERT_TRUE(many.ok()) << many.error().what();
  EXPECT_EQ(many->hidden.size(), 6u);
  auto again = runHoldoutStudy(*model, o);
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(holdoutCsv(*many), holdoutCsv(*again));
  EXPECT_NE(holdoutMarkdown(*many).find("| completion |"), std::string::npos);
}

}  // namespace
}  // namespace mm
