// The batch conversions (rotation_batch.h, two frames per step) against the one-frame functions they replace in
// the hot loops, bit for bit, on real clips: eulerToQuaternions against eulerToQuaternion with toQuatMotion's sign
// rule, displacementLogs against logMap of Eigen's quaternion product, applyTapDisplacements against Eigen's product
// and normalized(). The kernels follow Eigen's SSE2 order of operations (x86-64); elsewhere they need only be close.
#include <gtest/gtest.h>

#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "core/clip_io.h"
#include "core/quat_motion.h"
#include "core/rotation_batch.h"
#include "core/rotation_blocks.h"
#include "core/rotation_kernels.h"
#include "support/real_clip.h"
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

const char* const kClips[] = {"hdm05/amc/hopBothLegs1hops/HDM_bd_hopBothLegs1hops_001_120.amc", "cmu/amc/05_01.amc"};

TEST(RotationBatch, EulerToQuaternionsEqualsOneFrameAtATime) {
  MM_REQUIRE_DATA();
  for (const char* rel : kClips) {
    Clip c = test::loadRealClip(rel);
    // Odd frame counts leave a frame for the one-frame tail; a large angle takes the library's sin and cos.
    c.motion.values(3, 3) = 3e7;
    auto layout = quatLayout(c.skeleton, c.motion);
    ASSERT_TRUE(layout.ok());
    // Frame counts around the 64-frame chunks of the row pass, and one frame.
    for (int n : {c.motion.frameCount(), c.motion.frameCount() - 1, 64, 65, 1}) {
      std::vector<QuatSeries> series;
      eulerToQuaternions(layout->rotations, c.motion.values.data(), c.motion.values.cols(), n, series);
      ASSERT_EQ(series.size(), layout->rotations.size());
      for (int r = 0; r < layout->rotationCount(); ++r) {
        const RotationLayout& l = layout->rotations[static_cast<size_t>(r)];
        const QuatSeries& q = series[static_cast<size_t>(r)];
        ASSERT_EQ(q.size(), n);
        QuatSeries asIs;  // the one-joint conversion, signs as they come
        eulerToQuaternionsAsIs(l, c.motion.values.data(), c.motion.values.cols(), n, asIs);
        ASSERT_EQ(asIs.size(), n);
        Eigen::Quaterniond previous;
        for (int f = 0; f < n; ++f) {
          Eigen::Quaterniond e = eulerToQuaternion(l, c.motion.values.row(f).data());
          for (int k = 0; k < 4; ++k) EXPECT_EQ(asIs.at(f).coeffs()[k], e.coeffs()[k]) << rel << " joint " << r << " frame " << f;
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
    Clip c = test::loadRealClip(rel);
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
      // Steps large and small (series and library branches), at frames in any order, as sums of two taps.
      std::vector<int> frames;
      VectorSeries v;
      const std::vector<double> b = {0.625, -0.375};
      std::vector<std::vector<int>> taps(2);
      for (int i = 0; i < n; ++i) {
        frames.push_back((i * 7) % n);
        taps[0].push_back(i);
        taps[1].push_back((i * 3) % n);
        const double scale = i % 3 == 0 ? 5.0 : 0.2;
        for (int k = 0; k < 3; ++k) v[static_cast<size_t>(k)].push_back(scale * std::sin(0.1 * i + k));
      }
      QuatSeries out;
      applyTapDisplacements(s, frames, v, b, taps, out);
      ASSERT_EQ(out.size(), n);
      for (int i = 0; i < n; ++i) {
        Eigen::Vector3d step = Eigen::Vector3d::Zero();
        for (size_t t = 0; t < 2; ++t)
          for (int k = 0; k < 3; ++k)
            step[k] += b[t] * v[static_cast<size_t>(k)][static_cast<size_t>(taps[t][static_cast<size_t>(i)])];
        const Eigen::Quaterniond e = (s.at(frames[static_cast<size_t>(i)]) * expMap(step)).normalized();
        for (int k = 0; k < 4; ++k)
          expectSame(e.coeffs()[k], out.at(i).coeffs()[k], std::string(rel) + " apply " + std::to_string(i));
      }
    }
  }
}

// fdlibm's atan2 without branches: within one unit in the last place of the library's (glibc's is correctly
// rounded in practice), at every sign and magnitude, and the same bits for two lanes as for one.
TEST(RotationBatch, Atan2KernelIsWithinAnUlpOfTheLibrary) {
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> unit(-1.0, 1.0);
  std::uniform_int_distribution<int> exponent(-40, 40);
  int worst = 0;
  const auto ulps = [](double a, double b) {
    const auto ia = static_cast<long long>(std::bit_cast<std::uint64_t>(a)), ib = static_cast<long long>(std::bit_cast<std::uint64_t>(b));
    return std::signbit(a) != std::signbit(b) ? (a == b ? 0LL : 1LL << 62) : std::llabs(ia - ib);
  };
  for (int i = 0; i < 400000; ++i) {
    const double y = unit(rng) * std::ldexp(1.0, i % 2 ? 0 : exponent(rng)), x = unit(rng);
    const double got = detail::atan2Kernel<double>(y, x);
    worst = std::max(worst, static_cast<int>(std::min(ulps(got, std::atan2(y, x)), 1000LL)));
    const detail::Lanes two = detail::atan2Kernel<detail::Lanes>(detail::Lanes{y, -y}, detail::Lanes{x, x});
    ASSERT_EQ(two[0], got);
    ASSERT_EQ(two[1], detail::atan2Kernel<double>(-y, x));
  }
  EXPECT_LE(worst, 1);
  // Zeros and infinities of either sign, where the library has its own rules.
  const double inf = std::numeric_limits<double>::infinity();
  for (double y : {0.0, -0.0, 1.0, -1.0, 1e300, -1e-300})
    for (double x : {0.0, -0.0, 1.0, -1.0, 1e-300, -1e300, inf, -inf}) {
      if (x == 0.0 && y == 0.0) continue;  // atan2Regular refuses these: the callers never pass them
      if (std::isinf(x)) continue;
      EXPECT_LE(ulps(detail::atan2Kernel<double>(y, x), std::atan2(y, x)), 1) << y << ", " << x;
    }
  EXPECT_FALSE(detail::atan2Regular<double>(0.0, 0.0));
  EXPECT_FALSE(detail::atan2Regular<double>(1.0, inf));
  EXPECT_TRUE(detail::atan2Regular<double>(1.0, 0.0));
}

TEST(RotationBatch, QuaternionsToEulerEqualsOneFrameAtATime) {
  MM_REQUIRE_DATA();
  for (const char* rel : kClips) {
    const Clip c = test::loadRealClip(rel);
    auto q = toQuatMotion(c.skeleton, c.motion);
    ASSERT_TRUE(q.ok());
    // An odd and an even frame count (tails); a gimbal-locked frame (the middle rotation at 90 degrees) in every
    // 3-dof joint takes the one-frame path inside the batch.
    for (int n : {q->frameCount(), q->frameCount() - 1}) {
      std::vector<QuatSeries> series(static_cast<size_t>(q->layout.rotationCount()));
      for (int r = 0; r < q->layout.rotationCount(); ++r) {
        const RotationLayout& l = q->layout.rotations[static_cast<size_t>(r)];
        QuatSeries& s = series[static_cast<size_t>(r)];
        s.resize(n);
        for (int f = 0; f < n; ++f) s.set(f, q->quat(f, r));
        if (r % 3 == 1) {  // spins about the first axis, 20 degrees a frame: the angles wrap (the one-frame path)
          for (int f = 0; f < n; ++f) {
            std::vector<double> row(c.motion.values.row(f).data(), c.motion.values.row(f).data() + c.motion.values.cols());
            row[static_cast<size_t>(l.column[0])] += 0.35 * f;
            s.set(f, eulerToQuaternion(l, row.data()));
          }
        }
        if (l.count == 3 && n > 5) {
          std::vector<double> angles(static_cast<size_t>(c.motion.values.cols()), 0.0);
          angles[static_cast<size_t>(l.column[1])] = std::numbers::pi / 2;
          angles[static_cast<size_t>(l.column[0])] = 0.3;
          s.set(5, eulerToQuaternion(l, angles.data()));
        }
      }
      const double* seed = c.motion.values.row(0).data();
      RowMatrix batch = RowMatrix::Zero(n, c.motion.values.cols()), single = batch;
      EulerScratch scratch;
      quaternionsToEuler(q->layout.rotations, series, seed, batch.data(), batch.cols(), scratch);
      for (int r = 0; r < q->layout.rotationCount(); ++r) {
        const RotationLayout& l = q->layout.rotations[static_cast<size_t>(r)];
        const QuatSeries& s = series[static_cast<size_t>(r)];
        for (int f = 0; f < n; ++f)
          quaternionToEuler(l, s.at(f), f > 0 ? single.row(f - 1).data() : seed, single.row(f).data());
        for (int f = 0; f < n; ++f)
          for (int k = 0; k < l.count; ++k)
            ASSERT_EQ(std::bit_cast<std::uint64_t>(batch(f, l.column[static_cast<size_t>(k)])),
                      std::bit_cast<std::uint64_t>(single(f, l.column[static_cast<size_t>(k)])))
                << rel << " joint " << r << " frame " << f << ": " << batch(f, l.column[static_cast<size_t>(k)])
                << " vs " << single(f, l.column[static_cast<size_t>(k)]);
      }
    }
  }
}

// The AVX2 and AVX-512 lane loops (where this CPU has them) give the bits of the SSE2 ones, every block of frames.
TEST(RotationBatch, EveryLaneWidthGivesTheSameBits) {
  MM_REQUIRE_DATA();
  std::vector<std::pair<std::string, detail::WideBlocks>> widths;
  detail::WideBlocks w{};
#if defined(__x86_64__)
  if (__builtin_cpu_supports("avx2") && detail::avx2Blocks(w)) widths.emplace_back("AVX2", w);
  if (__builtin_cpu_supports("avx512f") && detail::avx512Blocks(w)) widths.emplace_back("AVX-512", w);
#endif
  if (widths.empty()) GTEST_SKIP() << "this CPU (or build) has neither AVX2 nor AVX-512";
  const detail::WideBlocks sse2{&detail::eulerBlocks<detail::Lanes>, &detail::displacementBlocks<detail::Lanes>,
                                &detail::applyBlocks<detail::Lanes>, &detail::candidateBlocks<detail::Lanes>,
                                &detail::chooseAcross<detail::Lanes>};
  {  // the choice across joints: angles a few turns apart, some far beyond the round's range, some not held
    constexpr int kJoints = 32;
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> angle(-12.0, 12.0);
    std::vector<double> cand(7 * kJoints), prev(3 * kJoints);
    for (int trial = 0; trial < 200; ++trial) {
      for (double& x : cand) x = angle(rng);
      for (double& x : prev) x = angle(rng);
      for (int j = 0; j < kJoints; ++j) cand[6 * kJoints + j] = (j + trial) % 11 == 0 ? 0.0 : 1.0;
      if (trial % 5 == 0) prev[static_cast<size_t>(trial % (3 * kJoints))] = 1e300;
      std::vector<double> outA(3 * kJoints), outB(outA), fixA(kJoints), fixB(fixA);
      const bool anyA = sse2.across(cand.data(), prev.data(), outA.data(), fixA.data(), kJoints);
      for (const auto& [name, wide] : widths) {
        EXPECT_EQ(anyA, wide.across(cand.data(), prev.data(), outB.data(), fixB.data(), kJoints)) << name;
        EXPECT_EQ(fixA, fixB) << name << " trial " << trial;
        for (int j = 0; j < kJoints; ++j) {
          if (fixA[static_cast<size_t>(j)] != 0.0) continue;
          for (int k = 0; k < 3; ++k) {
            ASSERT_EQ(std::bit_cast<std::uint64_t>(outA[static_cast<size_t>(k * kJoints + j)]),
                      std::bit_cast<std::uint64_t>(outB[static_cast<size_t>(k * kJoints + j)]))
                << name << " trial " << trial << " joint " << j;
          }
        }
      }
    }
  }
  const Clip c = test::loadRealClip(kClips[0]);
  auto layout = quatLayout(c.skeleton, c.motion);
  ASSERT_TRUE(layout.ok());
  const int n = 8 * (c.motion.frameCount() / 8);  // whole blocks at every width
  for (const auto& [name, wide] : widths) {
    for (int r = 0; r < layout->rotationCount(); ++r) {
      const RotationLayout& l = layout->rotations[static_cast<size_t>(r)];
      QuatSeries a, b;
      a.resize(n);
      b.resize(n);
      double* const outA[4] = {a.c(0), a.c(1), a.c(2), a.c(3)};
      double* const outB[4] = {b.c(0), b.c(1), b.c(2), b.c(3)};
      ASSERT_EQ(sse2.euler(l, c.motion.values.data(), c.motion.values.cols(), n, outA), n);
      ASSERT_EQ(wide.euler(l, c.motion.values.data(), c.motion.values.cols(), n, outB), n) << name;
      ASSERT_EQ(a.values, b.values) << name << " euler, joint " << r;
      VectorSeries oa, ob;
      for (size_t i = 0; i < 3; ++i) oa[i].assign(static_cast<size_t>(n), 0.0), ob[i].assign(static_cast<size_t>(n), 0.0);
      const int count = n - 8;
      EXPECT_EQ(sse2.displacements(a, oa, count, 0), count);
      EXPECT_EQ(wide.displacements(a, ob, count, 0), count) << name;
      EXPECT_EQ(oa, ob) << name << " displacements, joint " << r;
      std::vector<int> frames;
      VectorSeries v;
      const std::vector<double> weights = {0.25, 0.5, -0.125};
      std::vector<std::vector<int>> taps(weights.size());
      for (int i = 0; i < count; ++i) {
        frames.push_back((i * 5) % n);
        for (size_t t = 0; t < taps.size(); ++t) taps[t].push_back((i * static_cast<int>(t + 2)) % count);
        for (size_t k = 0; k < 3; ++k) v[k].push_back((i % 3 == 0 ? 4.0 : 0.1) * std::cos(0.3 * i + static_cast<double>(k)));
      }
      QuatSeries pa, pb;
      pa.resize(count);
      pb.resize(count);
      EXPECT_EQ(sse2.apply(a, frames, v, weights, taps, pa, 0), count);
      EXPECT_EQ(wide.apply(a, frames, v, weights, taps, pb, 0), count) << name;
      EXPECT_EQ(pa.values, pb.values) << name << " apply, joint " << r;
      std::vector<double> ca(6 * static_cast<size_t>(n)), cb(ca.size());
      std::vector<unsigned char> ha(static_cast<size_t>(n)), hb(ha.size());
      EXPECT_EQ(sse2.candidates(l, a, ca.data(), ha.data()), n);
      EXPECT_EQ(wide.candidates(l, a, cb.data(), hb.data()), n) << name;
      EXPECT_EQ(ha, hb) << name << " held, joint " << r;
      for (size_t i = 0; i < ca.size(); ++i) {
        if (ha[i % static_cast<size_t>(n)] && (l.count == 3 || i < 2 * static_cast<size_t>(n))) {
          ASSERT_EQ(ca[i], cb[i]) << name << " candidates, joint " << r << " entry " << i;
        }
      }
    }
  }
}

}  // namespace
}  // namespace mm
