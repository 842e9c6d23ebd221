#include "core/physics/foot_skating.h"

#include <gtest/gtest.h>

#include "core/io/clip_io.h"
#include "core/motion/kinematics.h"
#include "core/physics/joint_flips.h"
#include "core/preprocess/preprocess.h"
#include "support/asf_like_skeleton.h"
#include "support/synthetic_clip.h"
#include "support/test_data.h"
#include "support/tolerances.h"

namespace mm {
namespace {

// The asf-like skeleton standing in its rest pose (each point's floor level is its own lowest height, so the root
// height does not matter), the root moved by `speed` m/s along x.
Motion standing(const Skeleton& s, int frames, double fps, double speed) {
  Motion m;
  m.fps = fps;
  m.values = RowMatrix::Zero(frames, s.dofCount());
  for (int f = 0; f < frames; ++f) {
    m.values(f, 0) = speed * f / fps;
    m.values(f, 1) = 0.9;
  }
  return m;
}

TEST(FootSkating, PlantedFootGivesZero) {
  const Skeleton s = test::asfLikeSkeleton();
  auto r = measureFootSkating(s, standing(s, 40, 30.0, 0.0));
  ASSERT_TRUE(r.ok()) << r.error().what();
  ASSERT_EQ(r->points.size(), 4u);
  EXPECT_EQ(r->points[0].joint, "lfoot");
  EXPECT_EQ(r->points[3].joint, "rtoes");
  for (const FootPointSkating& p : r->points) {
    EXPECT_EQ(p.contactFrames, 40) << p.point;
    EXPECT_EQ(p.slide.samples, 39) << p.point;
    EXPECT_LT(p.slide.maxCmPerS, test::kPlantedFootCmPerS) << p.point;
  }
  EXPECT_EQ(r->contactFrames, 160);
  EXPECT_EQ(r->pooled.samples, 156);
}

TEST(FootSkating, SlidingFootGivesItsSpeed) {
  const Skeleton s = test::asfLikeSkeleton();
  for (double v : {0.05, 0.3, 1.2}) {
    auto r = measureFootSkating(s, standing(s, 30, 30.0, v));
    ASSERT_TRUE(r.ok());
    EXPECT_EQ(r->pooled.samples, 4 * 29);
    EXPECT_NEAR(r->pooled.meanCmPerS, 100.0 * v, test::kKnownSlideCmPerS);
    EXPECT_NEAR(r->pooled.p95CmPerS, 100.0 * v, test::kKnownSlideCmPerS);
  }
}

TEST(FootSkating, LiftedFootIsNoContact) {
  const Skeleton s = test::asfLikeSkeleton();
  Motion m = standing(s, 30, 30.0, 0.5);
  for (int f = 10; f < 20; ++f) m.values(f, 1) += 0.02 * (f - 9);  // rises 2 cm per frame: 60 cm/s up
  auto r = measureFootSkating(s, m);
  ASSERT_TRUE(r.ok());
  // Frames 9..20 move vertically (central differences) or are too high: contact in 0..8 and 21..29, 16 pairs
  // per point, each sliding at 50 cm/s.
  EXPECT_EQ(r->contactFrames, 4 * 18);
  EXPECT_EQ(r->pooled.samples, 4 * 16);
  EXPECT_NEAR(r->pooled.meanCmPerS, 50.0, test::kKnownSlideCmPerS);
}

TEST(FootSkating, GivenContactsGiveTheSameSlideAsDetected) {
  const Skeleton s = test::asfLikeSkeleton();
  Motion m = standing(s, 30, 30.0, 0.5);
  for (int f = 10; f < 20; ++f) m.values(f, 1) += 0.02 * (f - 9);
  ContactMask mask;
  auto a = measureFootSkating(s, m, {}, nullptr, &mask);
  ASSERT_TRUE(a.ok());
  ASSERT_EQ(mask.size(), 4u);
  auto b = measureFootSlideAt(s, m, mask);
  ASSERT_TRUE(b.ok());
  EXPECT_EQ(b->contactFrames, a->contactFrames);
  EXPECT_EQ(b->pooled.samples, a->pooled.samples);
  EXPECT_DOUBLE_EQ(b->pooled.meanCmPerS, a->pooled.meanCmPerS);
  // Every frame declared planted: the lifted frames slide at 50 cm/s too (the lift is vertical only).
  for (auto& row : mask) std::fill(row.begin(), row.end(), 1);
  auto c = measureFootSlideAt(s, m, mask);
  ASSERT_TRUE(c.ok());
  EXPECT_EQ(c->pooled.samples, 4 * 29);
  EXPECT_NEAR(c->pooled.meanCmPerS, 50.0, test::kKnownSlideCmPerS);
  mask.pop_back();
  EXPECT_FALSE(measureFootSlideAt(s, m, mask).ok());
}

TEST(FootSkating, BadInputIsAnError) {
  const Skeleton s = test::asfLikeSkeleton();
  EXPECT_FALSE(measureFootSkating(s, standing(s, 1, 30.0, 0.0)).ok());
  FootSkatingOptions o;
  o.contactHeightMetres = -1;
  EXPECT_FALSE(measureFootSkating(s, standing(s, 5, 30.0, 0.0), o).ok());
  const Skeleton noFeet = test::stickSkeleton();
  const Motion m = test::stillClip(3, 1);
  auto r = measureFootSkating(noFeet, m);
  ASSERT_FALSE(r.ok());
  EXPECT_NE(r.error().message.find("no foot joints"), std::string::npos);
}

// Real clips at 30 Hz after the model's preprocessing: a CMU walk and an HDM05 reach.
Clip realClip(const std::string& asf, const std::string& amc) {
  auto c = loadAnyClip(test::dataRoot() / asf, test::dataRoot() / amc, 120.0);
  EXPECT_TRUE(c.ok()) << c.error().what();
  PreprocessOptions p;
  auto m = preprocess(c->skeleton, c->motion, p);
  EXPECT_TRUE(m.ok());
  c->motion = *m;
  return *c;
}

TEST(FootSkating, RealClipsArePlausibleAndADraggedClipIsCaught) {
  MM_REQUIRE_DATA();
  for (const auto& [asf, amc] : {std::pair<std::string, std::string>{"cmu/asf/35.asf", "cmu/amc/35_01.amc"},
                                 {"hdm05/asf/HDM_bd.asf", "hdm05/amc/grabHighR/HDM_bd_grabHighR_001_120.amc"}}) {
    const Clip c = realClip(asf, amc);
    auto r = measureFootSkating(c.skeleton, c.motion);
    ASSERT_TRUE(r.ok()) << r.error().what();
    // Feet are on the floor a good part of the time, and planted feet barely move.
    EXPECT_GT(r->contactFrames, r->frames) << amc;  // 4 points: on average over a quarter of the frames
    EXPECT_LT(r->pooled.meanCmPerS, test::kRealPlantedMeanCmPerS) << amc;
    EXPECT_LT(r->pooled.p95CmPerS, test::kRealPlantedP95CmPerS) << amc;
    // The same clip dragged along x at 50 cm/s: its contact frames now slide by about that much.
    Motion dragged = c.motion;
    const int tx = c.skeleton.joints[0].firstDof;
    for (int f = 0; f < dragged.frameCount(); ++f) dragged.values(f, tx) += 0.5 * f / dragged.fps;
    auto d = measureFootSkating(c.skeleton, dragged);
    ASSERT_TRUE(d.ok());
    EXPECT_EQ(d->pooled.samples, r->pooled.samples);
    EXPECT_GT(d->pooled.meanCmPerS, r->pooled.meanCmPerS + 35.0) << amc;
    // Joint jumps of a real clip stay below the flip threshold.
    const JointJumps j = measureJointJumps(c.skeleton, c.motion, kFlipDegreesPerFrame);
    EXPECT_EQ(j.flipFrames, 0) << amc << ": " << j.maxJoint << " " << j.maxJumpDegrees;
  }
}

TEST(JointJumps, AnEulerWrapIsNoJumpAndAFlipIsCounted) {
  const Skeleton s = test::asfLikeSkeleton();
  Motion m = standing(s, 10, 30.0, 0.0);
  const int knee = s.joints[static_cast<size_t>(s.findJoint("ltibia"))].firstDof;
  for (int f = 0; f < 10; ++f) m.values(f, knee) = f < 5 ? 3.1 : 3.1 - 2 * 3.14159265358979323846;  // 360 wrap
  EXPECT_EQ(measureJointJumps(s, m, kFlipDegreesPerFrame).flipFrames, 0);
  m.values(7, knee) += 1.5;  // 86 degrees for one frame: jumps into and out of frame 7
  const JointJumps j = measureJointJumps(s, m, kFlipDegreesPerFrame);
  EXPECT_EQ(j.flipFrames, 2);
  EXPECT_EQ(j.maxJoint, "ltibia");
  EXPECT_NEAR(j.maxJumpDegrees, 1.5 * 180 / 3.14159265358979323846, 1e-6);
  // The same jump allowed by the originals is no flip.
  EXPECT_EQ(measureJointJumps(s, m, kFlipDegreesPerFrame, &j.perJointMax).flipFrames, 0);
}

}  // namespace
}  // namespace mm
