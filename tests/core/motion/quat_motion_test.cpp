#include "core/motion/quat_motion.h"

#include <gtest/gtest.h>

#include "support/synthetic_clip.h"
#include "support/tolerances.h"

namespace mm {
namespace {

TEST(QuatMotion, LayoutListsChannelsThenQuaternions) {
  const Skeleton s = test::syntheticSkeleton();
  const QuatLayout l = quatLayout(s).value();
  EXPECT_EQ(l.channelCount(), 3);  // root tx ty tz
  EXPECT_EQ(l.rotationCount(), 6);
  EXPECT_EQ(l.width(), 3 + 24);
  EXPECT_EQ(l.quatColumn(0), 3);
  EXPECT_EQ(l.rotationIndex(2), 2);
  EXPECT_EQ(l.channelIndex(1), 1);
  EXPECT_EQ(l.channelIndex(3), -1);
}

TEST(QuatMotion, RoundTripKeepsThePoseAndHemisphere) {
  const Skeleton s = test::syntheticSkeleton();
  const Motion m = test::syntheticMotion(s, 400, 120.0, 2.0);  // root heading turns twice: 720 degrees
  const QuatMotion q = toQuatMotion(s, m).value();
  for (int f = 1; f < q.frameCount(); ++f)
    for (int r = 0; r < q.layout.rotationCount(); ++r) {
      EXPECT_GE(q.quat(f, r).dot(q.quat(f - 1, r)), 0.0);
      EXPECT_NEAR(q.quat(f, r).norm(), 1.0, test::kExact);
    }
  const Motion back = toMotion(q, m.values.row(0).data());
  EXPECT_LT(test::maxPositionError(s, m, back), test::kEulerPoseMetres);
  // Angles continuous (the data is): the root heading went through 720 degrees without a wrap.
  EXPECT_LT((back.values - m.values).cwiseAbs().maxCoeff(), 1e-9);
}

TEST(QuatMotion, WrongWidthIsAnError) {
  const Skeleton s = test::syntheticSkeleton();
  Motion m = test::syntheticMotion(s, 3);
  m.values.conservativeResize(3, 5);
  const Result<QuatMotion> q = toQuatMotion(s, m);
  ASSERT_FALSE(q.ok());
  EXPECT_NE(q.error().message.find("expects"), std::string::npos);
}

}  // namespace
}  // namespace mm
