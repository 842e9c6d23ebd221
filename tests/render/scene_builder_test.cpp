#include "render/scene_builder.h"

#include <gtest/gtest.h>

#include "render/clip_scene.h"
#include "test_figures.h"

namespace mm::render {
namespace {

TEST(SceneBuilder, FigureHasABoneForEveryNonZeroSegmentAndTipsForLeaves) {
  const Skeleton s = test::handMadeSkeleton();
  const Motion m = test::handMadeWalk(s, 4);
  const Figure f = figureAtFrame(s, m, 0, kRed);
  // 21 joint origins; tips for ltoes, rtoes, head, lhand, rhand; one extra head-sphere point.
  EXPECT_EQ(f.points.size(), 21u + 5u + 1u);
  // Every joint but the root has a non-zero offset here: 20 child -> parent bones + 5 tip bones.
  EXPECT_EQ(f.segments.size(), 20u + 5u);
  EXPECT_GE(f.headPoint, 0);
  for (const auto& seg : f.segments) {
    EXPECT_GT(glm::distance(f.points[static_cast<size_t>(seg[0])], f.points[static_cast<size_t>(seg[1])]), 1e-4f);
  }
}

TEST(SceneBuilder, ZeroLengthBonesAreSkipped) {
  Skeleton s = test::handMadeSkeleton();
  s.joints[static_cast<size_t>(s.findJoint("lclavicle"))].offset.setZero();  // clavicle origin = thorax origin
  const Motion m = test::handMadeWalk(s, 2);
  const Figure f = figureAtFrame(s, m, 0, kRed);
  EXPECT_EQ(f.segments.size(), 20u + 5u - 1u);
}

TEST(SceneBuilder, OnionSkinAddsFadingGhostsInsideTheClip) {
  const Skeleton s = test::handMadeSkeleton();
  const Motion m = test::handMadeWalk(s, 40);
  Scene scene;
  addOnionSkin(scene, s, m, 5, 3, 4, kRed);  // frames -7 (skipped), -3 (skipped), 1, 9, 13, 17
  EXPECT_EQ(scene.figures.size(), 4u);
  for (const Figure& g : scene.figures) {
    EXPECT_LT(g.opacity, 1.0f);
    EXPECT_FALSE(g.castsShadow);
  }
}

TEST(SceneBuilder, TrailsAndFrontYaw) {
  const Skeleton s = test::handMadeSkeleton();
  const Motion m = test::handMadeWalk(s, 40);
  const Trail t = jointTrail(s, m, 0, 0, 39, 3, kBlue);
  EXPECT_EQ(t.points.size(), 14u);
  EXPECT_GT(t.points.back().z, t.points.front().z);  // the hand-made walk goes along +Z
  // Left hip at +X and the figure facing +Z: the front view looks from +Z, yaw 0.
  EXPECT_NEAR(frontYawDegrees(s, m, 0), 0.0f, 1e-3f);
}

}  // namespace
}  // namespace mm::render
