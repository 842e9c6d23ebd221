// Flight phases marked in the picture: a hop clip gets a violet ring under the CoM on flight frames (the core's
// detection, cross-checked with the feet being higher than when standing) and none on stance frames.
#include <gtest/gtest.h>

#include <algorithm>

#include "core/io/clip_io.h"
#include "core/motion/kinematics.h"
#include "render/clip_scene.h"
#include "render/offscreen.h"
#include "render/scene_builder.h"
#include "support/test_data.h"
#include "support/tolerances.h"

namespace mm::render {
namespace {

constexpr const char* kHopAmc = "hdm05/amc/hopBothLegs1hops/HDM_bd_hopBothLegs1hops_001_120.amc";
constexpr const char* kHopAsf = "hdm05/asf/HDM_bd.asf";

// Height of the lowest foot or toe tip above the floor.
double lowestFootMetres(const Skeleton& s, const Motion& m, int frame) {
  const Pose p = computePose(s, m.values.row(frame).data());
  double lowest = 1e9;
  for (const char* name : {"lfoot", "rfoot", "ltoes", "rtoes"})
    if (const int j = s.findJoint(name); j >= 0) lowest = std::min(lowest, p.tip[static_cast<size_t>(j)].y());
  return lowest;
}

// Pixels of the flight ring's violet: red and blue well above green (sky, floor and red figures are not).
int violetPixels(const Image& img) {
  int n = 0;
  for (int y = 0; y < img.height; ++y)
    for (int x = 0; x < img.width; ++x) {
      const Rgb c = img.get(x, y);
      if (c.b > c.g + 70 && c.r > c.g + 40) ++n;
    }
  return n;
}

TEST(FlightMarks, HopClipMarksFlightFramesOnly) {
  MM_REQUIRE_DATA();
  auto clip = loadAsfAmc(test::dataRoot() / kHopAsf, test::dataRoot() / kHopAmc);
  ASSERT_TRUE(clip.ok()) << clip.error().what();
  auto track = flightTrack(clip->skeleton, clip->motion);
  ASSERT_TRUE(track.ok()) << track.error().what();
  ASSERT_GE(track->phases, 1);
  // The middle of the first flight phase, and the first frame (standing before the hop).
  const auto firstFlight = std::find(track->flags.begin(), track->flags.end(), 1);
  ASSERT_NE(firstFlight, track->flags.end());
  const int start = static_cast<int>(firstFlight - track->flags.begin());
  int end = start;
  while (track->inFlight(end + 1)) ++end;
  const int flightFrame = (start + end) / 2, stanceFrame = 0;
  ASSERT_FALSE(track->inFlight(stanceFrame));
  const double stanceFoot = lowestFootMetres(clip->skeleton, clip->motion, stanceFrame);
  EXPECT_GT(lowestFootMetres(clip->skeleton, clip->motion, flightFrame), stanceFoot + test::kFlightFootClearanceMetres);

  auto offscreen = Offscreen::create(320, 180, 4);
  ASSERT_TRUE(offscreen.ok()) << offscreen.error().what();
  ClipSceneOptions options;
  options.flight = &*track;
  int violet[2] = {0, 0};
  for (int k = 0; k < 2; ++k) {
    const int frame = k == 0 ? flightFrame : stanceFrame;
    Scene scene;
    scene.camera.yawDegrees = frontYawDegrees(clip->skeleton, clip->motion, frame) + 35.0f;
    scene.camera.pitchDegrees = 25.0f;
    addClipFrame(scene, clip->skeleton, clip->motion, frame, options);
    const size_t rings = static_cast<size_t>(
        std::count_if(scene.markers.begin(), scene.markers.end(), [](const Marker& m) { return m.innerRadius > 0; }));
    EXPECT_EQ(rings, k == 0 ? 1u : 0u) << "frame " << frame;
    frameClip(scene, clip->skeleton, clip->motion, flightFrame, flightFrame, (*offscreen)->aspect());
    ASSERT_TRUE((*offscreen)->render(scene).ok());
    violet[k] = violetPixels((*offscreen)->image());
  }
  EXPECT_GT(violet[0], 150) << "flight frame " << flightFrame;
  EXPECT_EQ(violet[1], 0) << "stance frame " << stanceFrame;
  std::printf("flight frames %d..%d of %d; violet pixels: flight %d, stance %d\n", start, end,
              clip->motion.frameCount(), violet[0], violet[1]);
}

// The centre-of-mass trail (`render --trail com`): the CoM path over the window, one point every other frame,
// equal to the track's CoM; on a hop its highest point lies inside a flight phase (a ballistic apex).
TEST(FlightMarks, ComTrailFollowsTheCentreOfMassAndPeaksInFlight) {
  MM_REQUIRE_DATA();
  auto clip = loadAsfAmc(test::dataRoot() / kHopAsf, test::dataRoot() / kHopAmc);
  ASSERT_TRUE(clip.ok()) << clip.error().what();
  auto track = flightTrack(clip->skeleton, clip->motion);
  ASSERT_TRUE(track.ok()) << track.error().what();
  const int frames = clip->motion.frameCount();
  ClipSceneOptions options;
  options.comTrail = &*track;
  options.trailFrames = frames;  // the whole clip
  Scene scene;
  addClipFrame(scene, clip->skeleton, clip->motion, 0, options);
  ASSERT_EQ(scene.trails.size(), 1u);
  const Trail& t = scene.trails[0];
  ASSERT_EQ(static_cast<int>(t.points.size()), (frames + 1) / 2);
  int apex = 0;
  for (size_t i = 0; i < t.points.size(); ++i) {
    EXPECT_LT(glm::length(t.points[i] - track->com[2 * i]), 1e-6f);
    if (t.points[i].y > t.points[static_cast<size_t>(apex)].y) apex = static_cast<int>(i);
  }
  EXPECT_TRUE(track->inFlight(2 * apex) || track->inFlight(2 * apex + 1) || track->inFlight(2 * apex - 1))
      << "CoM apex at frame " << 2 * apex;
}

}  // namespace
}  // namespace mm::render
