#include "core/physics/foot_plant.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>
#include <vector>

#include "core/io/clip_io.h"
#include "core/motion/kinematics.h"
#include "core/motion/rotations.h"
#include "core/preprocess/preprocess.h"
#include "support/asf_like_skeleton.h"
#include "support/synthetic_clip.h"
#include "support/test_data.h"

namespace mm {
namespace {

constexpr double kCm = 100.0;
constexpr double kDegrees = 180.0 / std::numbers::pi;
// What a cleaned clip must meet at its contact frames (slide as measureFootSlideAt reports it, cm/s).
constexpr double kPlantedMeanCmPerS = 1.0;
constexpr double kPlantedP95CmPerS = 5.0;
constexpr double kPinHeightCm = 1.0;      // a pinned point's height vs its pin height
constexpr double kUntouchedMeanCm = 1.0;  // joints away from the spans and fades vs the input, mean distance
// The knees never turn faster than the input's fastest, plus this share of it. Why any: a contact at touch-down
// (CMU 35_01's right ankle at 1.7 s, 0.8 cm above its floor while still moving at 2.8 m/s) is pulled down to its
// pin within one fade (0.1 s) while the knee, 22 degrees from straight, extends at nearly its fastest; a centimetre
// of reach costs 7 degrees of knee there, 80-100 deg/s at the raised cosine's steepest. Measured: +2.0 % at 30 Hz,
// +7.5 % at 120 Hz (where the peak is resolved), 0 on the HDM05 and BVH clips.
constexpr double kKneeSpeedMarginShare = 0.10;
// How the clips are made to skate: a root drift of a few cm (two sine cycles over the clip, x and z out of phase)
// and a vertical bob (three cycles), so that the legs must both follow the pins and reach down to them.
constexpr double kDriftMetres = 0.04;
constexpr double kBobMetres = 0.01;
constexpr double kDriftCycles = 2.0;
constexpr double kBobCycles = 3.0;

Clip plantClip(const std::string& first, const std::string& second, double fps) {
  auto c = second.empty() ? loadAnyClip(test::dataRoot() / first, std::nullopt)
                          : loadAsfAmc(test::dataRoot() / first, test::dataRoot() / second);
  EXPECT_TRUE(c.ok()) << c.error().what();
  PreprocessOptions options;
  options.fps = fps;
  auto m = preprocess(c->skeleton, c->motion, options);
  EXPECT_TRUE(m.ok()) << m.error().what();
  c->motion = *m;
  return *c;
}

// Adds a world offset to the root's position at frame f (translation channels in the root's axis frame).
void moveRoot(const Skeleton& s, Motion& m, int f, const Eigen::Vector3d& world) {
  const Joint& root = s.joints[0];
  const Eigen::Vector3d local = root.axis.transpose() * world;
  for (size_t k = 0; k < root.channels.size(); ++k)
    if (isTranslation(root.channels[k]))
      m.values(f, root.firstDof + static_cast<int>(k)) += local[channelAxis(root.channels[k])];
}

Motion skate(const Skeleton& s, const Motion& m) {
  Motion out = m;
  const double span = std::max(1, m.frameCount() - 1);
  for (int f = 0; f < m.frameCount(); ++f) {
    const double t = 2.0 * std::numbers::pi * f / span;
    moveRoot(s, out, f,
             Eigen::Vector3d(kDriftMetres * std::sin(kDriftCycles * t), kBobMetres * std::sin(kBobCycles * t),
                             kDriftMetres * std::cos(kDriftCycles * t) - kDriftMetres));
  }
  return out;
}

// Hip, knee and ankle joints of every foot point's leg (the only joints plantFeet may turn).
std::vector<int> legJoints(const Skeleton& s, const FootSkating& feet) {
  std::vector<int> legs;
  for (const FootPointSkating& p : feet.points) {
    if (p.point.ends_with("ball")) continue;
    const int ankle = s.findJoint(p.joint), knee = s.joints[static_cast<size_t>(ankle)].parent;
    legs.insert(legs.end(), {ankle, knee, s.joints[static_cast<size_t>(knee)].parent});
  }
  return legs;
}

// The largest angular speed of the knees (deg/s): the angle between consecutive local rotations times fps.
double fastestKnee(const Skeleton& s, const Motion& m, const std::vector<int>& legs) {
  double fastest = 0.0;
  for (size_t k = 1; k < legs.size(); k += 3)
    for (int f = 1; f < m.frameCount(); ++f) {
      const Eigen::Quaterniond a(localRotation(s, legs[k], m.values.row(f - 1).data()));
      const Eigen::Quaterniond b(localRotation(s, legs[k], m.values.row(f).data()));
      fastest = std::max(fastest, rotationAngle(a, b) * kDegrees * m.fps);
    }
  return fastest;
}

// The detector's thresholds were chosen at 30 Hz (foot_skating.h; at 120 Hz its contacts flicker), so at another
// rate the contacts are found at 30 Hz and carried over by time: a frame between two 30 Hz frames is in contact
// when both are (a one-frame contact stays one frame).
bool carryContacts(const std::string& first, const std::string& second, double fps, ContactMask& mask) {
  const Clip coarse = plantClip(first, second, kDefaultFps);
  ContactMask coarseMask;
  if (!measureFootSkating(coarse.skeleton, coarse.motion, {}, nullptr, &coarseMask).ok()) return false;
  const int last = coarse.motion.frameCount() - 1;
  for (size_t p = 0; p < mask.size(); ++p)
    for (size_t f = 0; f < mask[p].size(); ++f) {
      const double t = static_cast<double>(f) * kDefaultFps / fps;
      const int below = std::min(last, static_cast<int>(std::floor(t))),
                above = std::min(last, static_cast<int>(std::ceil(t)));
      mask[p][f] = coarseMask[p][static_cast<size_t>(below)] && coarseMask[p][static_cast<size_t>(above)];
    }
  return true;
}

// The largest distance (cm) of a point's height from its pin height over its contact frames.
double worstPinHeightCm(const Skeleton& s, const Motion& m, const FootSkating& feet, const ContactMask& mask,
                        const std::vector<double>& heights) {
  const Eigen::MatrixXd origins = jointOrigins(s, m);
  double worst = 0.0;
  for (size_t p = 0; p < mask.size(); ++p) {
    const int c = 3 * s.findJoint(feet.points[p].joint) + 1;
    for (int f = 0; f < m.frameCount(); ++f)
      if (mask[p][static_cast<size_t>(f)]) worst = std::max(worst, kCm * std::abs(origins(f, c) - heights[p]));
  }
  return worst;
}

// Channel values that differ between the two clips outside the legs and the root translation.
int changedOutsideTheLegs(const Skeleton& s, const Motion& a, const Motion& b, const std::vector<int>& legs) {
  int changed = 0;
  for (int j = 0; j < s.jointCount(); ++j) {
    if (std::find(legs.begin(), legs.end(), j) != legs.end()) continue;
    const Joint& joint = s.joints[static_cast<size_t>(j)];
    for (size_t k = 0; k < joint.channels.size(); ++k) {
      if (j == 0 && isTranslation(joint.channels[k])) continue;
      const int col = joint.firstDof + static_cast<int>(k);
      for (int f = 0; f < a.frameCount(); ++f) changed += a.values(f, col) != b.values(f, col);
    }
  }
  return changed;
}

// Frames farther than the fade from every pinned span, and the mean distance (cm) of the joints there from the input.
double untouchedMeanCm(const Skeleton& s, const Motion& input, const FootPlantResult& plant, int* frames) {
  const int n = input.frameCount();
  std::vector<bool> near(static_cast<size_t>(n), false);
  for (const FootPin& pin : plant.pins)
    for (int f = std::max(0, pin.firstFrame - plant.fadeFrames); f <= std::min(n - 1, pin.lastFrame + plant.fadeFrames);
         ++f)
      near[static_cast<size_t>(f)] = true;
  const Eigen::MatrixXd before = jointOrigins(s, input), after = jointOrigins(s, plant.motion);
  double sum = 0.0;
  *frames = 0;
  for (int f = 0; f < n; ++f) {
    if (near[static_cast<size_t>(f)]) continue;
    for (int j = 0; j < s.jointCount(); ++j)
      sum += kCm * (after.row(f).segment<3>(3 * j) - before.row(f).segment<3>(3 * j)).norm() / s.jointCount();
    ++*frames;
  }
  return *frames ? sum / *frames : 0.0;
}

void checkPlant(const std::string& first, const std::string& second, double fps = kDefaultFps) {
  const Clip clip = plantClip(first, second, fps);
  const Skeleton& s = clip.skeleton;
  ContactMask mask;
  auto original = measureFootSkating(s, clip.motion, {}, nullptr, &mask);
  ASSERT_TRUE(original.ok()) << original.error().what();
  if (fps != kDefaultFps) {
    ASSERT_TRUE(carryContacts(first, second, fps, mask));
  }
  std::vector<double> heights;
  for (const FootPointSkating& p : original->points) heights.push_back(p.floorMetres);
  auto still = measureFootSlideAt(s, clip.motion, mask);  // the clip before the drift, at the same contacts
  ASSERT_TRUE(still.ok());
  const Motion input = skate(s, clip.motion);
  auto skating = measureFootSlideAt(s, input, mask);
  ASSERT_TRUE(skating.ok());
  EXPECT_GT(skating->pooled.meanCmPerS, kPlantedMeanCmPerS) << "the drifted input should skate";
  EXPECT_GT(skating->pooled.p95CmPerS, kPlantedP95CmPerS) << "the drifted input should skate";

  auto plant = plantFeet(s, input, mask, heights);
  ASSERT_TRUE(plant.ok()) << plant.error().what();
  const Motion& out = plant->motion;
  auto again = plantFeet(s, input, mask, heights);  // deterministic: the same bits
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(again->motion.values, out.values);
  auto planted = measureFootSlideAt(s, out, mask);
  ASSERT_TRUE(planted.ok());
  EXPECT_LE(planted->pooled.meanCmPerS, kPlantedMeanCmPerS) << first;
  EXPECT_LE(planted->pooled.p95CmPerS, kPlantedP95CmPerS) << first;

  // Heights at the contact frames, and the frames away from every span and its fades.
  const double worstHeightCm = worstPinHeightCm(s, out, *original, mask, heights);
  EXPECT_LE(worstHeightCm, kPinHeightCm) << first;
  int untouchedFrames = 0;
  const double untouchedCm = untouchedMeanCm(s, input, *plant, &untouchedFrames);
  EXPECT_LT(untouchedCm, kUntouchedMeanCm) << first;
  // The same with the contacts of the first half only: the second half is mostly away from every span.
  ContactMask firstHalf = mask;
  for (auto& row : firstHalf) std::fill(row.begin() + out.frameCount() / 2, row.end(), 0);
  auto half = plantFeet(s, input, firstHalf, heights);
  ASSERT_TRUE(half.ok());
  int halfFrames = 0;
  const double halfCm = untouchedMeanCm(s, input, *half, &halfFrames);
  EXPECT_LT(halfCm, kUntouchedMeanCm) << first;
  EXPECT_GT(halfFrames, out.frameCount() / 4) << first;

  // Knee speed, and every channel but the legs' and the root translation's exactly kept.
  const std::vector<int> legs = legJoints(s, *original);
  const double kneeIn = fastestKnee(s, input, legs), kneeOut = fastestKnee(s, out, legs);
  EXPECT_LE(kneeOut, kneeIn * (1.0 + kKneeSpeedMarginShare)) << first;
  EXPECT_EQ(changedOutsideTheLegs(s, out, input, legs), 0) << first;

  std::printf("[ figure ] %s: %d frames at %.0f Hz, %d spans, fade %d frames\n", first.c_str(), out.frameCount(),
              out.fps, plant->spans, plant->fadeFrames);
  std::printf(
      "[ figure ]   contact slide, original %.2f / %.2f cm/s, drifted %.2f / %.2f, planted %.3f / %.3f (mean / p95)\n",
      still->pooled.meanCmPerS, still->pooled.p95CmPerS, skating->pooled.meanCmPerS, skating->pooled.p95CmPerS,
      planted->pooled.meanCmPerS, planted->pooled.p95CmPerS);
  std::printf("[ figure ]   largest residual %.3f cm, height off pin %.3f cm, root lowered up to %.2f cm\n",
              plant->maxResidualCm, worstHeightCm, plant->maxRootLoweringCm);
  std::printf(
      "[ figure ]   away from spans and fades: joints moved %.3f cm on average (%d frames); with the first "
      "half's contacts only %.3f cm (%d frames)\n",
      untouchedCm, untouchedFrames, halfCm, halfFrames);
  std::printf("[ figure ]   fastest knee %.1f deg/s (input %.1f)\n", kneeOut, kneeIn);
}

TEST(FootPlant, PinsTheFeetOfACmuWalk) {
  MM_REQUIRE_DATA();
  checkPlant("cmu/asf/35.asf", "cmu/amc/35_01.amc");
}

TEST(FootPlant, PinsTheFeetOfAnHdm05Reach) {
  MM_REQUIRE_DATA();
  checkPlant("hdm05/asf/HDM_bd.asf", "hdm05/amc/grabHighR/HDM_bd_grabHighR_001_120.amc");
}

TEST(FootPlant, PinsTheFeetOfACmuWalkAt120Hz) {
  MM_REQUIRE_DATA();
  checkPlant("cmu/asf/35.asf", "cmu/amc/35_01.amc", 120.0);
}

TEST(FootPlant, PinsTheFeetOfABvhWalk) {
  MM_REQUIRE_DATA();
  checkPlant("cmu/bvh/16_15.bvh", "");
}

// The asf-like skeleton standing still in its rest pose for `frames` frames.
Motion standing(const Skeleton& s, int frames) {
  Motion m;
  m.fps = 30.0;
  m.values = RowMatrix::Zero(frames, s.dofCount());
  for (int f = 0; f < frames; ++f) m.values(f, 1) = 0.9;
  return m;
}

TEST(FootPlant, NoContactLeavesTheClipAndBadInputIsAnError) {
  const Skeleton s = test::asfLikeSkeleton();
  const Motion m = standing(s, 20);
  ContactMask none(4, std::vector<unsigned char>(20, 0));
  auto r = plantFeet(s, m, none);
  ASSERT_TRUE(r.ok()) << r.error().what();
  EXPECT_EQ(r->spans, 0);
  EXPECT_EQ(r->motion.values, m.values);
  ContactMask shortMask(4, std::vector<unsigned char>(19, 1));
  EXPECT_FALSE(plantFeet(s, m, shortMask).ok());
  EXPECT_FALSE(plantFeet(s, m, ContactMask(3, std::vector<unsigned char>(20, 1))).ok());
  EXPECT_FALSE(plantFeet(s, m, none, {0.0, 0.0}).ok());
  FootPlantOptions o;
  o.fadeSeconds = -1.0;
  EXPECT_FALSE(plantFeet(s, m, none, {}, o).ok());
  o = {};
  o.maxExtension = 1.5;
  EXPECT_FALSE(plantFeet(s, m, none, {}, o).ok());
  const Skeleton noFeet = test::stickSkeleton();
  auto e = plantFeet(noFeet, test::stillClip(3, 1), ContactMask{});
  ASSERT_FALSE(e.ok());
  EXPECT_NE(e.error().message.find("no foot joints"), std::string::npos) << e.error().what();
}

}  // namespace
}  // namespace mm
