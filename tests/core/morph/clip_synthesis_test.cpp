// Usable synthesis (clip_synthesis.h) on real HDM05 cells (2 actors x 1 style x 2 takes of rotateArms): one
// cell's own weights give back its own clip at 120 Hz with its duration; a halfway blend of two takes lasts the mean
// of their durations; the blended skeleton stands between the actors'; contacts come through the vote; the model
// file keeps all of it, and a file of the previous version still synthesises (saying what it lacks).
#include "core/morph/clip_synthesis.h"

#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <tuple>

#include "core/io/clip_io.h"
#include "core/morph/morph_model.h"
#include "core/motion/kinematics.h"
#include "core/preprocess/preprocess.h"
#include "core/tensor/tucker_file.h"
#include "support/small_manifest.h"
#include "support/test_data.h"

namespace mm {
namespace {

constexpr double kOwnClipCm = 2.0;         // the goal: one cell's own clip back within 2 cm mean joint position
constexpr double kDurationFrames = 1.0;    // durations within one output frame
constexpr double kStandingMetres = 0.001;  // the blended skeleton's standing height within 1 mm

std::vector<Eigen::VectorXd> oneHot(const MorphModel& m, const std::vector<int>& at) {
  std::vector<Eigen::VectorXd> w;
  for (size_t k = 0; k < m.manifest().modes.size(); ++k) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(m.manifest().modes[k].labels.size()));
    v[at[k]] = 1.0;
    w.push_back(v);
  }
  return w;
}

// The cell's clip preprocessed as the model does, but kept at 120 Hz.
Motion ownClipAt120(const Manifest& m, int cell, Skeleton& skeleton) {
  const ManifestCell* c = nullptr;
  for (const ManifestCell& x : m.cells)
    if (m.linearIndex(x.at) == cell) c = &x;
  auto clip = loadAsfAmc(m.resolve(c->skeleton), m.resolve(c->motion));
  EXPECT_TRUE(clip.ok());
  PreprocessOptions pre;
  pre.filterOptions.width = m.preprocess.filterWidth | 1;
  pre.fps = 120.0;
  auto p = preprocess(clip->skeleton, clip->motion, pre);
  EXPECT_TRUE(p.ok());
  skeleton = clip->skeleton;
  return *p;
}

TEST(ClipSynthesis, OneCellsWeightsGiveItsOwnClipAt120Hz) {
  MM_REQUIRE_DATA();
  Manifest m = test::rotateArmsManifest();
  auto model = buildMorphModel(m);
  ASSERT_TRUE(model.ok()) << model.error().what();
  ClipSynthesisOptions o;
  o.plantFeet = false;  // the blend itself: what the tensor and the warp give back
  for (int cell = 0; cell < model->cellCount(); ++cell) {
    auto clip = synthesizeClip(*model, oneHot(*model, model->cellLabels(cell)), o);
    ASSERT_TRUE(clip.ok()) << clip.error().what();
    EXPECT_EQ(clip->motion.fps, 120.0);
    Skeleton own;
    const Motion original = ownClipAt120(m, cell, own);
    EXPECT_NEAR(clip->motion.frameCount(), original.frameCount(), kDurationFrames) << "cell " << cell;
    const int frames = std::min(clip->motion.frameCount(), original.frameCount());
    const Eigen::MatrixXd a = jointOrigins(clip->skeleton, clip->motion), b = jointOrigins(own, original);
    double sum = 0.0;
    for (int f = 0; f < frames; ++f)
      for (Eigen::Index j = 0; j < a.cols(); j += 3) sum += (a.block(f, j, 1, 3) - b.block(f, j, 1, 3)).norm();
    const double meanCm = 100.0 * sum / (frames * (a.cols() / 3));
    std::printf("[ figure ] cell %d: %d frames at 120 Hz (own clip %d), mean joint position %.2f cm\n", cell,
                clip->motion.frameCount(), original.frameCount(), meanCm);
    EXPECT_LT(meanCm, kOwnClipCm) << "cell " << cell;
    // Its own skeleton's bone lengths, its own contacts.
    EXPECT_NEAR(restHeight(clip->skeleton), restHeight(own), kStandingMetres);
    EXPECT_FALSE(clip->contacts.empty());
    EXPECT_TRUE(clip->notes.empty()) << clip->notes.front();
  }
}

TEST(ClipSynthesis, HalfwayBlendsLastTheMeanAndStandBetween) {
  MM_REQUIRE_DATA();
  auto model = buildMorphModel(test::rotateArmsManifest());
  ASSERT_TRUE(model.ok()) << model.error().what();
  // Takes of 0.76 s (bd) and 1.17 s (bk), and two takes of bk: halfway between their durations.
  for (const auto& [a, b, mode] : {std::tuple{std::vector<int>{0, 0, 0}, std::vector<int>{1, 0, 0}, 0},
                                   std::tuple{std::vector<int>{1, 0, 0}, std::vector<int>{1, 0, 1}, 2}}) {
    auto first = synthesizeClip(*model, oneHot(*model, a));
    auto second = synthesizeClip(*model, oneHot(*model, b));
    std::vector<Eigen::VectorXd> half = oneHot(*model, a);
    half[static_cast<size_t>(mode)] = Eigen::Vector2d(0.5, 0.5);
    auto mid = synthesizeClip(*model, half);
    ASSERT_TRUE(first.ok() && second.ok() && mid.ok());
    EXPECT_NEAR(mid->seconds, 0.5 * (first->seconds + second->seconds), kDurationFrames / 120.0);
    std::printf("[ figure ] takes of %.3f and %.3f s, halfway blend %.3f s\n", first->seconds, second->seconds,
                mid->seconds);
  }
  // Actors bd and bk halfway: a body in between.
  auto bd = synthesizeClip(*model, oneHot(*model, {0, 0, 0}));
  auto bk = synthesizeClip(*model, oneHot(*model, {1, 0, 0}));
  std::vector<Eigen::VectorXd> actors = oneHot(*model, {0, 0, 0});
  actors[0] = Eigen::Vector2d(0.5, 0.5);
  auto both = synthesizeClip(*model, actors);
  ASSERT_TRUE(bd.ok() && bk.ok() && both.ok());
  const double hb = restHeight(bd->skeleton), hk = restHeight(bk->skeleton), h = restHeight(both->skeleton);
  std::printf("[ figure ] standing heights bd %.4f m, bk %.4f m, halfway %.4f m\n", hb, hk, h);
  EXPECT_GT(std::abs(hb - hk), 10 * kStandingMetres);  // the actors differ, so the check can fail
  EXPECT_NEAR(h, 0.5 * (hb + hk), kStandingMetres);
  // The reference timing and a 30 Hz clip are still there.
  ClipSynthesisOptions o;
  o.timing = SynthesisTiming::kReference;
  o.fps = 30.0;
  auto plain = synthesizeClip(*model, actors, o);
  ASSERT_TRUE(plain.ok());
  EXPECT_EQ(plain->motion.frameCount(), model->frameCount());
  o.fps = -1.0;
  EXPECT_FALSE(synthesizeClip(*model, actors, o).ok());
}

TEST(ClipSynthesis, TheModelFileKeepsTimingSkeletonAndContacts) {
  MM_REQUIRE_DATA();
  auto model = buildMorphModel(test::rotateArmsManifest());
  ASSERT_TRUE(model.ok()) << model.error().what();
  const auto path = std::filesystem::temp_directory_path() / ("modemorph-clip-" + std::to_string(::getpid()) + ".mmm");
  ASSERT_TRUE(model->save(path).ok());
  auto loaded = MorphModel::load(path);
  ASSERT_TRUE(loaded.ok()) << loaded.error().what();
  std::vector<Eigen::VectorXd> w = oneHot(*model, {0, 0, 1});
  w[0] = Eigen::Vector2d(0.3, 0.7);
  auto built = synthesizeClip(*model, w);
  auto again = synthesizeClip(*loaded, w);
  ASSERT_TRUE(built.ok() && again.ok());
  EXPECT_EQ(again->motion.frameCount(), built->motion.frameCount());
  EXPECT_EQ(again->contacts, built->contacts);
  EXPECT_NEAR(restHeight(again->skeleton), restHeight(built->skeleton), 1e-9);
  EXPECT_LT((again->motion.values - built->motion.values).cwiseAbs().maxCoeff(), 1e-6);
  // The same file as version 2 wrote it (no timing, contacts or bones): loads, synthesises, says what it lacks.
  auto stored = loadModelFile(path);
  ASSERT_TRUE(stored.ok());
  std::string& meta = stored->metadata;
  ASSERT_EQ(meta.rfind("modemorph-morph 3\n", 0), 0u);
  meta.replace(0, std::string("modemorph-morph 3").size(), "modemorph-morph 2");
  for (const char* key : {"\nsource-fps=", "\ncell-"})
    for (size_t e; (e = meta.find(key)) != std::string::npos;) meta.erase(e, meta.find('\n', e + 1) - e);
  const auto old = path.string() + ".v2";
  ASSERT_TRUE(saveModelFile(old, *stored).ok());
  auto v2 = MorphModel::load(old);
  ASSERT_TRUE(v2.ok()) << v2.error().what();
  auto plain = synthesizeClip(*v2, w);
  ASSERT_TRUE(plain.ok()) << plain.error().what();
  ASSERT_GE(plain->notes.size(), 2u);
  EXPECT_NE(plain->notes[0].find("before version 3"), std::string::npos) << plain->notes[0];
  EXPECT_EQ(plain->motion.frameCount(), (model->frameCount() - 1) * 4 + 1);  // the timeline at 120 Hz
  for (const auto& point : plain->contacts)
    for (unsigned char c : point) EXPECT_EQ(c, 0);
  std::filesystem::remove(path);
  std::filesystem::remove(old);
}

}  // namespace
}  // namespace mm
