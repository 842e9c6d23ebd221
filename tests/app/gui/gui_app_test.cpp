// The real app loop run headless on OSMesa: golden screenshot, and the drawn synthetic skeleton equals forward
// kinematics of the model's synthesis when a style weight moves.
#include "app/gui/gui_app.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <thread>

#include "app/gui/model_view.h"
#include "app/gui/weights.h"
#include "core/motion/kinematics.h"
#include "render/image_compare.h"
#include "render/png.h"
#include "support/headless_app.h"
#include "support/test_data.h"
#include "support/tolerances.h"

namespace mm::app {
namespace {

using test::builtinOptions;
using test::headless;

const DrawnFigure* synthesizedFigure(const AppState& s) {
  for (const DrawnFigure& d : s.drawn) {
    if (d.cell == -1) return &d;
  }
  return nullptr;
}

// Max distance (cm) between the drawn synthetic pose and FK of synthesize(weights) at the drawn frame.
double drawnVsModelCm(const AppState& s) {
  const DrawnFigure* d = synthesizedFigure(s);
  if (!d) return 1e9;
  const MorphModel& m = *s.view.model();
  auto synth = m.synthesize(s.view.weights);
  if (!synth) return 1e9;
  const Pose fk = computePose(m.skeleton(), synth->values.row(d->frame).data());
  double worst = 0.0;
  for (size_t j = 0; j < fk.origin.size(); ++j) worst = std::max(worst, (fk.origin[j] - d->pose.origin[j]).norm());
  return 100.0 * worst;
}

void checkStyleSliderMovesTheFigure(GuiSession& session, const std::string& styleMode) {
  AppState& s = session.state();
  s.playback.playing = false;
  int style = -1;
  const auto& modes = s.view.model()->manifest().modes;
  for (size_t i = 0; i < modes.size(); ++i) {
    if (modes[i].name == styleMode) style = static_cast<int>(i);
  }
  ASSERT_GE(style, 0);
  scrub(s.playback, s.playback.frameCount / 2);
  Eigen::VectorXd& w = s.view.weights[static_cast<size_t>(style)];
  w = oneHot(static_cast<int>(w.size()), 0);
  s.view.weightsChanged = true;
  session.frame(1.0 / 30.0);
  EXPECT_LT(drawnVsModelCm(s), test::kDrawnPoseCm);
  const Pose first = synthesizedFigure(s)->pose;
  const long count = s.view.synthesisCount;
  session.frame(1.0 / 30.0);  // nothing changed: no new synthesis
  EXPECT_EQ(s.view.synthesisCount, count);
  // Move the style weight from the first label to the second, as the slider does (interpolation).
  setWeight(w, 1, 1.0, WeightMode::kInterpolate);
  EXPECT_NEAR(w[0], 0.0, test::kExact);
  s.view.weightsChanged = true;
  session.frame(1.0 / 30.0);
  EXPECT_EQ(s.view.synthesisCount, count + 1);
  EXPECT_LT(drawnVsModelCm(s), test::kDrawnPoseCm);
  const Pose second = synthesizedFigure(s)->pose;
  double moved = 0.0;
  for (size_t j = 0; j < first.origin.size(); ++j) moved = std::max(moved, (first.origin[j] - second.origin[j]).norm());
  EXPECT_GT(100.0 * moved, 5.0) << "the synthetic figure did not move when the style weight moved";
}

TEST(GuiApp, BuiltinScreenshotMatchesGolden) {
  auto session = headless(builtinOptions(960, 540));
  ASSERT_TRUE(session);
  ASSERT_TRUE(applyScripts(session->state(), {"style=walk:0.5,march:0.5"}));
  session->state().messages.clear();  // they hold build times and paths
  for (int f = 0; f < 10; ++f) session->frame(1.0 / 30.0);
  Image shot;
  ASSERT_TRUE(session->lastFrame(shot));
  ASSERT_EQ(shot.width, 960);
  const auto out = std::filesystem::temp_directory_path() / "modemorph_app_builtin.png";
  ASSERT_TRUE(render::writePng(out, shot));
  const auto golden = std::filesystem::path(MODEMORPH_SOURCE_DIR) / "tests" / "golden" / "app_builtin.png";
  if (const char* u = std::getenv("MODEMORPH_UPDATE_GOLDEN"); u && std::string(u) == "1") {
    ASSERT_TRUE(render::writePng(golden, shot));
  }
  auto expected = render::readPng(golden);
  ASSERT_TRUE(expected) << expected.error().what() << " (MODEMORPH_UPDATE_GOLDEN=1 writes it)";
  const render::ImageDiff diff = render::compareImages(*expected, shot, test::kGoldenChannel);
  EXPECT_TRUE(diff.within({test::kGoldenChannel, test::kGoldenShare})) << diff.summary() << "; actual: " << out;
}

TEST(GuiApp, BuiltinStyleSliderMovesTheDrawnSkeleton) {
  auto session = headless(builtinOptions(640, 360));
  ASSERT_TRUE(session);
  checkStyleSliderMovesTheFigure(*session, "style");
}

TEST(GuiApp, TinyReachStyleSliderMovesTheDrawnSkeleton) {
  MM_REQUIRE_DATA();
  GuiOptions o;
  o.manifest = test::fixture("app-tiny-reach.toml");
  o.width = 640;
  o.height = 360;
  auto session = headless(o);
  ASSERT_TRUE(session);
  EXPECT_EQ(session->state().view.model()->cellCount(), 4);
  checkStyleSliderMovesTheFigure(*session, "style");
  Image shot;
  ASSERT_TRUE(session->lastFrame(shot));
  // The yellow synthetic figure is in the picture.
  int yellow = 0;
  for (int y = 0; y < shot.height; ++y)
    for (int x = 0; x < shot.width; ++x) {
      const Rgb c = shot.get(x, y);
      if (c.r > 180 && c.g > 150 && c.b < 90) ++yellow;
    }
  EXPECT_GT(yellow, 100);
}

TEST(GuiApp, EveryTabDrawsWithoutErrors) {
  auto session = headless(builtinOptions(960, 540));
  ASSERT_TRUE(session);
  AppState& s = session->state();
  for (AppState::Tab t : {AppState::Tab::kTruncation, AppState::Tab::kDtw, AppState::Tab::kPlots, AppState::Tab::kFiles,
                          AppState::Tab::kMorph}) {
    s.requestedTab = t;
    for (int f = 0; f < 3; ++f) session->frame(1.0 / 30.0);
    EXPECT_EQ(s.activeTab, t);
  }
  EXPECT_TRUE(s.dtw.computed) << s.dtw.error;
  EXPECT_FALSE(s.dtw.path.empty());
  for (const Message& m : s.messages) EXPECT_FALSE(m.error) << m.text;
}

// The DTW inspector computes on its worker: a frame never waits for it (here the worker is held busy by a job
// that only ends when cancelled: a blocking frame would hang), results appear when ready, errors in the window.
TEST(GuiApp, DtwInspectorNeverBlocksTheFrame) {
  auto session = headless(builtinOptions(640, 360), /*syncJobs=*/false);
  ASSERT_TRUE(session);
  AppState& s = session->state();
  s.requestedTab = AppState::Tab::kDtw;
  ASSERT_TRUE(s.dtwJob.start("busy", [](const ProgressFn& p, const CancelToken& cancel) -> Result<DtwOutcome> {
    p(0.1, "busy");
    while (!cancel()) std::this_thread::sleep_for(std::chrono::milliseconds(1));
    return makeError("cancelled");
  }));
  s.dtw.pending = true;
  s.dtwGeneration = s.modelGeneration;
  s.dtw.requested = true;      // the user picks other clips while the (busy) computation runs
  session->frame(1.0 / 30.0);  // returns: pollDtwJob cancels the busy job instead of waiting for it
  EXPECT_TRUE(s.dtw.requested);
  auto waitFor = [&](auto done) {
    const auto until = std::chrono::steady_clock::now() + std::chrono::seconds(20);
    while (!done() && std::chrono::steady_clock::now() < until) {
      session->frame(1.0 / 30.0);
      std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    return done();
  };
  ASSERT_TRUE(waitFor([&] { return s.dtw.computed; })) << s.dtw.error;
  EXPECT_FALSE(s.dtw.path.empty());
  EXPECT_TRUE(s.dtw.error.empty()) << s.dtw.error;
  for (const Message& m : s.messages) EXPECT_FALSE(m.error) << m.text;  // the cancelled busy job is not an error
  session->frame(1.0 / 30.0);
  int drawnDtw = 0;
  for (const DrawnFigure& d : s.drawn) drawnDtw += d.cell == s.dtw.a->cell || d.cell == s.dtw.b->cell;
  EXPECT_EQ(drawnDtw, 2);  // both clips in the 3D view
  // A bad feature set: the error shows in the panel and the message area.
  s.dtw.features = "feet_acc,no_such_feature";
  s.dtw.requested = true;
  ASSERT_TRUE(waitFor([&] { return !s.dtw.requested && !s.dtw.pending; }));
  EXPECT_NE(s.dtw.error.find("no_such_feature"), std::string::npos) << s.dtw.error;
  ASSERT_FALSE(s.messages.empty());
  EXPECT_TRUE(s.messages.back().error) << s.messages.back().text << " / " << s.messages.size();
  EXPECT_NE(s.messages.back().text.find("DTW: "), std::string::npos);
  session->frame(1.0 / 30.0);  // the panel draws the error without asking again
  EXPECT_FALSE(s.dtw.requested);
}

}  // namespace
}  // namespace mm::app
