// Screenshots of model blends (app/blend_scene.h): the drawn yellow skeleton is the synthesis, the originals are
// the blended cells in the paper's colours, and the image changes when the weights do (no golden image).
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <map>

#include "app/shared/blend_scene.h"
#include "app/shared/exit_codes.h"
#include "app/shared/manifest_toml.h"
#include "app/shared/weights_spec.h"
#include "render/png.h"
#include "render/scene.h"
#include "support/test_data.h"
#include "support/tolerances.h"

namespace mm::app {
namespace {

namespace fs = std::filesystem;

const MorphModel& tinyModel() {
  static const MorphModel model = [] {
    auto m = readManifest(test::fixture("app-tiny-reach.toml"), test::dataRoot());
    EXPECT_TRUE(m.ok()) << m.error().what();
    auto built = buildMorphModel(*m);
    EXPECT_TRUE(built.ok()) << built.error().what();
    return std::move(built.value());
  }();
  return model;
}

std::vector<Eigen::VectorXd> weights(const MorphModel& m, const std::string& spec) {
  std::map<std::string, std::string> byMode;
  EXPECT_TRUE(splitWeightAssignments({spec}, byMode).ok());
  auto w = modeWeights(m.manifest().modes, byMode);
  EXPECT_TRUE(w.ok()) << w.error().what();
  return *w;
}

fs::path tempDir() {
  const fs::path d = fs::temp_directory_path() / ("modemorph-blend-" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

TEST(BlendScene, TheYellowFigureIsTheSynthesisAndTheOriginalsAreTheBlendedCells) {
  MM_REQUIRE_DATA();
  const MorphModel& m = tinyModel();
  const auto w = weights(m, "style=grabHighR:0.5,depositFloorR:0.5;actor=bd");
  BlendSceneOptions o;
  o.withOriginals = true;
  o.spacing = 0.8f;
  const auto layout = blendLayout(m, w, o);
  ASSERT_EQ(layout.size(), 3u);  // synthesized + bd's two styles
  EXPECT_EQ(layout[0].cell, -1);
  EXPECT_EQ(layout[0].colour, render::kYellow);
  EXPECT_FLOAT_EQ(layout[1].offset.x, -0.8f);  // one original on each side
  EXPECT_FLOAT_EQ(layout[2].offset.x, 0.8f);
  // The originals are bd's grab and deposit (take 1), by the model's linear cell index (what alignedClip takes).
  const Manifest& man = m.manifest();
  EXPECT_EQ(layout[1].cell, man.linearIndex({0, 0, 0}));
  EXPECT_EQ(layout[2].cell, man.linearIndex({0, 1, 0}));
  EXPECT_TRUE((layout[1].colour == render::kRed && layout[2].colour == render::kOrange) ||
              (layout[1].colour == render::kOrange && layout[2].colour == render::kRed));

  auto synth = m.synthesize(w);
  ASSERT_TRUE(synth.ok());
  const int frame = m.frameCount() / 2;
  render::Scene scene;
  std::vector<Pose> drawn;
  addBlendFrame(scene, m, *synth, layout, frame, &drawn);
  ASSERT_EQ(scene.figures.size(), 3u);
  const Pose expected = computePose(m.skeleton(), synth->values.row(frame).data());
  ASSERT_EQ(drawn[0].origin.size(), expected.origin.size());
  for (size_t j = 0; j < expected.origin.size(); ++j) {
    EXPECT_LT((drawn[0].origin[j] - expected.origin[j]).norm() * 100.0, test::kDrawnPoseCm) << "joint " << j;
    const glm::vec3 p = scene.figures[0].points[j];  // joint origins come first in the figure
    EXPECT_NEAR(p.x, expected.origin[j].x(), 1e-5);
    EXPECT_NEAR(p.y, expected.origin[j].y(), 1e-5);
    EXPECT_NEAR(p.z, expected.origin[j].z(), 1e-5);
  }
  // The originals are the aligned clips of their cells, not the synthesis; with one-hot weights the synthesis
  // is that original (full rank), so the yellow figure lands on it.
  const Pose orig = computePose(m.cellSkeleton(layout[1].cell), m.alignedClip(layout[1].cell).values.row(frame).data());
  EXPECT_LT((drawn[1].origin[0] - orig.origin[0]).norm(), 1e-9);
  for (int k = 1; k <= 2; ++k) {
    std::vector<Eigen::VectorXd> one = weights(m, k == 1 ? "style=grabHighR;actor=bd" : "style=depositFloorR;actor=bd");
    auto s = m.synthesize(one);
    ASSERT_TRUE(s.ok());
    const Pose p = computePose(m.skeleton(), s->values.row(frame).data());
    const Pose o = computePose(m.cellSkeleton(layout[static_cast<size_t>(k)].cell),
                               m.alignedClip(layout[static_cast<size_t>(k)].cell).values.row(frame).data());
    double worst = 0.0;
    for (size_t j = 0; j < p.origin.size(); ++j) worst = std::max(worst, (p.origin[j] - o.origin[j]).norm());
    EXPECT_LT(worst * 100.0, 0.01) << "one-hot synthesis against the drawn original " << k;
  }
}

TEST(BlendScene, TheImageChangesWithTheWeightsAndNotOtherwise) {
  MM_REQUIRE_DATA();
  const MorphModel& m = tinyModel();
  const fs::path dir = tempDir();
  BlendShotOptions o;
  o.width = 120;
  o.height = 80;
  o.samples = 0;
  const FrameRange range{m.frameCount() / 2, m.frameCount() / 2, 1};
  auto shoot = [&](const std::string& spec, const std::string& name) {
    const BlendShotResult r = renderBlendShots(m, weights(m, spec), range, (dir / name).string(), o, {});
    EXPECT_TRUE(r.ok()) << r.message;
    auto img = render::readPng(dir / name);
    EXPECT_TRUE(img.ok());
    return img.ok() ? *img : Image{};
  };
  const Image high = shoot("style=grabHighR;actor=bd", "high.png");
  const Image high2 = shoot("style=grabHighR;actor=bd", "high2.png");
  const Image low = shoot("style=depositFloorR;actor=bd", "low.png");
  ASSERT_EQ(high.width, 120);
  ASSERT_EQ(high.pixels.size(), low.pixels.size());
  EXPECT_EQ(high.pixels, high2.pixels);  // deterministic
  size_t differ = 0;
  for (size_t i = 0; i < high.pixels.size(); ++i) differ += high.pixels[i] != low.pixels[i];
  EXPECT_GT(differ, high.pixels.size() / 100) << "the image must show the other style";
  fs::remove_all(dir);
}

TEST(BlendScene, OriginalsNeedTheAlignedClipsAndFramesMustExist) {
  MM_REQUIRE_DATA();
  const MorphModel& m = tinyModel();
  const fs::path dir = tempDir();
  const fs::path file = dir / "tiny.mmm";
  ASSERT_TRUE(m.save(file).ok());
  auto loaded = MorphModel::load(file);
  ASSERT_TRUE(loaded.ok());
  BlendShotOptions o;
  o.width = o.height = 32;
  o.samples = 0;
  o.scene.withOriginals = true;
  const auto w = weights(*loaded, "actor=bd");
  BlendShotResult r = renderBlendShots(*loaded, w, {0, 0, 1}, (dir / "x.png").string(), o, {});
  EXPECT_EQ(r.exitCode, kExitBadInput);
  EXPECT_NE(r.message.find("--with-originals"), std::string::npos) << r.message;
  o.scene.withOriginals = false;
  r = renderBlendShots(*loaded, w, {0, loaded->frameCount(), 1}, (dir / "x.png").string(), o, {});
  EXPECT_EQ(r.exitCode, kExitBadInput);
  r = renderBlendShots(*loaded, w, {0, 0, 1}, (dir / "x.png").string(), o, {});  // a model file alone draws
  EXPECT_TRUE(r.ok()) << r.message;
  r = renderBlendShots(*loaded, w, {0, 0, 1}, "/nonexistent-dir/x.png", o, {});
  EXPECT_EQ(r.exitCode, kExitWriteFailed);
  fs::remove_all(dir);
}

}  // namespace
}  // namespace mm::app
