#include "core/motion/rotations.h"

#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>

#include "core/motion/kinematics.h"
#include "support/tolerances.h"

namespace mm {
namespace {

constexpr double kDeg = std::numbers::pi / 180.0;

// One joint with the given rotation channels (and a leading translation channel, so columns are not 0..n).
Skeleton oneJoint(std::vector<Channel> rotations, EulerConvention convention) {
  Skeleton s;
  s.convention = convention;
  Joint j;
  j.name = "j";
  j.channels = {Channel::kTx};
  j.channels.insert(j.channels.end(), rotations.begin(), rotations.end());
  s.joints = {j};
  s.assignDofIndices();
  return s;
}

Channel rot(int axis) { return axis == 0 ? Channel::kRx : axis == 1 ? Channel::kRy : Channel::kRz; }

// Every ordered choice of 1..3 axes without equal neighbours (includes proper Euler orders like x y x).
std::vector<std::vector<Channel>> allOrders() {
  std::vector<std::vector<Channel>> out;
  for (int a = 0; a < 3; ++a) {
    out.push_back({rot(a)});
    for (int b = 0; b < 3; ++b) {
      if (b == a) continue;
      out.push_back({rot(a), rot(b)});
      for (int c = 0; c < 3; ++c)
        if (c != b) out.push_back({rot(a), rot(b), rot(c)});
    }
  }
  return out;
}

double matrixError(const Eigen::Matrix3d& a, const Eigen::Matrix3d& b) { return (a - b).cwiseAbs().maxCoeff(); }

TEST(Rotations, QuaternionMatchesChannelRotationForEveryOrder) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  for (EulerConvention conv : {EulerConvention::kFirstInnermost, EulerConvention::kFirstOutermost})
    for (const auto& order : allOrders()) {
      const Skeleton s = oneJoint(order, conv);
      const RotationLayout l = rotationLayout(s, 0).value();
      for (int n = 0; n < 50; ++n) {
        std::vector<double> f(static_cast<size_t>(s.dofCount()));
        for (double& v : f) v = angle(rng);
        const Eigen::Matrix3d m = channelRotation(s, 0, f.data());
        EXPECT_LT(matrixError(eulerToQuaternion(l, f.data()).toRotationMatrix(), m), 1e-14);
      }
    }
}

TEST(Rotations, EulerRoundTripGivesTheSameRotationForEveryOrder) {
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> angle(-7.0, 7.0);
  for (EulerConvention conv : {EulerConvention::kFirstInnermost, EulerConvention::kFirstOutermost})
    for (const auto& order : allOrders()) {
      const Skeleton s = oneJoint(order, conv);
      const RotationLayout l = rotationLayout(s, 0).value();
      for (int n = 0; n < 200; ++n) {
        std::vector<double> f(static_cast<size_t>(s.dofCount()));
        for (double& v : f) v = angle(rng);
        const Eigen::Quaterniond q = eulerToQuaternion(l, f.data());
        std::vector<double> g(f.size(), 0.0);
        quaternionToEuler(l, q, nullptr, g.data());
        EXPECT_LT(matrixError(channelRotation(s, 0, g.data()), channelRotation(s, 0, f.data())), 1e-13)
            << "order size " << order.size();
        for (int k = 0; k < l.count; ++k) {
          EXPECT_LE(std::abs(g[static_cast<size_t>(l.column[static_cast<size_t>(k)])]), std::numbers::pi + 1e-15);
        }
        // With the original as previous frame, the original angles themselves come back.
        quaternionToEuler(l, q, f.data(), g.data());
        for (int k = 0; k < l.count; ++k) {
          const size_t c = static_cast<size_t>(l.column[static_cast<size_t>(k)]);
          EXPECT_NEAR(g[c], f[c], 1e-9);
        }
      }
    }
}

TEST(Rotations, GimbalNearPosesRoundTrip) {
  for (EulerConvention conv : {EulerConvention::kFirstInnermost, EulerConvention::kFirstOutermost}) {
    const Skeleton s = oneJoint({Channel::kRx, Channel::kRy, Channel::kRz}, conv);
    const RotationLayout l = rotationLayout(s, 0).value();
    const int middle = l.column[1];
    for (double base : {90.0, -90.0})
      for (double eps : {0.0, 1e-6, -1e-6, 1e-10, -1e-10})
        for (double outer : {-170.0, -30.0, 0.0, 45.0, 179.0}) {
          std::vector<double> f(static_cast<size_t>(s.dofCount()), 0.0);
          f[static_cast<size_t>(l.column[0])] = outer * kDeg;
          f[static_cast<size_t>(middle)] = base * kDeg + eps;
          f[static_cast<size_t>(l.column[2])] = 20 * kDeg;
          const Eigen::Quaterniond q = eulerToQuaternion(l, f.data());
          std::vector<double> g(f.size(), 0.0);
          quaternionToEuler(l, q, nullptr, g.data());
          EXPECT_LT(matrixError(channelRotation(s, 0, g.data()), channelRotation(s, 0, f.data())), 1e-12);
          std::vector<double> h(f.size(), 0.0);
          quaternionToEuler(l, q, f.data(), h.data());
          EXPECT_LT(matrixError(channelRotation(s, 0, h.data()), channelRotation(s, 0, f.data())), 1e-12);
          // Near (not at) the lock, the previous frame's angles are found again.
          if (eps != 0.0) {
            for (int k = 0; k < 3; ++k) {
              EXPECT_NEAR(h[static_cast<size_t>(l.column[static_cast<size_t>(k)])],
                          f[static_cast<size_t>(l.column[static_cast<size_t>(k)])], 1e-4);
            }
          }
        }
  }
}

TEST(Rotations, SteadyRotationThrough720DegreesHasNoJumps) {
  for (const auto& order : allOrders()) {
    const Skeleton s = oneJoint(order, EulerConvention::kFirstInnermost);
    const RotationLayout l = rotationLayout(s, 0).value();
    // Rotate about the first listed axis through 720 degrees in 1-degree steps, with the other angles fixed
    // and away from a lock.
    std::vector<double> previous;
    for (int step = 0; step <= 720; ++step) {
      std::vector<double> f(static_cast<size_t>(s.dofCount()), 0.0);
      for (size_t k = 1; k < f.size(); ++k) f[k] = 0.3 * static_cast<double>(k);
      f[1] = step * kDeg;
      std::vector<double> g(f.size(), 0.0);
      quaternionToEuler(l, eulerToQuaternion(l, f.data()), previous.empty() ? nullptr : previous.data(), g.data());
      EXPECT_LT(matrixError(channelRotation(s, 0, g.data()), channelRotation(s, 0, f.data())), 1e-12);
      if (!previous.empty()) {
        for (size_t k = 1; k < f.size(); ++k) EXPECT_LT(std::abs(g[k] - previous[k]), 1.01 * kDeg) << step;
      }
      previous = g;
    }
    EXPECT_NEAR(previous[1], 720 * kDeg, 1e-9);  // unwrapped: the angle really went twice around
  }
}

TEST(Rotations, TwoDofProjectionIsTheClosestRotation) {
  const Skeleton s = oneJoint({Channel::kRx, Channel::kRz}, EulerConvention::kFirstInnermost);
  const RotationLayout l = rotationLayout(s, 0).value();
  std::mt19937 rng(3);
  std::uniform_real_distribution<double> angle(-3.0, 3.0);
  for (int n = 0; n < 100; ++n) {
    const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitX()) *
                                                    Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitY()) *
                                                    Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitZ()));
    std::vector<double> g(3, 0.0);
    quaternionToEuler(l, q, nullptr, g.data());
    const double best = rotationAngle(q, eulerToQuaternion(l, g.data()));
    // No point of a coarse grid over the two dofs is closer.
    for (int a = -18; a < 18; ++a)
      for (int b = -18; b < 18; ++b) {
        std::vector<double> h = {0.0, a * 10 * kDeg, b * 10 * kDeg};
        EXPECT_LE(best, rotationAngle(q, eulerToQuaternion(l, h.data())) + 1e-12);
      }
  }
}

TEST(Rotations, RepeatedNeighbouringAxesAreRefused) {
  const Skeleton s = oneJoint({Channel::kRx, Channel::kRx}, EulerConvention::kFirstInnermost);
  const Result<RotationLayout> l = rotationLayout(s, 0);
  ASSERT_FALSE(l.ok());
  EXPECT_NE(l.error().message.find("same axis"), std::string::npos);
}

TEST(Rotations, SinCosMatchesTheLibrary) {
  std::mt19937 rng(1);
  for (double range : {1.0, 10.0, 1000.0, 9e5}) {
    std::uniform_real_distribution<double> x(-range, range);
    for (int n = 0; n < 20000; ++n) {
      const double v = x(rng);
      double s, c;
      sinCos(v, s, c);
      ASSERT_NEAR(s, std::sin(v), 4e-16 + 1e-16 * range * 1e-3) << v;
      ASSERT_NEAR(c, std::cos(v), 4e-16 + 1e-16 * range * 1e-3) << v;
    }
  }
  double s, c;
  sinCos(0.0, s, c);
  EXPECT_EQ(s, 0.0);
  EXPECT_EQ(c, 1.0);
  sinCos(std::numeric_limits<double>::quiet_NaN(), s, c);
  EXPECT_TRUE(std::isnan(s) && std::isnan(c));
}

// unwrapNear rounds without the library: the same bits as x + 2 pi round((reference - x) / 2 pi), exact halves,
// signed zeros and huge values included.
TEST(Rotations, UnwrapNearEqualsTheLibraryRound) {
  constexpr double kTwoPi = 2.0 * std::numbers::pi, kInv = 1.0 / kTwoPi;
  const auto expected = [&](double x, double ref) { return x + kTwoPi * std::round((ref - x) * kInv); };
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> u(-40.0, 40.0);
  for (int i = 0; i < 200000; ++i) {
    const double x = u(rng), ref = i % 4 == 0 ? x + kTwoPi * (0.5 * static_cast<double>(i % 7) - 1.5) : u(rng);
    const double got = unwrapNear(x, ref), want = expected(x, ref);
    ASSERT_EQ(std::bit_cast<std::uint64_t>(got), std::bit_cast<std::uint64_t>(want)) << x << " " << ref;
  }
  for (double x : {0.0, -0.0, 1e-300, -1e-300, 3e15, -3e15, 1e300})
    for (double ref : {0.0, -0.0, kTwoPi * 0.5, -kTwoPi * 2.5, 7e15, -1e300})
      EXPECT_EQ(std::bit_cast<std::uint64_t>(unwrapNear(x, ref)), std::bit_cast<std::uint64_t>(expected(x, ref)))
          << x << " " << ref;
}

TEST(Rotations, LogExpSlerp) {
  const Eigen::Vector3d v(0.3, -0.2, 0.5);
  EXPECT_LT((logMap(expMap(v)) - v).norm(), test::kExact);
  const Eigen::Quaterniond a(Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitY()));
  const Eigen::Quaterniond b(Eigen::AngleAxisd(1.0, Eigen::Vector3d::UnitY()));
  EXPECT_NEAR(
      rotationAngle(slerpShortest(a, b, 0.25), Eigen::Quaterniond(Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitY()))),
      0.0, 1e-12);
  // The shorter arc is taken even when b is given on the other hemisphere.
  EXPECT_NEAR(rotationAngle(slerpShortest(a, Eigen::Quaterniond(-b.coeffs()), 0.5),
                            Eigen::Quaterniond(Eigen::AngleAxisd(0.6, Eigen::Vector3d::UnitY()))),
              0.0, 1e-12);
  EXPECT_EQ(slerpShortest(a, b, 0.0).coeffs(), a.coeffs());
}

}  // namespace
}  // namespace mm
