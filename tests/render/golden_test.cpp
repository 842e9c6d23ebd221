// Golden images: scenes from real clips rendered offscreen (OSMesa + llvmpipe) and compared with
// tests/golden/*.png within a tolerance (ImageTolerance). On a mismatch the actual image and a diff (differing
// pixels magenta) are written to golden_out/ in the test's working directory (build/tests).
//
// Re-bless after an intended change:  MODEMORPH_BLESS=1 ctest --test-dir build -R Golden
// README screenshots (960x540):       MODEMORPH_DOCS_DIR=docs/images build/tests/render_tests
// --gtest_filter=GoldenDocs*
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdlib>
#include <filesystem>
#include <numbers>

#include "golden_scenes.h"
#include "render/image_compare.h"
#include "render/offscreen.h"
#include "render/png.h"
#include "support/test_data.h"
#include "support/tolerances.h"

namespace mm::render {
namespace {

namespace fs = std::filesystem;
constexpr int kW = 480, kH = 270;

fs::path goldenDir() { return fs::path(MODEMORPH_SOURCE_DIR) / "tests" / "golden"; }

bool blessing() {
  const char* b = std::getenv("MODEMORPH_BLESS");
  return b && *b && std::string(b) != "0";
}

Offscreen& offscreen() {
  static auto o = Offscreen::create(kW, kH, 4);
  if (!o) ADD_FAILURE() << o.error().what();
  return **o;
}

Image renderScene(const Scene& scene) {
  Offscreen& o = offscreen();
  const Status s = o.render(scene);
  EXPECT_TRUE(s.ok()) << (s.ok() ? "" : s.error().what());
  return o.image();
}

ImageTolerance tolerance() { return {test::kGoldenChannelThreshold, test::kGoldenDifferingShare}; }

// Compares with tests/golden/<name>.png, or writes it when blessing.
void checkGolden(const std::string& name, const Image& actual) {
  const fs::path golden = goldenDir() / (name + ".png");
  if (blessing()) {
    ASSERT_TRUE(writePng(golden, actual).ok());
    std::printf("blessed %s\n", golden.string().c_str());
    return;
  }
  auto expected = readPng(golden);
  ASSERT_TRUE(expected.ok()) << golden << " is missing or unreadable (" << expected.error().what()
                             << "); create it with MODEMORPH_BLESS=1 ctest -R Golden";
  const ImageDiff d = compareImages(*expected, actual, tolerance().channelThreshold);
  if (!d.within(tolerance())) {
    fs::create_directories("golden_out");
    (void)writePng(fs::path("golden_out") / (name + ".actual.png"), actual);
    if (d.sameSize) (void)writePng(fs::path("golden_out") / (name + ".diff.png"), d.diff);
    ADD_FAILURE() << name << ": " << d.summary() << "; actual and diff in " << fs::absolute("golden_out")
                  << "; if the change is intended: MODEMORPH_BLESS=1 ctest -R Golden";
  }
}

const Clip& walk() {
  static Result<Clip> clip = golden::loadCmu(test::dataRoot(), "35_01");
  if (!clip) ADD_FAILURE() << clip.error().what();
  return *clip;
}

const Clip& standing() {
  static Result<Clip> clip = golden::loadStanding(test::dataRoot());
  if (!clip) ADD_FAILURE() << clip.error().what();
  return *clip;
}

constexpr float kAspect = static_cast<float>(kW) / kH;

TEST(Golden, StandingPoseHdm05) {
  MM_REQUIRE_DATA();
  checkGolden("standing_hdm05", renderScene(golden::singleScene(standing(), 0, kAspect)));
}

TEST(Golden, MidStepWalkCmu) {
  MM_REQUIRE_DATA();
  const int f = golden::midStepFrame(walk().skeleton, walk().motion, 60, 180);
  checkGolden("walk_midstep_cmu35_01", renderScene(golden::singleScene(walk(), f, kAspect)));
}

TEST(Golden, ThreeOverlaidSkeletons) {
  MM_REQUIRE_DATA();
  auto b = golden::loadCmu(test::dataRoot(), "35_02");
  auto c = golden::loadCmu(test::dataRoot(), "35_03");
  ASSERT_TRUE(b.ok() && c.ok());
  const std::vector<const Clip*> clips = {&walk(), &*b, &*c};
  std::vector<int> frames;
  for (const Clip* clip : clips) frames.push_back(golden::midStepFrame(clip->skeleton, clip->motion, 60, 180));
  checkGolden("three_overlaid_cmu35", renderScene(golden::overlaidScene(clips, frames, kAspect)));
}

TEST(Golden, OnionSkinWalk) {
  MM_REQUIRE_DATA();
  const int f = golden::midStepFrame(walk().skeleton, walk().motion, 60, 180);
  checkGolden("onion_walk_cmu35_01", renderScene(golden::onionScene(walk(), f, kAspect)));
}

// The comparison must catch a small change: the left femur rotated by 20 degrees.
TEST(Golden, ComparisonFailsWhenOneBoneMoves) {
  MM_REQUIRE_DATA();
  if (blessing()) GTEST_SKIP() << "blessing";
  Clip moved = standing();
  const int femur = moved.skeleton.findJoint("lfemur");
  ASSERT_GE(femur, 0);
  const Joint& j = moved.skeleton.joints[static_cast<size_t>(femur)];
  int rx = -1;
  for (size_t k = 0; k < j.channels.size(); ++k)
    if (j.channels[k] == Channel::kRx) rx = j.firstDof + static_cast<int>(k);
  ASSERT_GE(rx, 0);
  moved.motion.values(0, rx) += 20.0 * std::numbers::pi / 180.0;
  // Same camera as the golden scene, so only the leg differs.
  Scene original = golden::singleScene(standing(), 0, kAspect);
  Scene changed = golden::singleScene(moved, 0, kAspect);
  changed.camera = original.camera;
  auto expected = readPng(goldenDir() / "standing_hdm05.png");
  ASSERT_TRUE(expected.ok()) << expected.error().what();
  const Image same = renderScene(original);
  EXPECT_TRUE(compareImages(*expected, same, tolerance().channelThreshold).within(tolerance()));
  const ImageDiff d = compareImages(*expected, renderScene(changed), tolerance().channelThreshold);
  EXPECT_FALSE(d.within(tolerance())) << d.summary();
  EXPECT_GT(d.differingShare, 2.0 * tolerance().maxDifferingShare) << d.summary();
  std::printf("moved femur: %s\n", d.summary().c_str());
}

// Not a check: writes the README screenshots when MODEMORPH_DOCS_DIR is set.
TEST(GoldenDocs, WriteReadmeScreenshots) {
  const char* dir = std::getenv("MODEMORPH_DOCS_DIR");
  if (!dir || !*dir) GTEST_SKIP() << "set MODEMORPH_DOCS_DIR to write the README screenshots";
  MM_REQUIRE_DATA();
  auto big = Offscreen::create(960, 540, 4);
  ASSERT_TRUE(big.ok()) << big.error().what();
  auto b = golden::loadCmu(test::dataRoot(), "35_02");
  auto c = golden::loadCmu(test::dataRoot(), "35_03");
  ASSERT_TRUE(b.ok() && c.ok());
  const std::vector<const Clip*> clips = {&walk(), &*b, &*c};
  std::vector<int> frames;
  for (const Clip* clip : clips) frames.push_back(golden::midStepFrame(clip->skeleton, clip->motion, 60, 180));
  const float aspect = 960.0f / 540.0f;
  ASSERT_TRUE((*big)->render(golden::overlaidScene(clips, frames, aspect)).ok());
  ASSERT_TRUE(writePng(fs::path(dir) / "render_overlaid.png", (*big)->image()).ok());
  ASSERT_TRUE((*big)->render(golden::onionScene(walk(), frames[0], aspect)).ok());
  ASSERT_TRUE(writePng(fs::path(dir) / "render_onion.png", (*big)->image()).ok());
  // A hop mid-flight with its flight ring (render --mark flight).
  auto hop = loadAsfAmc(test::dataRoot() / "hdm05/asf/HDM_bd.asf",
                        test::dataRoot() / "hdm05/amc/hopBothLegs1hops/HDM_bd_hopBothLegs1hops_001_120.amc");
  ASSERT_TRUE(hop.ok()) << hop.error().what();
  auto track = flightTrack(hop->skeleton, hop->motion);
  ASSERT_TRUE(track.ok()) << track.error().what();
  const int flying =
      static_cast<int>(std::find(track->flags.begin(), track->flags.end(), 1) - track->flags.begin()) + 15;
  ClipSceneOptions o;
  o.flight = &*track;
  Scene flight = golden::singleScene(*hop, flying, aspect, o);
  ASSERT_TRUE((*big)->render(flight).ok());
  ASSERT_TRUE(writePng(fs::path(dir) / "render_flight.png", (*big)->image()).ok());
}

}  // namespace
}  // namespace mm::render
