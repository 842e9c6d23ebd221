#include "core/physics/anthropometry.h"

#include <gtest/gtest.h>

#include "support/asf_like_skeleton.h"
#include "support/tolerances.h"

namespace mm {
namespace {

TEST(Anthropometry, MassesSumToTheBodyMass) {
  const Skeleton s = test::asfLikeSkeleton();
  for (double kg : {75.0, 62.5}) {
    for (Sex sex : {Sex::kMale, Sex::kFemale}) {
      Result<BodyModel> b = buildBodyModel(s, {kg, sex});
      ASSERT_TRUE(b) << b.error().what();
      ASSERT_EQ(b->segmentCount(), 16);
      double sum = 0.0;
      for (const BodySegment& seg : b->segments) sum += seg.mass;
      EXPECT_NEAR(sum, kg, test::kExact * kg);
      EXPECT_NEAR(b->totalMass, kg, test::kExact * kg);
    }
  }
}

TEST(Anthropometry, MaleTableValues) {
  const Result<BodyModel> b = buildBodyModel(test::asfLikeSkeleton(), {100.0, Sex::kMale});
  ASSERT_TRUE(b);
  // The male column sums to 100 %, so masses are the table's percentages of 100 kg.
  EXPECT_NEAR(b->segments[0].mass, 6.94, 1e-9);    // head
  EXPECT_NEAR(b->segments[10].mass, 14.16, 1e-9);  // left thigh
  EXPECT_EQ(b->segments[10].name, "left_thigh");
  EXPECT_NEAR(b->segments[10].comFraction, 0.4095, 1e-12);
}

TEST(Anthropometry, AxesAreOrthonormalAndMomentsPositive) {
  const Skeleton s = test::asfLikeSkeleton();
  const Result<BodyModel> b = buildBodyModel(s);
  ASSERT_TRUE(b);
  std::vector<double> zeros(static_cast<size_t>(s.dofCount()), 0.0);
  const Pose rest = computePose(s, zeros.data());
  for (int k = 0; k < b->segmentCount(); ++k) {
    const BodySegment& seg = b->segments[static_cast<size_t>(k)];
    EXPECT_NEAR((seg.axes.transpose() * seg.axes - Eigen::Matrix3d::Identity()).norm(), 0.0, 1e-12) << seg.name;
    EXPECT_GT(seg.inertia.minCoeff(), 0.0) << seg.name;
    // The longitudinal axis points from origin to end in the rest pose.
    const Eigen::Vector3d line = (seg.end.at(rest) - seg.origin.at(rest)).normalized();
    EXPECT_NEAR((b->segmentAxes(k, rest).col(2) - line).norm(), 0.0, 1e-12) << seg.name;
  }
}

TEST(Anthropometry, RestCentreOfMassSitsInThePelvis) {
  const Skeleton s = test::asfLikeSkeleton();
  const Result<BodyModel> b = buildBodyModel(s);
  ASSERT_TRUE(b);
  std::vector<double> zeros(static_cast<size_t>(s.dofCount()), 0.0);
  const Pose rest = computePose(s, zeros.data());
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int k = 0; k < b->segmentCount(); ++k) c += b->segments[static_cast<size_t>(k)].mass * b->segmentCenter(k, rest);
  c /= b->totalMass;
  // Root (pelvis) at the origin: the body CoM is within 10 cm of it, on the symmetry plane.
  EXPECT_LT(c.norm(), 0.10) << c.transpose();
  EXPECT_NEAR(c.x(), 0.0, 0.01);
}

TEST(Anthropometry, UnknownSkeletonNamesWhatIsMissing) {
  Skeleton s;
  s.name = "bvh";
  Joint hips;
  hips.name = "Hips";
  s.joints = {hips};
  const Result<BodyModel> b = buildBodyModel(s);
  ASSERT_FALSE(b);
  EXPECT_NE(b.error().message.find("lfemur"), std::string::npos) << b.error().message;
  EXPECT_NE(b.error().message.find("head"), std::string::npos);
  EXPECT_NE(b.error().message.find("bvh"), std::string::npos);
}

TEST(Anthropometry, BadMassIsAnError) {
  EXPECT_FALSE(buildBodyModel(test::asfLikeSkeleton(), {0.0, Sex::kMale}));
  EXPECT_FALSE(buildBodyModel(test::asfLikeSkeleton(), {-3.0, Sex::kMale}));
}

}  // namespace
}  // namespace mm
