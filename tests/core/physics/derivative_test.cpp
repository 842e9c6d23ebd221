#include "core/physics/derivative.h"

#include <gtest/gtest.h>

#include <cmath>
#include <iostream>
#include <random>

#include "support/tolerances.h"

namespace mm {
namespace {

// x(t) = 1 - 2 t + 3 t^2 - 0.5 t^3 sampled at fps.
Eigen::MatrixXd cubic(int n, double fps) {
  Eigen::MatrixXd x(n, 1);
  for (int i = 0; i < n; ++i) {
    const double t = i / fps;
    x(i, 0) = 1 - 2 * t + 3 * t * t - 0.5 * t * t * t;
  }
  return x;
}

TEST(SavitzkyGolay, WindowScalesWithFrameRate) {
  EXPECT_EQ(savitzkyGolayWindow(120.0, {}), 13);
  EXPECT_EQ(savitzkyGolayWindow(240.0, {}), 25);
  EXPECT_EQ(savitzkyGolayWindow(30.0, {}), 5);  // at least order + 2, odd
}

TEST(SavitzkyGolay, CubicIsExactEverywhereIncludingTheEnds) {
  const double fps = 120.0;
  const Eigen::MatrixXd x = cubic(50, fps);
  const Eigen::MatrixXd s = savitzkyGolay(x, fps, 0);
  const Eigen::MatrixXd v = savitzkyGolay(x, fps, 1);
  const Eigen::MatrixXd a = savitzkyGolay(x, fps, 2);
  for (int i = 0; i < 50; ++i) {
    const double t = i / fps;
    EXPECT_NEAR(s(i, 0), x(i, 0), test::kFilterExact);
    EXPECT_NEAR(v(i, 0), -2 + 6 * t - 1.5 * t * t, test::kFilterExact) << i;
    EXPECT_NEAR(a(i, 0), 6 - 3 * t, test::kFilterExact) << i;
  }
}

TEST(SavitzkyGolay, ParabolaGivesItsConstantSecondDerivative) {
  const double fps = 120.0;
  Eigen::MatrixXd x(40, 3);
  for (int i = 0; i < 40; ++i) {
    const double t = i / fps;
    x.row(i) << 0.3 + 1.2 * t, 1.0 + 2.5 * t - 0.5 * 9.81 * t * t, -0.7 * t;
  }
  const Eigen::MatrixXd a = savitzkyGolay(x, fps, 2);
  for (int i = 0; i < 40; ++i) {
    EXPECT_NEAR(a(i, 0), 0.0, test::kFilterExact);
    EXPECT_NEAR(a(i, 1), -9.81, test::kFilterExact);
    EXPECT_NEAR(a(i, 2), 0.0, test::kFilterExact);
  }
  // The plain second difference is exact on a parabola too (interior).
  const Eigen::MatrixXd d = secondDifference(x, fps);
  EXPECT_NEAR(d(20, 1), -9.81, 1e-6);
}

TEST(SavitzkyGolay, ReducesWhiteNoiseFarBelowTheSecondDifference) {
  const double fps = 120.0;
  std::mt19937 rng(7);
  std::normal_distribution<double> noise(0.0, 1e-3);  // 1 mm
  Eigen::MatrixXd x(2000, 1);
  for (int i = 0; i < 2000; ++i) x(i, 0) = noise(rng);
  const Eigen::MatrixXd a = savitzkyGolay(x, fps, 2);
  const Eigen::MatrixXd d = secondDifference(x, fps);
  auto rms = [](const Eigen::MatrixXd& m) { return std::sqrt(m.middleRows(20, 1960).squaredNorm() / 1960.0); };
  // Theory: second difference sqrt(6) * 1e-3 * 120^2 = 35 m/s^2; the 13-frame cubic filter ~ 0.6 m/s^2.
  std::cout << "white noise 1 mm at 120 Hz: rms second difference " << rms(d) << " m/s^2, Savitzky-Golay " << rms(a)
            << " m/s^2\n";
  EXPECT_NEAR(rms(d), std::sqrt(6.0) * 1e-3 * fps * fps, 2.0);
  EXPECT_LT(rms(a), rms(d) / 30.0);
}

TEST(SavitzkyGolay, ShortSignalsDoNotCrash) {
  Eigen::MatrixXd one(1, 2);
  one << 1, 2;
  EXPECT_EQ(savitzkyGolay(one, 120.0, 0), one);
  EXPECT_EQ(savitzkyGolay(one, 120.0, 2).norm(), 0.0);
  const Eigen::MatrixXd three = cubic(3, 120.0);
  const Eigen::MatrixXd a = savitzkyGolay(three, 120.0, 2);  // degree 2 through 3 points: exact for the parabola part
  EXPECT_TRUE(a.allFinite());
  EXPECT_EQ(secondDifference(one, 120.0).norm(), 0.0);
  EXPECT_EQ(savitzkyGolay(Eigen::MatrixXd(0, 3), 120.0, 1).rows(), 0);
}

}  // namespace
}  // namespace mm
