#include "core/physics/flight.h"

#include <gtest/gtest.h>

#include <cmath>

namespace mm {
namespace {

// Acceleration rows: -9.81 (+ e) vertical during [a, b], 0 elsewhere.
Eigen::MatrixXd freeFallBetween(int n, int a, int b, double e = 0.0) {
  Eigen::MatrixXd acc = Eigen::MatrixXd::Zero(n, 3);
  for (int f = a; f <= b; ++f) acc(f, 1) = -9.81 + e;
  return acc;
}

TEST(Flight, FindsOnePhase) {
  const auto p = detectFlight(freeFallBetween(100, 30, 70), 120.0);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].first, 30);
  EXPECT_EQ(p[0].last, 70);
}

TEST(Flight, ShortPhasesAreDropped) {
  EXPECT_TRUE(detectFlight(freeFallBetween(100, 30, 34), 120.0).empty());   // 5 frames < 0.05 s
  EXPECT_EQ(detectFlight(freeFallBetween(100, 30, 35), 120.0).size(), 1u);  // 6 frames
}

TEST(Flight, HysteresisKeepsAPhaseThroughSmallExcursions) {
  FlightOptions o;
  o.enterThreshold = 2.0;
  o.exitThreshold = 3.0;
  Eigen::MatrixXd acc = freeFallBetween(100, 30, 70);
  acc(50, 1) = -9.81 + 2.5;  // between enter (2) and exit (3): stays in flight
  auto p = detectFlight(acc, 120.0, o);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].length(), 41);
  acc(50, 1) = -9.81 + 3.5;  // above exit: two phases, unless the gap is merged
  EXPECT_EQ(detectFlight(acc, 120.0, o).size(), 1u);
  FlightOptions noMerge = o;
  noMerge.mergeGapSeconds = 0.0;
  p = detectFlight(acc, 120.0, noMerge);
  ASSERT_EQ(p.size(), 2u);
  EXPECT_EQ(p[0].last, 49);
  EXPECT_EQ(p[1].first, 51);
  // A phase may not start on a frame only below the exit threshold.
  EXPECT_TRUE(detectFlight(freeFallBetween(100, 30, 70, 2.5), 120.0, o).empty());
}

TEST(Flight, GapsUpToMergeGapAreJoined) {
  Eigen::MatrixXd acc = freeFallBetween(100, 20, 80);
  for (int f = 40; f < 46; ++f) acc(f, 1) = 0.0;  // 6 frames = 0.05 s: joined
  auto p = detectFlight(acc, 120.0);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].first, 20);
  EXPECT_EQ(p[0].last, 80);
  acc(46, 1) = 0.0;  // 7 frames: two phases
  p = detectFlight(acc, 120.0);
  ASSERT_EQ(p.size(), 2u);
  // Two short pieces joined by a short gap make one phase long enough to keep.
  acc = freeFallBetween(100, 20, 23);
  acc.middleRows(26, 3) = freeFallBetween(3, 0, 2);
  EXPECT_EQ(detectFlight(acc, 120.0).size(), 1u);
}

TEST(Flight, PhaseRunningToTheEndIsClosed) {
  const auto p = detectFlight(freeFallBetween(50, 20, 49), 120.0);
  ASSERT_EQ(p.size(), 1u);
  EXPECT_EQ(p[0].last, 49);
}

TEST(Flight, FlagsAndTrimmedMean) {
  const Eigen::MatrixXd acc = freeFallBetween(100, 30, 70);
  const std::vector<FrameInterval> p = {{30, 70}};
  const std::vector<int> flags = flightFlags(p, 100);
  EXPECT_EQ(flags[29], 0);
  EXPECT_EQ(flags[30], 1);
  EXPECT_EQ(flags[70], 1);
  int count = 0;
  EXPECT_NEAR(meanOverPhases(acc, 1, p, 5, &count), -9.81, 1e-12);
  EXPECT_EQ(count, 31);
  EXPECT_TRUE(std::isnan(meanOverPhases(acc, 1, p, 30)));
}

}  // namespace
}  // namespace mm
