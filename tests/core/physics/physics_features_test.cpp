#include "core/physics/physics_features.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <numbers>

#include "core/motion/kinematics.h"
#include "support/asf_like_skeleton.h"
#include "support/tolerances.h"

namespace mm {
namespace {

constexpr double kFps = 120.0;

// Every channel a different sinusoid; root walks and turns.
Motion wobblyMotion(const Skeleton& s, int frames) {
  Motion m;
  m.fps = kFps;
  m.values = RowMatrix::Zero(frames, s.dofCount());
  for (int f = 0; f < frames; ++f) {
    const double t = f / kFps;
    for (int c = 0; c < s.dofCount(); ++c) m.values(f, c) = 0.3 * std::sin((1.0 + 0.37 * c) * t + 0.5 * c);
    m.values(f, 0) = 0.8 * t;
    m.values(f, 1) = 1.0 + 0.05 * std::sin(5 * t);
    m.values(f, 2) = 0.3 * t * t;
    m.values(f, 4) = 0.9 * t;  // root ry: turning
  }
  return m;
}

// The same clip turned by `theta` about Y and moved by `d` on the floor.
void turnAndMove(Skeleton& s, Motion& m, double theta, const Eigen::Vector3d& d) {
  const Eigen::Matrix3d r = axisRotation(1, theta);
  s.joints[0].rest = r * s.joints[0].rest;
  for (int f = 0; f < m.frameCount(); ++f) {
    const Eigen::Vector3d p(m.values(f, 0), m.values(f, 1), m.values(f, 2));
    const Eigen::Vector3d q = r * p + d;
    m.values(f, 0) = q.x();
    m.values(f, 1) = q.y();
    m.values(f, 2) = q.z();
  }
}

double maxAbs(const Eigen::MatrixXd& m) { return m.cwiseAbs().maxCoeff(); }

TEST(PhysicsFeatures, ThrownBodyAcceleratesExactlyAtG) {
  const Skeleton s = test::asfLikeSkeleton();
  Motion m;
  m.fps = kFps;
  const int n = 60;
  m.values = RowMatrix::Zero(n, s.dofCount());
  for (int f = 0; f < n; ++f) {
    const double t = f / kFps;
    m.values(f, 0) = 0.2 + 1.5 * t;
    m.values(f, 1) = 1.0 + 2.0 * t - 0.5 * 9.81 * t * t;
    m.values(f, 2) = -0.4 * t;
    for (int c = 3; c < s.dofCount(); ++c) m.values(f, c) = 0.1 * std::sin(0.7 * c);  // fixed pose, not the rest
  }
  const Result<PhysicsFeatures> p = computePhysicsFeatures(s, m);
  ASSERT_TRUE(p) << p.error().what();
  for (int f = 0; f < n; ++f) {
    EXPECT_NEAR(p->comAcceleration(f, 0), 0.0, test::kFilterExact) << f;
    EXPECT_NEAR(p->comAcceleration(f, 1), -9.81, test::kFilterExact) << f;
    EXPECT_NEAR(p->comAcceleration(f, 2), 0.0, test::kFilterExact) << f;
  }
  ASSERT_EQ(p->flight.size(), 1u);
  EXPECT_EQ(p->flight[0].first, 0);
  EXPECT_EQ(p->flight[0].last, n - 1);
  // No rotation: no angular momentum.
  EXPECT_LT(maxAbs(p->angularMomentum), 1e-9);
}

TEST(PhysicsFeatures, LocalFeaturesIgnoreStartPositionAndHeading) {
  Skeleton s = test::asfLikeSkeleton();
  Motion m = wobblyMotion(s, 150);
  const Result<PhysicsFeatures> a = computePhysicsFeatures(s, m);
  ASSERT_TRUE(a);
  turnAndMove(s, m, 2.1, {3.0, 0.0, -7.5});
  const Result<PhysicsFeatures> b = computePhysicsFeatures(s, m);
  ASSERT_TRUE(b);
  EXPECT_GT(maxAbs(a->localComAcceleration), 0.5);
  EXPECT_GT(maxAbs(a->localAngularMomentum), 0.5);
  EXPECT_LT(maxAbs(a->localComAcceleration - b->localComAcceleration), test::kPhysicsInvariance);
  EXPECT_LT(maxAbs(a->localComVelocity - b->localComVelocity), test::kPhysicsInvariance);
  EXPECT_LT(maxAbs(a->localAngularMomentum - b->localAngularMomentum), test::kPhysicsInvariance);
  EXPECT_LT(maxAbs(a->segmentAngularMomentum - b->segmentAngularMomentum), test::kPhysicsInvariance);
  // World features do change.
  EXPECT_GT(maxAbs(a->comAcceleration - b->comAcceleration), 0.1);
  EXPECT_EQ(a->flight.size(), b->flight.size());
}

TEST(PhysicsFeatures, SpinningBodyHasLEqualToInertiaTimesRate) {
  const Skeleton s = test::asfLikeSkeleton();
  const Result<BodyModel> body = buildBodyModel(s);
  ASSERT_TRUE(body);
  const double w = 3.0;  // rad/s about +Y
  Motion m;
  m.fps = kFps;
  m.values = RowMatrix::Zero(120, s.dofCount());
  for (int f = 0; f < 120; ++f) {
    m.values(f, 1) = 1.0;
    m.values(f, 4) = w * f / kFps;
  }
  // Expected: the rest pose's inertia tensor about the body CoM (parallel axis theorem) times w.
  std::vector<double> zeros(static_cast<size_t>(s.dofCount()), 0.0);
  const Pose rest = computePose(s, zeros.data());
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int k = 0; k < body->segmentCount(); ++k)
    c += body->segments[static_cast<size_t>(k)].mass * body->segmentCenter(k, rest);
  c /= body->totalMass;
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();
  for (int k = 0; k < body->segmentCount(); ++k) {
    const BodySegment& seg = body->segments[static_cast<size_t>(k)];
    const Eigen::Matrix3d a = body->segmentAxes(k, rest);
    const Eigen::Vector3d r = body->segmentCenter(k, rest) - c;
    inertia += a * seg.inertia.asDiagonal() * a.transpose() +
               seg.mass * (r.squaredNorm() * Eigen::Matrix3d::Identity() - r * r.transpose());
  }
  const Eigen::Vector3d expected = inertia * Eigen::Vector3d(0, w, 0);
  const Result<PhysicsFeatures> p = computePhysicsFeatures(*body, s, m);
  ASSERT_TRUE(p);
  // Whole-body inertia about the vertical axis of a standing 75 kg man: 1 to 2 kg m^2 (arms out here).
  EXPECT_GT(expected.y(), 1.0 * w);
  std::cout << "spin about Y at " << w << " rad/s: expected L " << expected.transpose() << ", frame 60 "
            << p->localAngularMomentum.row(60) << "\n";
  for (int f = 0; f < 120; f += 7) {
    const Eigen::Vector3d l = p->localAngularMomentum.row(f).transpose();
    EXPECT_LT((l - expected).norm(), test::kSpinRelative * expected.norm())
        << f << ": " << l.transpose() << " vs " << expected.transpose();
  }
}

TEST(PhysicsFeatures, DtwFeatureFunctionsMatchTheJob) {
  const Skeleton s = test::asfLikeSkeleton();
  const Motion m = wobblyMotion(s, 40);
  const Result<PhysicsFeatures> p = computePhysicsFeatures(s, m);
  const Result<Eigen::MatrixXd> acc = comAccelerationFeature(s, m);
  const Result<Eigen::MatrixXd> l = angularMomentumFeature(s, m);
  ASSERT_TRUE(p && acc && l);
  EXPECT_EQ(acc->rows(), 40);
  EXPECT_EQ(acc->cols(), 3);
  EXPECT_EQ(*acc, p->localComAcceleration);
  EXPECT_EQ(*l, p->localAngularMomentum);
}

TEST(PhysicsFeatures, BadInputsAreErrors) {
  const Skeleton s = test::asfLikeSkeleton();
  Motion m;
  m.values = RowMatrix::Zero(10, s.dofCount() - 1);
  Result<PhysicsFeatures> p = computePhysicsFeatures(s, m);
  ASSERT_FALSE(p);
  EXPECT_NE(p.error().message.find("values a frame"), std::string::npos);
  m.values = RowMatrix::Zero(10, s.dofCount());
  m.fps = 0.0;
  EXPECT_FALSE(computePhysicsFeatures(s, m));
  m.fps = 120.0;
  PhysicsOptions o;
  o.body.massKg = -1;
  EXPECT_FALSE(computePhysicsFeatures(s, m, o));
  // An empty clip gives empty features.
  m.values = RowMatrix::Zero(0, s.dofCount());
  p = computePhysicsFeatures(s, m);
  ASSERT_TRUE(p);
  EXPECT_EQ(p->com.rows(), 0);
}

}  // namespace
}  // namespace mm
