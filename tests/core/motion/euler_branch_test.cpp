#include "core/motion/euler_branch.h"

#include <gtest/gtest.h>

#include <numbers>

#include "core/io/clip_io.h"
#include "core/motion/quat_motion.h"
#include "core/motion/rotations.h"
#include "support/synthetic_clip.h"
#include "support/test_data.h"
#include "support/tolerances.h"

namespace mm {
namespace {

constexpr double kPi = std::numbers::pi;

// The other Euler solution of a 3-dof joint (rotations.h), written into the row.
void otherSolution(const Skeleton& s, int joint, double* row) {
  const RotationLayout l = rotationLayout(s, joint).value();
  ASSERT_EQ(l.count, 3);
  row[l.column[0]] += kPi;
  row[l.column[1]] = (l.axis[0] == l.axis[2] ? 0.0 : kPi) - row[l.column[1]];
  row[l.column[2]] += kPi;
}

double roundTripDifference(const Skeleton& s, const Motion& m, const Motion& rebranched, const double* seed) {
  const Motion back = toMotion(toQuatMotion(s, m).value(), seed);
  return (back.values - rebranched.values).cwiseAbs().maxCoeff();
}

// Angles moved by 2 pi and 3-dof joints put on their other solution in some frames: the branch of the seed and
// continuity give the original angles back, as the round trip through quaternions does.
TEST(EulerBranch, UndoesWrapsAndTheOtherSolution) {
  const Skeleton s = test::syntheticSkeleton();
  const Motion m = test::syntheticMotion(s, 200, 120.0, 2.0);  // the root heading turns through 720 degrees
  Motion scrambled = m;
  for (int f = 0; f < scrambled.frameCount(); f += 3) {
    double* row = scrambled.values.row(f).data();
    row[4] -= 4 * kPi;                         // root ry
    row[9] += 2 * kPi;                         // ltibia rx (1 dof)
    if (f % 2 == 0) otherSolution(s, 1, row);  // lfemur (x y z in ASF order)
    if (f % 5 == 0) otherSolution(s, 0, row);  // root
  }
  Motion r = scrambled;
  ASSERT_TRUE(rebranchMotion(s, r, m.values.row(0).data()).ok());
  EXPECT_LT((r.values - m.values).cwiseAbs().maxCoeff(), test::kRebranchRadians);
  EXPECT_LT(roundTripDifference(s, scrambled, r, m.values.row(0).data()), test::kRebranchRadians);
  EXPECT_LT(test::maxPositionError(s, scrambled, r), test::kEulerPoseMetres);
}

TEST(EulerBranch, WithoutSeedWrapsTheFirstFrameAsTheRoundTrip) {
  const Skeleton s = test::syntheticSkeleton();
  Motion m = test::syntheticMotion(s, 50);
  m.values.row(0).array() += 6 * kPi;
  Motion r = m;
  ASSERT_TRUE(rebranchMotion(s, r, nullptr).ok());
  EXPECT_LT(roundTripDifference(s, m, r, nullptr), test::kRebranchRadians);
}

// Real clips: one clip on the branch of another actor's first frame, against the round trip.
TEST(EulerBranch, RealClipMatchesTheQuaternionRoundTrip) {
  MM_REQUIRE_DATA();
  const auto root = test::dataRoot() / "hdm05";
  const Clip a = loadAsfAmc(root / "asf/HDM_bd.asf", root / "amc/grabHighR/HDM_bd_grabHighR_001_120.amc").value();
  const Clip b =
      loadAsfAmc(root / "asf/HDM_tr.asf", root / "amc/depositFloorR/HDM_tr_depositFloorR_027_120.amc").value();
  Motion r = a.motion;
  ASSERT_TRUE(rebranchMotion(a.skeleton, r, b.motion.values.row(0).data()).ok());
  EXPECT_LT(roundTripDifference(a.skeleton, a.motion, r, b.motion.values.row(0).data()), test::kRebranchRadians);
  EXPECT_LT(test::maxPositionError(a.skeleton, a.motion, r), test::kEulerPoseMetres);
}

TEST(EulerBranch, WrongWidthIsAnError) {
  const Skeleton s = test::syntheticSkeleton();
  Motion m = test::syntheticMotion(s, 3);
  m.values.conservativeResize(3, 5);
  const Status st = rebranchMotion(s, m, nullptr);
  ASSERT_FALSE(st.ok());
  EXPECT_NE(st.error().message.find("expects"), std::string::npos);
}

}  // namespace
}  // namespace mm
