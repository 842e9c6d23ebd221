#include "app/gui/playback.h"

#include <gtest/gtest.h>

namespace mm::app {
namespace {

Playback clip(int frames, double fps) {
  Playback p;
  setClip(p, frames, fps);
  return p;
}

TEST(Playback, AdvancesAtSpeedInFrames) {
  Playback p = clip(31, 30.0);
  advance(p, 0.5);
  EXPECT_NEAR(p.position, 15.0, 1e-9);
  EXPECT_EQ(p.frame(), 15);
  p.speed = 2.0;
  advance(p, 0.2);
  EXPECT_NEAR(p.position, 27.0, 1e-9);
}

TEST(Playback, LoopWrapsAroundTheEnd) {
  Playback p = clip(31, 30.0);  // 30 frame intervals = 1 s
  advance(p, 1.25);
  EXPECT_NEAR(p.position, 7.5, 1e-9);
  EXPECT_TRUE(p.playing);
  p.speed = -1.0;
  advance(p, 0.5);  // 7.5 - 15 -> wraps to 22.5
  EXPECT_NEAR(p.position, 22.5, 1e-9);
}

TEST(Playback, WithoutLoopStopsAtTheEnd) {
  Playback p = clip(31, 30.0);
  p.loop = false;
  advance(p, 3.0);
  EXPECT_DOUBLE_EQ(p.position, 30.0);
  EXPECT_EQ(p.frame(), 30);
  EXPECT_FALSE(p.playing);
  togglePlay(p);  // play again from the start
  EXPECT_TRUE(p.playing);
  EXPECT_DOUBLE_EQ(p.position, 0.0);
}

TEST(Playback, PausedDoesNotMove) {
  Playback p = clip(31, 30.0);
  p.playing = false;
  advance(p, 1.0);
  EXPECT_DOUBLE_EQ(p.position, 0.0);
}

TEST(Playback, StepPausesAndMovesWholeFrames) {
  Playback p = clip(10, 30.0);
  scrub(p, 3.6);
  step(p, 1);
  EXPECT_FALSE(p.playing);
  EXPECT_DOUBLE_EQ(p.position, 4.0);
  step(p, -5);  // loops: 4 - 5 = -1 -> 8 (period 9)
  EXPECT_DOUBLE_EQ(p.position, 8.0);
  p.loop = false;
  step(p, 5);
  EXPECT_DOUBLE_EQ(p.position, 9.0);
  step(p, -20);
  EXPECT_DOUBLE_EQ(p.position, 0.0);
}

TEST(Playback, ScrubClampsAndKeepsPlayState) {
  Playback p = clip(10, 30.0);
  scrub(p, 42.0);
  EXPECT_DOUBLE_EQ(p.position, 9.0);
  EXPECT_TRUE(p.playing);
  scrub(p, -3.0);
  EXPECT_DOUBLE_EQ(p.position, 0.0);
  EXPECT_DOUBLE_EQ(p.fraction(), 0.0);
  scrub(p, 4.5);
  EXPECT_DOUBLE_EQ(p.fraction(), 0.5);
}

TEST(Playback, ShorterClipKeepsPositionInside) {
  Playback p = clip(100, 30.0);
  scrub(p, 80.0);
  setClip(p, 20, 30.0);
  EXPECT_DOUBLE_EQ(p.position, 19.0);
  setClip(p, 1, 0.0);  // degenerate clip: one frame, default rate
  EXPECT_EQ(p.frame(), 0);
  EXPECT_DOUBLE_EQ(p.fps, 30.0);
  advance(p, 1.0);
  EXPECT_EQ(p.frame(), 0);
}

}  // namespace
}  // namespace mm::app
