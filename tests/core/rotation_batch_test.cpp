// The batch conversions (rotation_batch.h, two frames per step) against the one-frame functions they replace in
// the hot loops, bit for bit, on real clips: eulerToQuaternions against eulerToQuaternion with toQuatMotion's sign
// rule, displacementLogs against logMap of Eigen's quaternion product, applyDisplacements against Eigen's product
// and normalized(). The kernels follow Eigen's SSE2 order of operations (x86-64); elsewhere they need only be close.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/clip_io.h"
#include "core/quat_motion.h"
#include "core/rotation_batch.h"
#include "support/test_data.h"

namespace mm {
namespace {

#if defined(__x86_64__) && defined(__SSE2__) && !defined(EIGEN_DONT_VECTORIZE)
constexpr bool kEigenOrder = true;
#else
constexpr bool kEigenOrder = false;
#endif

void expectSame(double expected, double actual, const std::string& what) {
  if (kEigenOrder) EXPECT_EQ(expected, actual) << what;
  else EXPECT_NEAR(expected, actual, 1e-15) << what;
}

Clip load(const std::string& rel) {
  const std::filesystem::path path = test::dataRoot() / rel;
  auto asf = pairedAsf(path);
  EXPECT_TRUE(asf.ok()) << rel;
  auto clip = loadAsfAmc(*asf, path);
  EXPECT_TRUE(clip.ok()) << (clip.ok() ? "" : clip.error().what());
  return std::move(*clip);
}

const char* const kClips[] = {"hdm05/amc/hopBothLegs1hops/HDM_bd_hopBothLegs1hops_001_120.amc", "cmu/amc/05_01.amc"};

TEST(RotationBatch, EulerToQuaternionsEqualsOneFrameAtATime) {
  MM_REQUIRE_DATA();
  for (const char* rel : kClips) {
    Clip c = load(rel);
    // Odd frame counts leave a frame for the one-frame tail; a large angle takes the library's sin and cos.
    c.motion.values(3, 3) = 3e7;
    auto layout = quatLayout(c.skeleton, c.motion);
    ASSERT_TRUE(layout.ok());
    for (int n : {c.motion.frameCount(), c.motion.frameCount() - 1, 1}) {
      for (int r = 0; r < layout->rotationCount(); ++r) {
        const RotationLayout& l = layout->rotations[static_cast<size_t>(r)];
        QuatSeries q;
        eulerToQuaternions(l, c.motion.values.data(), c.motion.values.cols(), n, q);
        ASSERT_EQ(q.size(), n);
        Eigen::Quaterniond previous;
        for (int f = 0; f < n; ++f) {
          Eigen::Quaterniond e = eulerToQuaternion(l, c.motion.values.row(f).data());
          if (f > 0 && e.dot(previous) < 0.0) e.coeffs() = -e.coeffs();
          previous = e;
          for (int k = 0; k < 4; ++k) EXPECT_EQ(q.at(f).coeffs()[k], e.coeffs()[k]) << rel << " joint " << r << " frame " << f;
        }
      }
    }
  }
}

TEST(RotationBatch, DisplacementsAndTheirApplicationEqualEigen) {
  MM_REQUIRE_DATA();
  for (const char* rel : kClips) {
    Clip c = load(rel);
    auto q = toQuatMotion(c.skeleton, c.motion);
    ASSERT_TRUE(q.ok());
    const int n = q->frameCount() - 1;  // odd or even: both tails are met over the two clips and 5 joints
    for (int r = 0; r < std::min(5, q->layout.rotationCount()); ++r) {
      QuatSeries s;
      s.resize(n);
      for (int f = 0; f < n; ++f) s.set(f, q->quat(f, r));
      VectorSeries omega;
      displacementLogs(s, omega);
      ASSERT_EQ(omega[0].size(), static_cast<size_t>(n - 1));
      for (int f = 0; f + 1 < n; ++f) {
        const Eigen::Vector3d e = logMap(s.at(f).conjugate() * s.at(f + 1));
        for (int k = 0; k < 3; ++k)
          expectSame(e[k], omega[static_cast<size_t>(k)][static_cast<size_t>(f)], std::string(rel) + " log " + std::to_string(f));
      }
      // Steps large and small (series and library branches), at frames in any order.
      std::vector<int> frames;
      VectorSeries v;
      for (int i = 0; i < n; ++i) {
        frames.push_back((i * 7) % n);
        const double scale = i % 3 == 0 ? 5.0 : 0.2;
        for (int k = 0; k < 3; ++k) v[static_cast<size_t>(k)].push_back(scale * std::sin(0.1 * i + k));
      }
      QuatSeries out;
      applyDisplacements(s, frames, v, out);
      ASSERT_EQ(out.size(), n);
      for (int i = 0; i < n; ++i) {
        const Eigen::Vector3d step(v[0][static_cast<size_t>(i)], v[1][static_cast<size_t>(i)], v[2][static_cast<size_t>(i)]);
        const Eigen::Quaterniond e = (s.at(frames[static_cast<size_t>(i)]) * expMap(step)).normalized();
        for (int k = 0; k < 4; ++k)
          expectSame(e.coeffs()[k], out.at(i).coeffs()[k], std::string(rel) + " apply " + std::to_string(i));
      }
    }
  }
}

}  // namespace
}  // namespace mm
