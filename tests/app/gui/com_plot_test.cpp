// The Plots tab's Figure 1: a real jump clip gets its flight phase found and shaded; a reach clip has none.
#include "app/gui/com_plot.h"

#include <gtest/gtest.h>

#include "app/shared/clip_files.h"
#include "core/plot/feature_plot.h"
#include "support/test_data.h"

namespace mm::app {
namespace {

Manifest twoClips() {
  Manifest m;
  m.name = "plots";
  m.dataRoot = test::dataRoot();
  m.sourceFps = 120.0;
  m.bodyMass = 75.0;
  m.modes = {{"clip", {"jump", "reach"}}};  // cells are found by their labels (linear index = label here)
  m.cells.push_back({{0}, "cmu/amc/131_07.amc", "cmu/asf/131.asf", 0});
  m.cells.push_back({{1}, "hdm05/amc/grabHighR/HDM_bd_grabHighR_001_120.amc", "hdm05/asf/HDM_bd.asf", 0});
  return m;
}

TEST(ComPlot, JumpShowsItsFlightPhaseShadedReachHasNone) {
  MM_REQUIRE_DATA();
  const Manifest m = twoClips();
  PlotsView jump;
  makeComPlot(jump, m, 0, "CMU 131_07 jump");
  ASSERT_TRUE(jump.error.empty()) << jump.error;
  ASSERT_GE(jump.flightPhases, 1);
  ASSERT_EQ(jump.flight.size(), static_cast<size_t>(jump.flightPhases));
  // A take-off to landing of a standing jump: a tenth to a half second in the air, inside the clip.
  const double seconds = jump.flight.front().length() / 120.0;
  EXPECT_GT(seconds, 0.1);
  EXPECT_LT(seconds, 0.6);
  EXPECT_GT(jump.comPlot.width, 0);
  EXPECT_TRUE(jump.textureStale);
  // The shading is in the picture: the app's plot is the core's plot with the phases, not without them.
  auto clip = loadCellClip(m, 0);
  ASSERT_TRUE(clip) << clip.error().what();
  PhysicsOptions options;
  options.body.massKg = m.bodyMass;
  options.segmentMomenta = false;
  auto f = computePhysicsFeatures(clip->skeleton, clip->motion, options);
  ASSERT_TRUE(f) << f.error().what();
  PlotOptions plot;
  plot.width = 800;
  plot.height = 360;
  plot.title = "CMU 131_07 jump";
  EXPECT_EQ(jump.comPlot.pixels, plotComAcceleration(f->comAcceleration, f->fps, f->flight, plot).pixels);
  EXPECT_NE(jump.comPlot.pixels, plotComAcceleration(f->comAcceleration, f->fps, {}, plot).pixels);
  PlotsView reach;
  makeComPlot(reach, m, 1, "HDM05 bd grabHighR");
  ASSERT_TRUE(reach.error.empty()) << reach.error;
  EXPECT_EQ(reach.flightPhases, 0);
  EXPECT_TRUE(reach.flight.empty());
  PlotsView missing;
  Manifest bad = m;
  bad.cells[0].motion = "cmu/amc/no_such.amc";
  makeComPlot(missing, bad, 0, "missing");
  EXPECT_NE(missing.error.find("no_such.amc"), std::string::npos) << missing.error;
}

}  // namespace
}  // namespace mm::app
