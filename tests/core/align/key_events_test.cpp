// Key events and their spread over cells (key_events.h), on a made skeleton whose right arm rises and falls once:
// the events where they are by construction, moved by a known time warp, and the spread of the two timelines.
#include "core/align/key_events.h"

#include <gtest/gtest.h>

#include <cmath>
#include <functional>
#include <numbers>

#include "support/asf_like_skeleton.h"

namespace mm {
namespace {

constexpr int kFrames = 121;

// The right arm (rhumerus, rz) raised from sideways to straight up and back around frame 60 (a Gaussian bump),
// at frame time(f) of that motion.
Motion raisedArm(const Skeleton& s, const std::function<double(int)>& time) {
  Motion m;
  m.fps = 30.0;
  m.values = RowMatrix::Zero(kFrames, s.dofCount());
  const Joint& arm = s.joints[static_cast<size_t>(s.findJoint("rhumerus"))];
  for (int f = 0; f < kFrames; ++f) {
    m.values(f, 1) = 1.0;                      // root 1 m above the floor
    const double t = (time(f) - 60.0) / 15.0;  // a bump 15 frames wide around frame 60
    m.values(f, arm.firstDof + 2) = -0.5 * std::numbers::pi * std::exp(-t * t);
  }
  return m;
}

int frameOf(const std::vector<KeyEvent>& events, const std::string& name) {
  for (const KeyEvent& e : events)
    if (e.name == name) return e.frame;
  return -1;
}

TEST(KeyEvents, TheRaisedHandPeaksWhereItWasMade) {
  const Skeleton s = test::asfLikeSkeleton();
  auto events = findKeyEvents(s, raisedArm(s, [](int f) { return static_cast<double>(f); }));
  ASSERT_TRUE(events.ok()) << events.error().what();
  // The bump's top: the frames within a quarter of the height range from the top, alike on both sides of 60.
  const int reaches = frameOf(*events, "right hand gets high"), leaves = frameOf(*events, "right hand leaves high");
  EXPECT_GT(reaches, 40);
  EXPECT_LT(reaches, 60);
  EXPECT_EQ(reaches + leaves, 120);
  // The hand is low before and after the bump: two separate runs, no event.
  EXPECT_EQ(frameOf(*events, "right hand gets low"), -1);
  // The fastest frames are on both flanks of the bump alike: no event either.
  EXPECT_EQ(frameOf(*events, "right hand fastest"), -1);
  // Parts that do not move have no pronounced extreme.
  for (const char* part : {"left hand", "left foot", "right foot", "head"})
    EXPECT_EQ(frameOf(*events, std::string(part) + " gets high"), -1) << part;
  // The feet never leave the floor: no contact starts or ends.
  EXPECT_EQ(frameOf(*events, "left ankle contact start"), -1);
}

TEST(KeyEvents, AKnownWarpMovesThePeakAndSpreadsIt) {
  const Skeleton s = test::asfLikeSkeleton();
  // Played on a timeline whose time runs as 120 (f / 120)^2: what happens at time t comes at f = 120 sqrt(t / 120).
  auto slow = [](int f) { return (kFrames - 1) * std::pow(f / double(kFrames - 1), 2.0); };
  auto a = findKeyEvents(s, raisedArm(s, [](int f) { return static_cast<double>(f); }));
  auto b = findKeyEvents(s, raisedArm(s, slow));
  ASSERT_TRUE(a.ok() && b.ok());
  const int ra = frameOf(*a, "right hand gets high"), rb = frameOf(*b, "right hand gets high");
  ASSERT_GT(ra, 0);
  EXPECT_NEAR(rb, (kFrames - 1) * std::sqrt(ra / double(kFrames - 1)), 1.0);
  const std::vector<EventSpread> spread = eventSpread({*a, *b}, {kFrames, kFrames}, kFrames);
  const EventSpread* reach = nullptr;
  for (const EventSpread& e : spread)
    if (e.name == "right hand gets high") reach = &e;
  ASSERT_NE(reach, nullptr);
  EXPECT_EQ(reach->cells, 2);
  // Two cells: the mean of the fractions, and a standard deviation (over 2) of half their difference.
  EXPECT_NEAR(reach->meanFraction, (ra + rb) / 2.0 / (kFrames - 1), 1e-12);
  EXPECT_NEAR(reach->fraction, std::abs(rb - ra) / 2.0 / (kFrames - 1), 1e-12);
  EXPECT_NEAR(reach->frames, std::abs(rb - ra) / 2.0, 1e-9);
  // The same clip twice does not spread at all.
  for (const EventSpread& e : eventSpread({*a, *a}, {kFrames, kFrames}, kFrames)) EXPECT_EQ(e.fraction, 0.0) << e.name;
}

TEST(KeyEvents, OnlyEventsEveryCellHasAreSpread) {
  const std::vector<KeyEvent> one = {{"x", 10}, {"y", 20}}, two = {{"y", 30}};
  const std::vector<EventSpread> s = eventSpread({one, two}, {41, 41}, 41);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0].name, "y");
  EXPECT_TRUE(eventSpread({one}, {1}, 41).empty());  // a timeline of one frame has no fractions
  EXPECT_TRUE(eventSpread({one, two}, {41}, 41).empty());
}

TEST(KeyEvents, ShortClipsAndSkeletonsWithoutEffectorsAreErrors) {
  const Skeleton s = test::asfLikeSkeleton();
  Motion m = raisedArm(s, [](int f) { return static_cast<double>(f); });
  m.values.conservativeResize(2, Eigen::NoChange);
  EXPECT_FALSE(findKeyEvents(s, m).ok());
  Skeleton bare;
  bare.name = "bare";
  Joint root;
  root.name = "root";
  root.channels = {Channel::kTx, Channel::kTy, Channel::kTz};
  bare.joints.push_back(root);
  bare.assignDofIndices();
  Motion still;
  still.fps = 30.0;
  still.values = RowMatrix::Zero(5, 3);
  auto none = findKeyEvents(bare, still);
  ASSERT_FALSE(none.ok());
  EXPECT_NE(none.error().what().find("no hand, foot or head"), std::string::npos);
}

}  // namespace
}  // namespace mm
