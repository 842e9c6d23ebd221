// cmu/amc/16_15.amc (with cmu/asf/16.asf) and cmu/bvh/16_15.bvh describe the same trial. The BVH was converted
// from the AMC with MotionBuilder 7.5 (IMUSim's tests/io/README); it is in centimetres, keeps the ASF joint names,
// drops the dof-less hip joints (their vectors become the femur OFFSETs), puts each joint in its ASF bone frame C,
// and has the same 471 frames at 120 Hz, no T-pose frame. Comparing joint positions frame by frame checks both our
// readers and the ASF forward-kinematics convention (local rotation = C * M * C^-1, dof order first-innermost):
// a wrong Euler order or a transposed C gives errors of many centimetres on every frame, not what is measured.
//
// What is measured (ctest prints the table): the root agrees to 0.0024 cm at worst (the BVH prints 3 decimals of a
// cm); over all 29 shared joints and 471 frames the mean is 0.124 cm and the 99th percentile 0.86 cm; a shift of
// one frame either way raises the mean to 1.0 cm, so the frames are aligned. The larger errors sit in a few frames:
// in AMC frames 1-2 lhumerus is "0 0 0" (a capture dropout) and jumps to (-38.6, 25.4, 76.2) degrees in frame 3,
// while the BVH moves smoothly over frames 2-7 (its lhumerus Z angle is 64.1, 36.8, 12.4 in frames 2-4), so
// MotionBuilder filtered or re-fitted the rotation curves; that puts the left hand up to 42 cm off in frame 3.
// Near the clip's end (frames 455-460) the same curve fitting leaves the feet and right hand 1.3-2.0 cm off.
// Per-joint medians are at most 0.21 cm (the toes, at the ends of the longest chains).
// So the tolerances (tests/support/tolerances.h) are the honest ones: mean 0.3 cm, 99th percentile 1.5 cm,
// per-joint median 0.3 cm, root 0.01 cm; the "about 1 cm" holds for 99 % of the joint-frames, not for the
// frames MotionBuilder smoothed. Reading the BVH's position channels as added to the root OFFSET would put everything
// 180.6 cm off (last test).
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>

#include "core/io/bvh.h"
#include "core/io/clip_io.h"
#include "core/motion/kinematics.h"
#include "support/test_data.h"
#include "support/tolerances.h"

namespace mm {
namespace {

struct JointError {
  std::string name;
  double meanCm = 0, medianCm = 0, maxCm = 0;
  int worstFrame = 0;  // 1-based
};

std::vector<double> distancesCm(const Eigen::MatrixXd& a, int ja, const Eigen::MatrixXd& b, int jb, int shift) {
  std::vector<double> d;
  for (int f = 0; f < a.rows(); ++f) {
    const int g = f + shift;
    if (g < 0 || g >= b.rows()) continue;
    d.push_back((a.block<1, 3>(f, 3 * ja) - b.block<1, 3>(g, 3 * jb)).norm() * 100.0);
  }
  return d;
}

class CrossFormat16_15 : public ::testing::Test {
 protected:
  void SetUp() override {
    MM_REQUIRE_DATA();
    const auto root = test::dataRoot() / "cmu";
    auto a = loadAsfAmc(root / "asf/16.asf", root / "amc/16_15.amc");
    ASSERT_TRUE(a) << a.error().what();
    auto b = loadBvh(root / "bvh/16_15.bvh");
    ASSERT_TRUE(b) << b.error().what();
    amc = std::move(a).value();
    bvh = std::move(b).value();
    pa = jointOrigins(amc.skeleton, amc.motion);
    pb = jointOrigins(bvh.skeleton, bvh.motion);
  }
  Clip amc, bvh;
  Eigen::MatrixXd pa, pb;
};

TEST_F(CrossFormat16_15, SameFramesNoTPoseAndAlignedInTime) {
  ASSERT_EQ(amc.motion.frameCount(), 471);
  ASSERT_EQ(bvh.motion.frameCount(), 471);
  // Frame f of the BVH is frame f of the AMC: a shift of one frame either way is clearly worse.
  auto meanAt = [&](int shift) {
    double sum = 0;
    int n = 0;
    for (int jb = 0; jb < bvh.skeleton.jointCount(); ++jb) {
      const int ja = amc.skeleton.findJoint(bvh.skeleton.joints[static_cast<size_t>(jb)].name);
      for (double d : distancesCm(pa, ja, pb, jb, shift)) sum += d, ++n;
    }
    return sum / n;
  };
  const double m0 = meanAt(0), mMinus = meanAt(-1), mPlus = meanAt(1);
  std::printf("[ figure ] 16_15 mean joint distance: shift 0 %.4f cm, -1 frame %.4f cm, +1 frame %.4f cm\n", m0, mMinus,
              mPlus);
  EXPECT_LT(m0 * 3, mMinus);
  EXPECT_LT(m0 * 3, mPlus);
}

TEST_F(CrossFormat16_15, JointPositionsAgree) {
  std::vector<JointError> table;
  std::vector<double> all;
  for (int jb = 0; jb < bvh.skeleton.jointCount(); ++jb) {
    const std::string& name = bvh.skeleton.joints[static_cast<size_t>(jb)].name;
    const int ja = amc.skeleton.findJoint(name);
    ASSERT_GE(ja, 0) << name << " is not in 16.asf";
    std::vector<double> d = distancesCm(pa, ja, pb, jb, 0);
    JointError e;
    e.name = name;
    for (double x : d) e.meanCm += x / static_cast<double>(d.size());
    const auto worst = std::max_element(d.begin(), d.end());
    e.maxCm = *worst;
    e.worstFrame = static_cast<int>(worst - d.begin()) + 1;
    all.insert(all.end(), d.begin(), d.end());
    std::nth_element(d.begin(), d.begin() + static_cast<long>(d.size() / 2), d.end());
    e.medianCm = d[d.size() / 2];
    table.push_back(e);
  }
  double mean = 0;
  for (double x : all) mean += x / static_cast<double>(all.size());
  std::sort(all.begin(), all.end());
  const double p99 = all[static_cast<size_t>(0.99 * static_cast<double>(all.size()))];
  std::printf("[ figure ] 16_15 AMC vs BVH joint origins (cm):\n%-10s %8s %8s %8s %6s\n", "joint", "mean", "median",
              "max", "frame");
  for (const JointError& e : table)
    std::printf("%-10s %8.4f %8.4f %8.4f %6d\n", e.name.c_str(), e.meanCm, e.medianCm, e.maxCm, e.worstFrame);
  std::printf("[ figure ] all %zu joint-frames: mean %.4f cm, 99th percentile %.4f cm, max %.4f cm\n", all.size(), mean,
              p99, all.back());

  EXPECT_LT(table[0].maxCm, test::kCrossFormatRootCm) << "root";
  EXPECT_LT(mean, test::kCrossFormatMeanCm);
  EXPECT_LT(p99, test::kCrossFormatP99Cm);
  for (const JointError& e : table) EXPECT_LT(e.medianCm, test::kCrossFormatMedianCm) << e.name;
}

TEST_F(CrossFormat16_15, OffsetsAreTheAsfBoneVectorsInCentimetres) {
  // Each BVH OFFSET (read as cm) is as long as the ASF distance between the same two joints: the ASF bone length
  // (length unit 0.45 -> 0.056444 m), e.g. lradius 29.0864 cm = lhumerus 5.1531 * 5.6444.
  std::vector<double> zeros(static_cast<size_t>(amc.skeleton.dofCount()), 0.0);
  const Pose rest = computePose(amc.skeleton, zeros.data());
  double worst = 0;
  for (int jb = 1; jb < bvh.skeleton.jointCount(); ++jb) {
    const Joint& j = bvh.skeleton.joints[static_cast<size_t>(jb)];
    const int ja = amc.skeleton.findJoint(j.name);
    const int pa2 = amc.skeleton.findJoint(bvh.skeleton.joints[static_cast<size_t>(j.parent)].name);
    ASSERT_GE(ja, 0);
    ASSERT_GE(pa2, 0);
    const double asfCm = (rest.origin[static_cast<size_t>(ja)] - rest.origin[static_cast<size_t>(pa2)]).norm() * 100;
    worst = std::max(worst, std::abs(j.offset.norm() * 100 - asfCm));
  }
  std::printf("[ figure ] 16_15 BVH OFFSET lengths vs ASF bone lengths: max difference %.2g cm\n", worst);
  EXPECT_LT(worst, 1e-3);  // the BVH prints 6 significant digits
}

TEST_F(CrossFormat16_15, AddingTheRootOffsetWouldMisplaceEverythingBy1_8m) {
  // The BVH's root OFFSET equals frame 1's position channels: they are absolute, not added to the OFFSET.
  BvhReadOptions add;
  add.positions = BvhPositions::kAddToOffset;
  auto b = loadBvh(test::dataRoot() / "cmu/bvh/16_15.bvh", add);
  ASSERT_TRUE(b);
  const Eigen::MatrixXd o = jointOrigins(b->skeleton, b->motion);
  const double d = (o.block<1, 3>(0, 0) - pa.block<1, 3>(0, 0)).norm();
  EXPECT_NEAR(d, 1.8063, 1e-3);
}

}  // namespace
}  // namespace mm
