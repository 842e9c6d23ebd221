// Conversion between ASF/AMC and BVH on real clips, always through the written text: joint world positions must
// survive within 0.1 mm (kBvhPositionMetres). Joints are matched by name (the BVH writer orders joints depth-first,
// bvhToAsf adds link bones).
#include <gtest/gtest.h>

#include <cstdio>

#include "core/io/amc.h"
#include "core/io/asf.h"
#include "core/io/bvh.h"
#include "core/io/bvh_convert.h"
#include "core/io/clip_io.h"
#include "core/io/skeleton_builder.h"
#include "core/motion/kinematics.h"
#include "support/test_data.h"
#include "support/tolerances.h"

namespace mm {
namespace {

struct Distance {
  double max = 0;   // metres, over joints (origins and segment ends) and frames
  int matched = 0;  // joints of `a` found in `b`
};

// Largest distance between same-named joints' origins and segment ends.
Distance compareByName(const Clip& a, const Clip& b) {
  const Eigen::MatrixXd oa = jointOrigins(a.skeleton, a.motion), ob = jointOrigins(b.skeleton, b.motion);
  const Eigen::MatrixXd ta = jointTips(a.skeleton, a.motion), tb = jointTips(b.skeleton, b.motion);
  Distance d;
  EXPECT_EQ(a.motion.frameCount(), b.motion.frameCount());
  const int frames = std::min(a.motion.frameCount(), b.motion.frameCount());
  for (int j = 0; j < a.skeleton.jointCount(); ++j) {
    const int k = b.skeleton.findJoint(a.skeleton.joints[static_cast<size_t>(j)].name);
    if (k < 0) continue;
    ++d.matched;
    for (int f = 0; f < frames; ++f) {
      d.max = std::max(d.max, (oa.block<1, 3>(f, 3 * j) - ob.block<1, 3>(f, 3 * k)).norm());
      d.max = std::max(d.max, (ta.block<1, 3>(f, 3 * j) - tb.block<1, 3>(f, 3 * k)).norm());
    }
  }
  return d;
}

Clip throughBvhText(const Clip& asf) {
  auto bvh = asfToBvh(asf.skeleton, asf.motion);
  EXPECT_TRUE(bvh) << bvh.error().what();
  auto text = writeBvh(bvh->skeleton, bvh->motion);
  EXPECT_TRUE(text) << text.error().what();
  auto back = parseBvh(*text, asf.motion.name + ".bvh");
  EXPECT_TRUE(back) << back.error().what();
  return std::move(back).value();
}

Clip throughAsfAmcText(const Clip& bvh) {
  auto asf = bvhToAsf(bvh.skeleton, bvh.motion);
  EXPECT_TRUE(asf) << asf.error().what();
  auto asfText = writeAsf(asf->skeleton);
  EXPECT_TRUE(asfText) << asfText.error().what();
  auto raw = parseAsf(*asfText, "converted.asf");
  EXPECT_TRUE(raw) << raw.error().what();
  auto skeleton = buildSkeleton(*raw);
  EXPECT_TRUE(skeleton) << skeleton.error().what();
  auto amc = parseAmc(writeAmc(asf->skeleton, asf->motion), "converted.amc");
  EXPECT_TRUE(amc) << amc.error().what();
  auto motion = buildMotion(*amc, *skeleton, bvh.motion.fps);
  EXPECT_TRUE(motion) << motion.error().what();
  Clip clip;
  clip.skeleton = std::move(skeleton).value();
  clip.motion = std::move(motion).value();
  return clip;
}

class AmcToBvh : public ::testing::TestWithParam<const char*> {};

TEST_P(AmcToBvh, WrittenBvhKeepsJointPositionsWithinATenthOfAMillimetre) {
  MM_REQUIRE_DATA();
  const auto amcPath = test::dataRoot() / GetParam();
  auto asfPath = pairedAsf(amcPath);
  ASSERT_TRUE(asfPath) << asfPath.error().what();
  auto clip = loadAsfAmc(*asfPath, amcPath);
  ASSERT_TRUE(clip) << clip.error().what();
  const Clip bvh = throughBvhText(*clip);
  const Distance d = compareByName(*clip, bvh);
  EXPECT_EQ(d.matched, clip->skeleton.jointCount());
  EXPECT_LT(d.max, test::kBvhPositionMetres);
  std::printf("[ figure ] AMC -> BVH text -> read, %s: max joint error %.3g mm over %d frames\n", GetParam(),
              d.max * 1000, clip->motion.frameCount());
  // And back: BVH -> ASF/AMC text -> read gives the AMC's positions again.
  const Clip again = throughAsfAmcText(bvh);
  const Distance d2 = compareByName(*clip, again);
  EXPECT_EQ(d2.matched, clip->skeleton.jointCount());
  EXPECT_LT(d2.max, test::kBvhPositionMetres);
  std::printf("[ figure ] AMC -> BVH -> AMC (all through text), %s: max joint error %.3g mm\n", GetParam(),
              d2.max * 1000);
}

// Walks, a hop, dance, a kick and lying on the floor (large rotations, near gimbal lock) from CMU and HDM05.
INSTANTIATE_TEST_SUITE_P(
    Clips, AmcToBvh,
    ::testing::Values("cmu/amc/16_15.amc", "cmu/amc/05_02.amc", "cmu/amc/131_03.amc", "cmu/amc/35_17.amc",
                      "hdm05/amc/kickLFront1Reps/HDM_bd_kickLFront1Reps_001_120.amc",
                      "hdm05/amc/lieDownFloor/HDM_tr_lieDownFloor_019_120.amc",
                      "hdm05/amc/rotateArmsBothBackward1Reps/HDM_mm_rotateArmsBothBackward1Reps_011_120.amc"));

TEST(BvhToAmc, Cmu16_15BvhThroughAsfAmcTextKeepsPositions) {
  MM_REQUIRE_DATA();
  auto bvh = loadBvh(test::dataRoot() / "cmu/bvh/16_15.bvh");
  ASSERT_TRUE(bvh) << bvh.error().what();
  const Clip amc = throughAsfAmcText(*bvh);
  // IMUSim's root children start at three points: link bones stand in for the hip joints.
  EXPECT_GE(amc.skeleton.findJoint("lfemur_link"), 0);
  EXPECT_GE(amc.skeleton.findJoint("rfemur_link"), 0);
  const Distance d = compareByName(*bvh, amc);
  EXPECT_EQ(d.matched, bvh->skeleton.jointCount());
  EXPECT_LT(d.max, test::kBvhPositionMetres);
  std::printf("[ figure ] BVH 16_15 -> ASF/AMC text -> read: max joint error %.3g mm\n", d.max * 1000);
}

}  // namespace
}  // namespace mm
