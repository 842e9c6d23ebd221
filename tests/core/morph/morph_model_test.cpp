#include "core/morph/morph_model.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdio>
#include <filesystem>
#include <fstream>

#include "core/morph/detail/morph_model_data.h"
#include "core/motion/kinematics.h"
#include "support/small_manifest.h"
#include "support/test_data.h"
#include "support/tolerances.h"

namespace mm {
namespace {

Manifest smallManifest(Representation rep, Arrangement arr, AlignmentMethod align = AlignmentMethod::kDtw) {
  return test::rotateArmsManifest(rep, arr, align);
}

class MorphModelTest : public ::testing::Test {
 protected:
  void SetUp() override { MM_REQUIRE_DATA(); }
};

TEST_F(MorphModelTest, FullRanksReconstructEveryClip) {
  for (Arrangement arr : {Arrangement::kFrameDof, Arrangement::kData}) {
    auto model = buildMorphModel(smallManifest(Representation::kEuler, arr));
    ASSERT_TRUE(model.ok()) << model.error().what();
    EXPECT_EQ(model->cellCount(), 4);
    EXPECT_EQ(model->data().codec->width(), 62);  // the paper's 62 DOFs of an HDM05 skeleton
    const ModelErrors e = model->errors();
    EXPECT_LT(e.meanDegrees, test::kReconstruction) << toString(arr);
    EXPECT_LT(e.maxCm, 1e-6) << toString(arr);
    // Every aligned clip has the reference's frame count.
    for (int c = 0; c < model->cellCount(); ++c) EXPECT_EQ(model->alignedClip(c).frameCount(), model->frameCount());
  }
}

// E wraps each angle difference to +-180 degrees: a cell given back a whole turn away on one rotation DOF has no
// error, while the plain mean of the differences (meanDegreesUnwrapped) counts the turn.
TEST_F(MorphModelTest, UnwrappedErrorCountsAWholeTurn) {
  auto model = buildMorphModel(smallManifest(Representation::kEuler, Arrangement::kFrameDof));
  ASSERT_TRUE(model.ok()) << model.error().what();
  const int frames = model->frameCount(), dofs = model->dofCount();
  ASSERT_EQ(dofs, 62);
  Eigen::MatrixXd block = Eigen::Map<const Eigen::MatrixXd>(model->dataTensor().data(), frames, dofs);
  const ModelErrors same = model->cellErrors(0, block);
  EXPECT_LT(same.meanDegrees, test::kReconstruction);
  EXPECT_EQ(same.meanDegrees, same.meanDegreesUnwrapped);
  block.col(3).array() += 360.0;  // the root's first rotation DOF (degrees in the tensor), a whole turn on
  const ModelErrors turned = model->cellErrors(0, block);
  const double rotations = static_cast<double>(model->data().codec->rotationColumns().size());
  EXPECT_LT(turned.meanDegrees, test::kReconstruction);
  EXPECT_NEAR(turned.meanDegreesUnwrapped, 360.0 / rotations, 1e-6);
  EXPECT_LT(turned.maxCm, 1e-6);
}

TEST_F(MorphModelTest, ErrorsFallMonotonicallyWithRank) {
  auto model = buildMorphModel(smallManifest(Representation::kEuler, Arrangement::kFrameDof));
  ASSERT_TRUE(model.ok()) << model.error().what();
  std::vector<int> ranks = model->fullRanks();
  double previous = -1.0;
  for (int r = ranks[1]; r >= 1; r -= 6) {
    std::vector<int> k = ranks;
    k[1] = r;  // DOF mode
    ASSERT_TRUE(model->setRanks(k).ok());
    const double e = model->errors().meanDegrees;
    EXPECT_GE(e, previous - 1e-9) << "rank " << r;
    previous = e;
  }
  EXPECT_GT(previous, 0.1);  // a DOF rank of a few components loses visible detail
}

TEST_F(MorphModelTest, DataModeRankOfTheCellCountIsLossless) {
  auto model = buildMorphModel(smallManifest(Representation::kEuler, Arrangement::kData));
  ASSERT_TRUE(model.ok()) << model.error().what();
  std::vector<int> ranks = model->fullRanks();
  EXPECT_EQ(ranks[0], 4);  // min(frames*dofs, cells)
  ranks[0] = 4;
  ASSERT_TRUE(model->setRanks(ranks).ok());
  EXPECT_LT(model->errors().meanDegrees, test::kReconstruction);
  ranks[0] = 2;
  ASSERT_TRUE(model->setRanks(ranks).ok());
  EXPECT_GT(model->errors().meanDegrees, 0.01);
}

TEST_F(MorphModelTest, OneHotSynthesisReproducesTheCell) {
  auto model = buildMorphModel(smallManifest(Representation::kQuaternion, Arrangement::kFrameDof));
  ASSERT_TRUE(model.ok()) << model.error().what();
  const int cell = static_cast<int>(model->manifest().linearIndex({1, 0, 1}));
  auto m = model->synthesize({Eigen::Vector2d(0, 1), Eigen::VectorXd::Ones(1), Eigen::Vector2d(0, 1)});
  ASSERT_TRUE(m.ok()) << m.error().what();
  const Eigen::MatrixXd a = jointTips(model->cellSkeleton(cell), model->alignedClip(cell));
  const Eigen::MatrixXd b = jointTips(model->cellSkeleton(cell), *m);
  EXPECT_LT((a - b).cwiseAbs().maxCoeff(), 1e-6);
  // Halfway between the two actors: a valid clip with every quaternion renormalised.
  auto half = model->synthesize({Eigen::Vector2d(0.5, 0.5), Eigen::VectorXd::Ones(1), Eigen::Vector2d(0.5, 0.5)});
  ASSERT_TRUE(half.ok());
  EXPECT_TRUE(half->values.allFinite());
  EXPECT_EQ(half->frameCount(), model->frameCount());
}

TEST_F(MorphModelTest, LinearAlignmentAndWrongWeightsAreHandled) {
  auto model = buildMorphModel(smallManifest(Representation::kEuler, Arrangement::kFrameDof, AlignmentMethod::kLinear));
  ASSERT_TRUE(model.ok()) << model.error().what();
  auto bad = model->synthesize({Eigen::Vector3d(1, 0, 0), Eigen::VectorXd::Ones(1), Eigen::Vector2d(1, 0)});
  ASSERT_FALSE(bad.ok());
  EXPECT_NE(bad.error().message.find("actor"), std::string::npos);
}

TEST_F(MorphModelTest, MissingClipNamesTheCell) {
  Manifest m = smallManifest(Representation::kEuler, Arrangement::kFrameDof, AlignmentMethod::kNone);
  m.file = "sets/test.toml";
  m.cells[3].motion = "hdm05/amc/nope.amc";
  m.cells[3].line = 42;
  auto model = buildMorphModel(m);
  ASSERT_FALSE(model.ok());
  EXPECT_NE(model.error().what().find("sets/test.toml:42"), std::string::npos) << model.error().what();
  EXPECT_NE(model.error().what().find("actor=bk, style=rotateArms, repetition=2"), std::string::npos)
      << model.error().what();
}

TEST_F(MorphModelTest, CancelStopsTheBuild) {
  CancelToken cancel;
  cancel.cancelled = true;
  auto model = buildMorphModel(smallManifest(Representation::kEuler, Arrangement::kFrameDof), {}, &cancel);
  ASSERT_FALSE(model.ok());
  EXPECT_NE(model.error().message.find("cancelled"), std::string::npos);
}

}  // namespace
}  // namespace mm

namespace mm {
namespace {

TEST_F(MorphModelTest, SavedModelSynthesisesTheSame) {
  auto model = buildMorphModel(smallManifest(Representation::kEuler, Arrangement::kFrameDof));
  ASSERT_TRUE(model.ok()) << model.error().what();
  const auto path = std::filesystem::temp_directory_path() / ("modemorph-model-" + std::to_string(::getpid()) + ".mmm");
  ASSERT_TRUE(model->save(path).ok());
  auto back = MorphModel::load(path);
  ASSERT_TRUE(back.ok()) << back.error().what();
  EXPECT_EQ(back->fullRanks(), model->fullRanks());
  EXPECT_EQ(back->modeNames(), model->modeNames());
  EXPECT_EQ(back->manifest().modes[0].labels, model->manifest().modes[0].labels);
  const std::vector<Eigen::VectorXd> w = {Eigen::Vector2d(0.3, 0.7), Eigen::VectorXd::Ones(1),
                                          Eigen::Vector2d(0.5, 0.5)};
  auto a = model->synthesize(w);
  auto b = back->synthesize(w);
  ASSERT_TRUE(a.ok() && b.ok());
  EXPECT_LT((a->values - b->values).cwiseAbs().maxCoeff(), 1e-9);
  // The same model saved twice gives a bit-identical file.
  const auto again = path.string() + ".2";
  ASSERT_TRUE(model->save(again).ok());
  std::ifstream f1(path, std::ios::binary), f2(again, std::ios::binary);
  const std::string s1((std::istreambuf_iterator<char>(f1)), {}), s2((std::istreambuf_iterator<char>(f2)), {});
  EXPECT_EQ(s1.size(), s2.size());
  EXPECT_TRUE(s1 == s2) << "model files differ";
  std::filesystem::remove(path);
  std::filesystem::remove(again);
}

}  // namespace
}  // namespace mm

namespace mm {
namespace {

// The paper's Figure 8 on our data: halfway between grabHighR and depositFloorR the right hand reaches to a
// height between the two styles'.
TEST_F(MorphModelTest, HalfwayBlendReachesBetweenTheStyles) {
  Manifest m;
  m.name = "reach";
  m.dataRoot = test::dataRoot();
  m.modes = {{"actor", {"bd", "bk"}}, {"style", {"grabHighR", "depositFloorR"}}, {"repetition", {"1"}}};
  m.cells = {{{0, 0, 0}, "hdm05/amc/grabHighR/HDM_bd_grabHighR_001_120.amc", "hdm05/asf/HDM_bd.asf", 0},
             {{1, 0, 0}, "hdm05/amc/grabHighR/HDM_bk_grabHighR_005_120.amc", "hdm05/asf/HDM_bk.asf", 0},
             {{0, 1, 0}, "hdm05/amc/depositFloorR/HDM_bd_depositFloorR_001_120.amc", "hdm05/asf/HDM_bd.asf", 0},
             {{1, 1, 0}, "hdm05/amc/depositFloorR/HDM_bk_depositFloorR_007_120.amc", "hdm05/asf/HDM_bk.asf", 0}};
  m.reference = {0, 0, 0};
  m.representation = Representation::kQuaternion;
  auto model = buildMorphModel(m);
  ASSERT_TRUE(model.ok()) << model.error().what();
  const int hand = model->skeleton().findJoint("rhand");
  ASSERT_GE(hand, 0);
  auto extremes = [&](double high) {
    auto clip =
        model->synthesize({Eigen::Vector2d(0.5, 0.5), Eigen::Vector2d(high, 1.0 - high), Eigen::VectorXd::Ones(1)});
    EXPECT_TRUE(clip.ok());
    const Eigen::MatrixXd tips = jointTips(model->skeleton(), *clip);
    const Eigen::VectorXd y = tips.col(3 * hand + 1);
    return std::pair<double, double>(y.minCoeff(), y.maxCoeff());
  };
  const auto grab = extremes(1.0), deposit = extremes(0.0), half = extremes(0.5);
  std::printf(
      "[ figures ] right hand height (m), min / max over the clip: grabHighR %.3f / %.3f, "
      "depositFloorR %.3f / %.3f, halfway %.3f / %.3f\n",
      grab.first, grab.second, deposit.first, deposit.second, half.first, half.second);
  EXPECT_GT(grab.second, deposit.second + 0.2);  // the high grab reaches well above the deposit's start
  EXPECT_LT(deposit.first, grab.first - 0.5);    // the deposit goes down to the floor
  EXPECT_GT(half.second, deposit.second);
  EXPECT_LT(half.second, grab.second);
  EXPECT_GT(half.first, deposit.first);
  EXPECT_LT(half.first, grab.first);
}

}  // namespace
}  // namespace mm

namespace mm {
namespace {

// Blending Euler angles across clips must not mix 360-degree wraps or the two Euler solutions of a joint: the
// halfway figure stands upright (the head never 40 cm below the hips; upside down it is about 70 cm below).
TEST_F(MorphModelTest, EulerBlendsStayUpright) {
  Manifest m;
  m.name = "reach-euler";
  m.dataRoot = test::dataRoot();
  m.modes = {{"actor", {"bd", "tr"}}, {"style", {"grabHighR", "depositFloorR"}}, {"repetition", {"1"}}};
  m.cells = {{{0, 0, 0}, "hdm05/amc/grabHighR/HDM_bd_grabHighR_001_120.amc", "hdm05/asf/HDM_bd.asf", 0},
             {{1, 0, 0}, "hdm05/amc/grabHighR/HDM_tr_grabHighR_023_120.amc", "hdm05/asf/HDM_tr.asf", 0},
             {{0, 1, 0}, "hdm05/amc/depositFloorR/HDM_bd_depositFloorR_001_120.amc", "hdm05/asf/HDM_bd.asf", 0},
             {{1, 1, 0}, "hdm05/amc/depositFloorR/HDM_tr_depositFloorR_027_120.amc", "hdm05/asf/HDM_tr.asf", 0}};
  m.reference = {0, 0, 0};
  m.representation = Representation::kEuler;
  auto model = buildMorphModel(m);
  ASSERT_TRUE(model.ok()) << model.error().what();
  const int head = model->skeleton().findJoint("head");
  ASSERT_GE(head, 0);
  for (double a : {0.0, 0.5, 1.0})
    for (double s : {0.0, 0.5, 1.0}) {
      auto clip = model->synthesize({Eigen::Vector2d(1 - a, a), Eigen::Vector2d(1 - s, s), Eigen::VectorXd::Ones(1)});
      ASSERT_TRUE(clip.ok());
      const Eigen::MatrixXd o = jointOrigins(model->skeleton(), *clip);
      for (int f = 0; f < clip->frameCount(); ++f)
        ASSERT_GT(o(f, 3 * head + 1), o(f, 1) - 0.4) << "actor " << a << " style " << s << " frame " << f;
    }
}

}  // namespace
}  // namespace mm
