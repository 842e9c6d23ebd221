#include "core/io/bvh.h"

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "core/motion/kinematics.h"
#include "support/test_data.h"
#include "support/tolerances.h"

namespace mm {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// Root with absolute positions and Z X Y rotations, an arm of 10 units along +X with one child along -Y.
constexpr const char* kSmall =
    "HIERARCHY\n"
    "ROOT hips\n"
    "{\n"
    "  OFFSET 1 2 3\n"
    "  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n"
    "  JOINT arm\n"
    "  {\n"
    "    OFFSET 10 0 0\n"
    "    CHANNELS 3 Yrotation Xrotation Zrotation\n"
    "    JOINT hand\n"
    "    {\n"
    "      OFFSET 0 -5 0\n"
    "      CHANNELS 1 Zrotation\n"
    "      End Site\n"
    "      {\n"
    "        OFFSET 0 -2 0\n"
    "      }\n"
    "    }\n"
    "  }\n"
    "}\n"
    "MOTION\n"
    "Frames: 2\n"
    "Frame Time: 0.00833333\n"
    "1 2 3 0 0 0 0 0 0 0\n"
    "11 2 3 90 0 0 0 0 0 90\n";

void expectNear(const Eigen::Vector3d& a, const Eigen::Vector3d& b, double tol) {
  EXPECT_NEAR((a - b).norm(), 0.0, tol) << "got " << a.transpose() << " expected " << b.transpose();
}

TEST(Bvh, ReadsHierarchyChannelsAndUnits) {
  auto clip = parseBvh(kSmall, "small.bvh");
  ASSERT_TRUE(clip) << clip.error().what();
  const Skeleton& s = clip->skeleton;
  ASSERT_EQ(s.jointCount(), 3);
  EXPECT_EQ(s.convention, EulerConvention::kFirstOutermost);
  EXPECT_EQ(s.joints[2].parent, 1);
  EXPECT_EQ(s.joints[1].channels, (std::vector<Channel>{Channel::kRy, Channel::kRx, Channel::kRz}));
  EXPECT_EQ(s.dofCount(), 10);
  expectNear(s.joints[1].offset, {0.1, 0, 0}, test::kExact);
  expectNear(s.joints[1].tip, {0, -0.05, 0}, test::kExact);  // the single child's offset
  expectNear(s.joints[2].tip, {0, -0.02, 0}, test::kExact);  // the End Site
  EXPECT_EQ(clip->motion.frameCount(), 2);
  EXPECT_DOUBLE_EQ(clip->motion.fps, 120.0);  // 0.00833333 s snaps to 120 Hz
  EXPECT_NEAR(clip->motion.values(1, 3), 90 * kDeg, test::kExact);
}

TEST(Bvh, AbsolutePositionsAndKnownPose) {
  auto clip = parseBvh(kSmall, "small.bvh");
  ASSERT_TRUE(clip);
  const Skeleton& s = clip->skeleton;
  // Frame 1: root at the channel position (1, 2, 3) cm, the OFFSET is replaced, not added.
  Pose p = computePose(s, clip->motion.values.row(0).data());
  expectNear(p.origin[0], {0.01, 0.02, 0.03}, test::kExact);
  expectNear(p.origin[2], {0.11, -0.03, 0.03}, test::kExact);
  // Frame 2: root moved to x = 11 cm and turned 90 degrees about Z; the hand's Z rotation of 90 turns the tip.
  p = computePose(s, clip->motion.values.row(1).data());
  expectNear(p.origin[0], {0.11, 0.02, 0.03}, test::kExact);
  expectNear(p.origin[1], {0.11, 0.12, 0.03}, test::kExact);  // +X arm turned to +Y
  expectNear(p.origin[2], {0.16, 0.12, 0.03}, test::kExact);  // -Y child turned to +X
  expectNear(p.tip[2], {0.16, 0.14, 0.03}, test::kExact);     // Rz(180) total: -Y tip points to +Y
}

TEST(Bvh, PositionsAddedToOffsetWhenAsked) {
  BvhReadOptions o;
  o.positions = BvhPositions::kAddToOffset;
  auto clip = parseBvh(kSmall, "small.bvh", o);
  ASSERT_TRUE(clip);
  const Pose p = computePose(clip->skeleton, clip->motion.values.row(0).data());
  expectNear(p.origin[0], {0.02, 0.04, 0.06}, test::kExact);
}

TEST(Bvh, CrlfAndLengthUnit) {
  std::string crlf;
  for (const char* c = kSmall; *c; ++c) {
    if (*c == '\n') crlf += '\r';
    crlf += *c;
  }
  BvhReadOptions o;
  o.lengthToMetres = 1.0;
  auto clip = parseBvh(crlf, "crlf.bvh", o);
  ASSERT_TRUE(clip) << clip.error().what();
  expectNear(clip->skeleton.joints[1].offset, {10, 0, 0}, test::kExact);
  EXPECT_EQ(clip->motion.frameCount(), 2);
}

TEST(Bvh, WriteReadRoundTripOfTheSmallFile) {
  auto a = parseBvh(kSmall, "small.bvh");
  ASSERT_TRUE(a);
  auto text = writeBvh(a->skeleton, a->motion);
  ASSERT_TRUE(text) << text.error().what();
  auto b = parseBvh(*text, "again.bvh");
  ASSERT_TRUE(b) << b.error().what() << "\n" << *text;
  const Eigen::MatrixXd pa = allPoints(a->skeleton, a->motion), pb = allPoints(b->skeleton, b->motion);
  EXPECT_LT((pa - pb).cwiseAbs().maxCoeff(), test::kRoundTripMetres);
  // The written root OFFSET is 0 on the axes its position channels carry, so either reading agrees.
  BvhReadOptions add;
  add.positions = BvhPositions::kAddToOffset;
  auto c = parseBvh(*text, "again.bvh", add);
  ASSERT_TRUE(c);
  EXPECT_LT((allPoints(c->skeleton, c->motion) - pa).cwiseAbs().maxCoeff(), test::kRoundTripMetres);
}

TEST(Bvh, WriterRefusesAsfSkeletons) {
  auto a = parseBvh(kSmall, "small.bvh");
  ASSERT_TRUE(a);
  Skeleton s = a->skeleton;
  s.convention = EulerConvention::kFirstInnermost;
  EXPECT_FALSE(writeBvh(s, a->motion));
  s = a->skeleton;
  s.joints[1].axis = axisRotation(2, 0.5);
  auto r = writeBvh(s, a->motion);
  ASSERT_FALSE(r);
  EXPECT_NE(r.error().message.find("asfToBvh"), std::string::npos);
}

// cmu/bvh/16_15.bvh: IMUSim's conversion of CMU 16_15, 471 frames at 120 Hz.
TEST(BvhReal, Cmu16_15ReadsAndItsOffsetsAreCentimetres) {
  MM_REQUIRE_DATA();
  auto clip = loadBvh(test::dataRoot() / "cmu/bvh/16_15.bvh");
  ASSERT_TRUE(clip) << clip.error().what();
  const Skeleton& s = clip->skeleton;
  EXPECT_EQ(clip->motion.frameCount(), 471);
  EXPECT_DOUBLE_EQ(clip->motion.fps, 120.0);
  // IMUSim drops the dof-less hip joints (lhipjoint, rhipjoint): 29 of the ASF's 31 joints.
  EXPECT_EQ(s.jointCount(), 29);
  EXPECT_EQ(s.findJoint("lhipjoint"), -1);
  // Unit: the lradius OFFSET (29.0864) is the lhumerus length of 16.asf (5.1531) * 5.6444: centimetres.
  const int lradius = s.findJoint("lradius");
  ASSERT_GE(lradius, 0);
  EXPECT_NEAR(s.joints[static_cast<size_t>(lradius)].offset.norm(), 5.1531 * 0.056444, 1e-5);
  // The root OFFSET equals the first frame's position channels: positions are absolute.
  const Pose p = computePose(s, clip->motion.values.row(0).data());
  expectNear(p.origin[0], {0.06939, 0.97422, -1.51953}, 1e-9);
  EXPECT_GT(restHeight(s), 1.4);
  EXPECT_LT(restHeight(s), 2.1);
}

TEST(BvhReal, Cmu16_15RoundTripsThroughTheWriter) {
  MM_REQUIRE_DATA();
  auto a = loadBvh(test::dataRoot() / "cmu/bvh/16_15.bvh");
  ASSERT_TRUE(a) << a.error().what();
  auto text = writeBvh(a->skeleton, a->motion);
  ASSERT_TRUE(text) << text.error().what();
  auto b = parseBvh(*text, "16_15_again.bvh");
  ASSERT_TRUE(b) << b.error().what();
  ASSERT_EQ(b->skeleton.jointCount(), a->skeleton.jointCount());
  for (int j = 0; j < a->skeleton.jointCount(); ++j) {
    EXPECT_EQ(b->skeleton.joints[static_cast<size_t>(j)].name, a->skeleton.joints[static_cast<size_t>(j)].name);
    EXPECT_EQ(b->skeleton.joints[static_cast<size_t>(j)].channels, a->skeleton.joints[static_cast<size_t>(j)].channels);
  }
  // Values equal to the printed precision: 1e-6 degrees, 1e-6 cm (= 1e-8 m), here rotations only (the root's
  // position moved from OFFSET into its channels).
  ASSERT_EQ(b->motion.values.cols(), a->motion.values.cols());
  double maxDeg = 0;
  for (int j = 0; j < a->skeleton.jointCount(); ++j) {
    const Joint& jt = a->skeleton.joints[static_cast<size_t>(j)];
    for (size_t k = 0; k < jt.channels.size(); ++k)
      if (isRotation(jt.channels[k]))
        maxDeg = std::max(maxDeg, (a->motion.values.col(jt.firstDof + static_cast<int>(k)) -
                                   b->motion.values.col(jt.firstDof + static_cast<int>(k)))
                                          .cwiseAbs()
                                          .maxCoeff() /
                                      kDeg);
  }
  EXPECT_LE(maxDeg, 0.5e-6 + 1e-12);
  const Eigen::MatrixXd pa = allPoints(a->skeleton, a->motion), pb = allPoints(b->skeleton, b->motion);
  const double maxPos = (pa - pb).cwiseAbs().maxCoeff();
  EXPECT_LT(maxPos, test::kRoundTripMetres * 10);
  std::printf("[ figure ] 16_15.bvh read -> write -> read: max rotation change %.3g deg, max position change %.3g m\n",
              maxDeg, maxPos);
  // Writing again gives the same text.
  auto again = writeBvh(b->skeleton, b->motion);
  ASSERT_TRUE(again);
  EXPECT_EQ(*again, *text);
}

}  // namespace
}  // namespace mm
