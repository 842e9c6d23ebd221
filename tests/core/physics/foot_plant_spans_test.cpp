// The timing side of footplant cleanup (physics/detail/foot_plant_spans.h) on hand-made masks: spans and bridged
// gaps, the fitted ball pins, fade weights and corrections, the ball's hold and the smoothed root lowering.
#include "core/physics/detail/foot_plant_spans.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

namespace mm {
namespace {

constexpr double kExact = 1e-12;

// One point (joint 0) moving along x at 1 cm per frame at height 0.05 m, 20 frames.
Eigen::MatrixXd walkingPoint() {
  Eigen::MatrixXd origins(20, 3);
  for (int f = 0; f < 20; ++f) origins.row(f) << 0.01 * f, 0.05, 0.0;
  return origins;
}

ContactMask maskOf(const std::vector<int>& row) {
  ContactMask m(1);
  for (int v : row) m[0].push_back(static_cast<unsigned char>(v));
  return m;
}

TEST(FootPlantSpans, RunsArePinnedAtTheirMeanAndShortGapsBridged) {
  const Eigen::MatrixXd origins = walkingPoint();
  const ContactMask mask = maskOf({0, 1, 1, 1, 0, 1, 1, 0, 0, 0, 1, 1, 0, 0, 0, 0, 0, 0, 0, 1});
  const std::vector<FootPin> runs = detail::findPlantSpans(mask, origins, {0}, {0.02}, 0);
  ASSERT_EQ(runs.size(), 4u);
  EXPECT_EQ(runs[0].firstFrame, 1);
  EXPECT_EQ(runs[0].lastFrame, 3);
  EXPECT_NEAR(runs[0].position.x(), 0.02, kExact);  // frames 1..3
  EXPECT_NEAR(runs[0].position.y(), 0.02, kExact);  // the pin height, not the point's
  const std::vector<FootPin> bridged = detail::findPlantSpans(mask, origins, {0}, {0.02}, 1);
  ASSERT_EQ(bridged.size(), 3u);  // the one-frame gap at 4 is bridged, the three-frame gap at 7..9 is not
  EXPECT_EQ(bridged[0].lastFrame, 6);
  EXPECT_NEAR(bridged[0].position.x(), (0.01 + 0.02 + 0.03 + 0.05 + 0.06) / 5, kExact);  // contact frames only
}

TEST(FootPlantSpans, FadesMeetThePinAtTheSpanEnds) {
  const Eigen::MatrixXd origins = walkingPoint();
  const ContactMask mask = maskOf({0, 0, 0, 0, 0, 0, 1, 1, 1, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0, 0});
  const std::vector<FootPin> pins = detail::findPlantSpans(mask, origins, {0}, {0.0}, 0);
  const auto frames = detail::plantFrames(pins, 1, 20, 3);
  EXPECT_DOUBLE_EQ(detail::plantFadeWeight(0, 3), 1.0);
  EXPECT_DOUBLE_EQ(detail::plantFadeWeight(4, 3), 0.0);
  for (int f = 0; f < 20; ++f) {
    const detail::PlantFrame& at = frames[0][static_cast<size_t>(f)];
    const int distance = f < 6 ? 6 - f : (f > 8 ? f - 8 : 0);
    EXPECT_DOUBLE_EQ(at.weight, detail::plantFadeWeight(distance, 3)) << f;
    EXPECT_EQ(at.inside >= 0, distance == 0) << f;
    // Point + correction: the pin inside; outside, the trajectory shifted by the faded offset at the span's end.
    const Eigen::Vector3d x = origins.row(f).transpose();
    const Eigen::Vector3d target = x + detail::plantCorrection(at, pins, origins, 0, {}, f);
    const int end = f < 6 ? 6 : 8;
    const Eigen::Vector3d shifted = x + at.weight * (pins[0].position - Eigen::Vector3d(origins.row(end).transpose()));
    EXPECT_LT((target - (distance == 0 ? pins[0].position : shifted)).norm(), kExact) << f;
  }
}

TEST(FootPlantSpans, BallPinsAreFittedToTheFootLength) {
  std::vector<FootPin> pins(2);
  pins[0] = {0, 0, 10, Eigen::Vector3d(0.0, 0.08, 0.0)};   // ankle
  pins[1] = {1, 6, 15, Eigen::Vector3d(0.0, 0.02, 0.15)};  // ball, 0.15 m ahead: farther than the foot allows
  detail::plantFitBallPins(0, 1, 0.12, pins);
  EXPECT_NEAR((pins[1].position - pins[0].position).norm(), 0.12, kExact);
  EXPECT_DOUBLE_EQ(pins[1].position.y(), 0.02);  // its height kept
  EXPECT_NEAR(pins[1].position.x(), 0.0, kExact);
}

TEST(FootPlantSpans, TheBallsHoldRampsBetweenAnkleAndBallSpans) {
  std::vector<detail::PlantFrame> ankle(12), ball(12);
  for (int f = 0; f <= 3; ++f) ankle[static_cast<size_t>(f)].inside = 0;
  for (int f = 8; f < 12; ++f) ball[static_cast<size_t>(f)].inside = 1;
  const std::vector<double> hold = detail::plantBallHold(ankle, ball);
  for (int f = 0; f <= 3; ++f) EXPECT_EQ(hold[static_cast<size_t>(f)], 0.0);
  for (int f = 8; f < 12; ++f) EXPECT_EQ(hold[static_cast<size_t>(f)], 1.0);
  for (int f = 4; f < 8; ++f) {
    EXPECT_GT(hold[static_cast<size_t>(f)], hold[static_cast<size_t>(f - 1)]);
    EXPECT_LT(hold[static_cast<size_t>(f)], 1.0);
  }
  EXPECT_NEAR(hold[5] + hold[6], 1.0, kExact);  // a raised cosine, symmetric about the gap's middle
}

TEST(FootPlantSpans, SmoothLoweringIsNeverBelowWhatIsNeeded) {
  std::vector<double> required(30, 0.0);
  required[10] = 0.03;
  required[11] = 0.01;
  required[20] = 0.02;
  const std::vector<double> smooth = detail::smoothPlantLowering(required, 3);
  for (size_t f = 0; f < required.size(); ++f) EXPECT_GE(smooth[f], required[f]) << f;
  EXPECT_DOUBLE_EQ(smooth[0], 0.0);
  EXPECT_DOUBLE_EQ(*std::max_element(smooth.begin(), smooth.end()), 0.03);
  for (size_t f = 1; f < smooth.size(); ++f) EXPECT_LE(std::abs(smooth[f] - smooth[f - 1]), 0.03 / 2) << f;
}

}  // namespace
}  // namespace mm
