// Physics features on real clips: the HDM05 hops fly at g, quiet standing does not accelerate.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "core/io/clip_io.h"
#include "core/motion/kinematics.h"
#include "core/physics/derivative.h"
#include "core/physics/physics_features.h"
#include "support/test_data.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

// Frames where the lowest foot point (ankle, toe base, toe tip of both feet) is more than `clearance` above the
// lowest it gets in the first 10 frames (standing): an estimate of flight from the feet alone, independent of the
// CoM acceleration. The longest such run.
FrameInterval feetOffGround(const Clip& clip, double clearance) {
  const Skeleton& s = clip.skeleton;
  const int joints[] = {s.findJoint("lfoot"), s.findJoint("rfoot"), s.findJoint("ltoes"), s.findJoint("rtoes")};
  const Eigen::MatrixXd origins = jointOrigins(s, clip.motion);
  const Eigen::MatrixXd tips = jointTips(s, clip.motion);
  const int n = clip.motion.frameCount();
  std::vector<double> low(static_cast<size_t>(n));
  for (int f = 0; f < n; ++f) {
    double y = 1e9;
    for (int j : joints) y = std::min({y, origins(f, 3 * j + 1), tips(f, 3 * j + 1)});
    low[static_cast<size_t>(f)] = y;
  }
  const double ground = *std::min_element(low.begin(), low.begin() + std::min(n, 10));
  FrameInterval best{0, -1}, cur{0, -1};
  for (int f = 0; f < n; ++f) {
    if (low[static_cast<size_t>(f)] > ground + clearance) {
      if (cur.last != f - 1 || cur.last < cur.first) cur = {f, f};
      else cur.last = f;
      if (cur.length() > best.length()) best = cur;
    } else {
      cur = {0, -1};
    }
  }
  return best;
}

TEST(PhysicsReal, EveryHdm05HopFliesAtG) {
  MM_REQUIRE_DATA();
  const fs::path dir = test::dataRoot() / "hdm05" / "amc" / "hopBothLegs1hops";
  std::vector<fs::path> clips;
  for (const auto& e : fs::directory_iterator(dir))
    if (e.path().extension() == ".amc") clips.push_back(e.path());
  std::sort(clips.begin(), clips.end());
  ASSERT_EQ(clips.size(), 36u);
  const PhysicsOptions options;
  const int trim = savitzkyGolayWindow(120.0, options.filter) / 2;  // frames the filter blurs at each edge
  std::printf(
      "clip | flight phases (AMC frames) | longest (frames) | mean a_y over it, trimmed %d frames a side | "
      "feet off the floor (3 cm) | mean a_y there, trimmed\n",
      trim);
  double worst = 0.0, sumMeans = 0.0, sgSquares = 0.0, rawSquares = 0.0;
  int noiseFrames = 0;
  int withinOne = 0;
  for (const fs::path& amc : clips) {
    Result<fs::path> asf = pairedAsf(amc);
    ASSERT_TRUE(asf) << asf.error().what();
    Result<Clip> clip = loadAsfAmc(*asf, amc, 120.0);
    ASSERT_TRUE(clip) << clip.error().what();
    Result<PhysicsFeatures> f = computePhysicsFeatures(clip->skeleton, clip->motion, options);
    ASSERT_TRUE(f) << f.error().what();
    const std::string name = amc.stem().string();
    // Each clip is one hop: its flight is the longest phase, at least 0.15 s, overlapping the frames where the feet
    // are off the floor. (A few clips have a second short phase: listed in the table.)
    ASSERT_FALSE(f->flight.empty()) << name;
    const FrameInterval& p =
        *std::max_element(f->flight.begin(), f->flight.end(), [](auto& a, auto& b) { return a.length() < b.length(); });
    EXPECT_GE(p.length(), 18) << name;
    const FrameInterval air = feetOffGround(*clip, 0.03);
    EXPECT_GT(std::min(p.last, air.last) - std::max(p.first, air.first), p.length() / 2) << name;
    int used = 0;
    const double meanY = meanOverPhases(f->comAcceleration, 1, {p}, trim, &used);
    ASSERT_GT(used, 0) << name;
    // Every hop within 1.5 m/s^2 of g, most within 1 (the HDM05 actor dg's short hops give -8.5 to -9.2: the CoM
    // height itself is flatter than a free fall there, see the report), all of them together within 0.5.
    EXPECT_NEAR(meanY, -9.81, 1.5) << name;
    withinOne += std::abs(meanY + 9.81) <= 1.0;
    sumMeans += meanY;
    worst = std::max(worst, std::abs(meanY + 9.81));
    // Noise: |a - g| over the trimmed flight, filtered vs the plain second difference of the same CoM.
    const Eigen::MatrixXd raw = secondDifference(f->com, 120.0);
    for (int k = p.first + trim; k <= p.last - trim; ++k) {
      sgSquares += (f->comAcceleration.row(k).transpose() - options.flight.gravity).squaredNorm();
      rawSquares += (raw.row(k).transpose() - options.flight.gravity).squaredNorm();
      ++noiseFrames;
    }
    int airUsed = 0;
    const double airY = meanOverPhases(f->comAcceleration, 1, {air}, trim, &airUsed);
    std::string phases;
    for (const FrameInterval& q : f->flight)
      phases += (phases.empty() ? "" : ", ") + std::to_string(q.first + 1) + "-" + std::to_string(q.last + 1);
    std::printf("%s | %s | %d | %.2f (%d frames) | %d-%d | %.2f (%d frames)\n", name.c_str(), phases.c_str(),
                p.length(), meanY, used, air.first + 1, air.last + 1, airY, airUsed);
  }
  std::printf("within 1 m/s^2 of g: %d of 36; mean over the 36 clips %.3f m/s^2\n", withinOne, sumMeans / 36.0);
  const double sgRms = std::sqrt(sgSquares / noiseFrames), rawRms = std::sqrt(rawSquares / noiseFrames);
  std::printf("rms |a - g| over %d flight frames: Savitzky-Golay %.3f m/s^2, plain second difference %.3f m/s^2\n",
              noiseFrames, sgRms, rawRms);
  EXPECT_LT(sgRms, 0.5 * rawRms);
  EXPECT_GE(withinOne, 30);
  EXPECT_NEAR(sumMeans / 36.0, -9.81, 0.5);
  std::printf("largest |mean a_y + 9.81| over the 36 hops: %.3f m/s^2\n", worst);
}

TEST(PhysicsReal, QuietStandingDoesNotAccelerate) {
  MM_REQUIRE_DATA();
  // CMU 49_18 (balance on one leg, outstretched arms): the first second is still standing.
  const fs::path amc = test::dataRoot() / "cmu" / "amc" / "49_18.amc";
  Result<Clip> clip = loadAsfAmc(test::dataRoot() / "cmu" / "asf" / "49.asf", amc, 120.0);
  ASSERT_TRUE(clip) << clip.error().what();
  Result<PhysicsFeatures> f = computePhysicsFeatures(clip->skeleton, clip->motion);
  ASSERT_TRUE(f);
  EXPECT_TRUE(f->flight.empty());
  const Eigen::MatrixXd a = f->comAcceleration.topRows(120);
  const Eigen::MatrixXd raw = secondDifference(f->com, 120.0).topRows(120);
  const double meanY = a.col(1).mean();
  const double rms = std::sqrt(a.squaredNorm() / 120.0);
  const double rawRms = std::sqrt(raw.squaredNorm() / 120.0);
  std::printf("49_18 frames 1-120: mean a_y %.3f m/s^2, rms |a| %.3f m/s^2 (plain second difference: %.3f)\n", meanY,
              rms, rawRms);
  EXPECT_NEAR(meanY, 0.0, 0.2);
  EXPECT_LT(rms, 1.0);
  EXPECT_GT(rawRms, 3.0 * rms);  // the filter keeps the noise down
}

}  // namespace
}  // namespace mm
