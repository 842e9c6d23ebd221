// Window interaction through the input event layer, as the GLFW callbacks feed it, checked by its effect on the
// running (headless) app: camera orbit, pan, zoom and follow; drags that start over the panel leave the camera
// alone; dropped clips are loaded and drawn; dropped bad files show an error in the window and the app goes on.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "app/gui/gui_app.h"
#include "app/gui/gui_input.h"
#include "app/shared/builtin_dataset.h"
#include "core/motion/kinematics.h"
#include "support/headless_app.h"
#include "support/test_data.h"
#include "support/tolerances.h"

namespace mm::app {
namespace {

std::unique_ptr<GuiSession> builtinSession() {
  auto s = test::headless(test::builtinOptions(960, 540));
  if (!s) return nullptr;
  s->state().playback.playing = false;
  for (int f = 0; f < 2; ++f) s->frame(1.0 / 30.0);  // first framing of the camera
  return s;
}

// Runs a script (input_events.h format) for `frames` frames.
void play(GuiSession& s, const std::string& script, int frames) {
  auto events = parseInputScript(script, "test");
  ASSERT_TRUE(events) << events.error().what();
  s.queueScript(std::move(*events));
  for (int f = 0; f < frames; ++f) s.frame(1.0 / 30.0);
}

// A point in the 3D view (window coordinates), as a fraction of it.
std::string at(const AppState& s, double fx, double fy) {
  const ViewOptions& o = s.options;
  return std::to_string(o.viewLeft + fx * o.viewWidth) + " " + std::to_string(o.viewTop + fy * o.viewHeight);
}

double wrapDegrees(double d) { return std::remainder(d, 360.0); }

TEST(GuiInput, LeftDragOrbitsWheelZoomsRightDragPans) {
  auto session = builtinSession();
  ASSERT_TRUE(session);
  AppState& s = session->state();
  ASSERT_GT(s.options.viewWidth, 100.0f);
  const render::Camera before = s.options.camera;
  // 50 px right and 20 px down with the left button, starting over the 3D view.
  play(*session,
       "0 drag left " + at(s, 0.5, 0.5) + " " + std::to_string(s.options.viewLeft + 0.5 * s.options.viewWidth + 50) +
           " " + std::to_string(s.options.viewTop + 0.5 * s.options.viewHeight + 20),
       4);
  const render::Camera orbited = s.options.camera;
  EXPECT_NEAR(wrapDegrees(orbited.yawDegrees - before.yawDegrees), -50.0 * kOrbitDegreesPerPixel, test::kCameraDegrees);
  EXPECT_NEAR(orbited.pitchDegrees - before.pitchDegrees, 20.0 * kOrbitDegreesPerPixel, test::kCameraDegrees);
  EXPECT_NEAR(orbited.distance, before.distance, test::kCameraMetres);
  // Two wheel steps up over the view: closer by kZoomPerWheelStep^2.
  play(*session, "0 move " + at(s, 0.4, 0.4) + "\n0 scroll 2\n", 2);
  EXPECT_NEAR(s.options.camera.distance, orbited.distance * kZoomPerWheelStep * kZoomPerWheelStep, test::kCameraMetres);
  const render::Camera zoomed = s.options.camera;
  // A right drag of 40 px to the left: the target moves right by 40 px worth of metres, on the screen's right axis.
  const std::string from = at(s, 0.6, 0.5);
  play(*session,
       "0 drag right " + from + " " + std::to_string(s.options.viewLeft + 0.6 * s.options.viewWidth - 40) + " " +
           std::to_string(s.options.viewTop + 0.5 * s.options.viewHeight),
       4);
  const glm::vec3 moved = s.options.camera.target - zoomed.target;
  EXPECT_NEAR(glm::dot(moved, zoomed.right()), 40.0 * zoomed.distance * kPanPerPixel, test::kCameraMetres);
  EXPECT_NEAR(glm::dot(moved, zoomed.up()), 0.0, test::kCameraMetres);
  EXPECT_NEAR(s.options.camera.yawDegrees, zoomed.yawDegrees, test::kCameraDegrees);
}

TEST(GuiInput, DragsAndWheelOverThePanelLeaveTheCamera) {
  auto session = builtinSession();
  ASSERT_TRUE(session);
  AppState& s = session->state();
  const render::Camera before = s.options.camera;
  play(*session, "0 drag left 100 200 160 230\n4 move 120 300\n4 scroll 3\n", 6);  // x 100: the panel
  EXPECT_NEAR(s.options.camera.yawDegrees, before.yawDegrees, test::kCameraDegrees);
  EXPECT_NEAR(s.options.camera.pitchDegrees, before.pitchDegrees, test::kCameraDegrees);
  EXPECT_NEAR(s.options.camera.distance, before.distance, test::kCameraMetres);
}

TEST(GuiInput, FollowKeyKeepsTheTargetOnTheSyntheticRoot) {
  auto session = builtinSession();
  ASSERT_TRUE(session);
  AppState& s = session->state();
  ASSERT_FALSE(s.options.follow);
  s.playback.playing = true;
  play(*session, "0 key follow\n", 5);
  EXPECT_TRUE(s.options.follow);
  ASSERT_FALSE(s.drawn.empty());
  const glm::vec3 root(static_cast<float>(s.drawn[0].pose.origin[0].x()), 0.0f,
                       static_cast<float>(s.drawn[0].pose.origin[0].z()));
  const glm::vec3 t = s.options.camera.target + glm::vec3(0.0f);
  EXPECT_NEAR(t.x, root.x + s.scene.figures[0].offset.x, test::kCameraMetres);
  EXPECT_NEAR(t.z, root.z + s.scene.figures[0].offset.z, test::kCameraMetres);
  play(*session, "0 key follow\n", 1);
  EXPECT_FALSE(s.options.follow);
}

TEST(GuiInput, DroppedClipIsLoadedAndDrawn) {
  auto session = builtinSession();
  ASSERT_TRUE(session);
  AppState& s = session->state();
  // The built-in walker's files: an ASF dropped together with its AMC.
  auto manifest = writeBuiltinDataset(std::filesystem::temp_directory_path() / "modemorph_gui_input_drop");
  ASSERT_TRUE(manifest) << manifest.error().what();
  const ManifestCell& cell = manifest->cells.front();
  play(*session,
       "0 drop " + manifest->resolve(cell.skeleton).string() + " " + manifest->resolve(cell.motion).string() + "\n", 2);
  ASSERT_EQ(s.clips.size(), 1u);
  const DrawnFigure* drawn = nullptr;
  for (const DrawnFigure& d : s.drawn) {
    if (d.cell == -2) drawn = &d;
  }
  ASSERT_NE(drawn, nullptr) << "the dropped clip is not in the 3D view";
  const Pose fk = computePose(s.clips[0].skeleton, s.clips[0].motion.values.row(drawn->frame).data());
  double worst = 0.0;
  for (size_t j = 0; j < fk.origin.size(); ++j) worst = std::max(worst, (fk.origin[j] - drawn->pose.origin[j]).norm());
  EXPECT_LT(100.0 * worst, test::kDrawnPoseCm);
  for (const Message& m : s.messages) EXPECT_FALSE(m.error) << m.text;
}

TEST(GuiInput, DroppedRealBvhAndAmcAreLoaded) {
  MM_REQUIRE_DATA();
  auto session = builtinSession();
  ASSERT_TRUE(session);
  AppState& s = session->state();
  const auto root = test::dataRoot();
  play(*session,
       "0 drop " + (root / "cmu/bvh/16_15.bvh").string() + "\n2 drop " +
           (root / "hdm05/amc/grabHighR/HDM_bd_grabHighR_001_120.amc").string() + " " +
           (root / "hdm05/asf/HDM_bd.asf").string() + "\n",
       4);
  ASSERT_EQ(s.clips.size(), 2u);
  int drawn = 0;
  for (const DrawnFigure& d : s.drawn) drawn += d.cell <= -2;
  EXPECT_EQ(drawn, 2);
  for (const Message& m : s.messages) EXPECT_FALSE(m.error) << m.text;
}

TEST(GuiInput, DroppedBadFilesShowErrorsAndTheAppGoesOn) {
  auto session = builtinSession();
  ASSERT_TRUE(session);
  AppState& s = session->state();
  const auto dir = std::filesystem::temp_directory_path() / "modemorph_gui_input_bad";
  std::filesystem::create_directories(dir);
  std::ofstream(dir / "notes.txt") << "hello\n";
  std::ofstream(dir / "broken.bvh") << "HIERARCHY\nROOT hips\n{\n  OFFSET 0 0\n";
  std::ofstream(dir / "broken.toml") << "name = 'x'\n[[mode]\n";
  play(*session,
       "0 drop " + (dir / "notes.txt").string() + " " + (dir / "broken.bvh").string() + " " +
           (dir / "broken.toml").string() + " " + (dir / "missing.amc").string() + "\n",
       3);
  EXPECT_TRUE(s.clips.empty());
  int errors = 0;
  std::string all;
  for (const Message& m : s.messages) {
    errors += m.error;
    all += m.text + "\n";
  }
  EXPECT_GE(errors, 4) << all;
  EXPECT_NE(all.find("notes.txt"), std::string::npos) << all;
  EXPECT_NE(all.find("broken.bvh"), std::string::npos) << all;
  EXPECT_NE(all.find("broken.toml"), std::string::npos) << all;
  EXPECT_NE(all.find("missing.amc"), std::string::npos) << all;
  ASSERT_NE(s.view.model(), nullptr);  // the model is still there and drawn
  EXPECT_TRUE(s.view.synthesizedOk);
  session->frame(1.0 / 30.0);
  EXPECT_FALSE(s.drawn.empty());
}

}  // namespace
}  // namespace mm::app
