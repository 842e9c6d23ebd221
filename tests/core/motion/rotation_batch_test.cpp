// The batch conversions (rotation_batch.h, two frames per step) against the one-frame functions they replace in
// the hot loops, bit for bit, on real clips: eulerToQuaternions against eulerToQuaternion with toQuatMotion's sign
// rule, displacementLogs against logMap of Eigen's quaternion product, applyTapDisplacements against Eigen's product
// and normalized(); quaternionsToEuler and toMotion against quaternionToEuler frame after frame (every bit, real
// clips at 120 and 30 Hz, or a generated one without the data: support/lane_clip.h; every axis order, tails,
// seeded or not, the one-frame fallbacks). The kernels follow Eigen's SSE2 order of operations (x86-64); elsewhere
// they need only be close.
#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <numbers>
#include <random>
#include <string>
#include <utility>
#include <vector>

#include "core/io/clip_io.h"
#include "core/motion/detail/rotation_blocks.h"
#include "core/motion/detail/rotation_kernels.h"
#include "core/motion/quat_motion.h"
#include "core/motion/rotation_batch.h"
#include "core/preprocess/preprocess.h"
#include "core/simd/config.h"
#include "support/lane_clip.h"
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
  for (const char* rel : kClips) {
    Clip c = test::laneClip(rel);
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
          for (int k = 0; k < 4; ++k)
            EXPECT_EQ(asIs.at(f).coeffs()[k], e.coeffs()[k]) << rel << " joint " << r << " frame " << f;
          if (f > 0 && e.dot(previous) < 0.0) e.coeffs() = -e.coeffs();
          previous = e;
          for (int k = 0; k < 4; ++k)
            EXPECT_EQ(q.at(f).coeffs()[k], e.coeffs()[k]) << rel << " joint " << r << " frame " << f;
        }
      }
    }
  }
}

TEST(RotationBatch, DisplacementsAndTheirApplicationEqualEigen) {
  for (const char* rel : kClips) {
    Clip c = test::laneClip(rel);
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
          expectSame(e[k], omega[static_cast<size_t>(k)][static_cast<size_t>(f)],
                     std::string(rel) + " log " + std::to_string(f));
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
    const auto ia = static_cast<long long>(std::bit_cast<std::uint64_t>(a)),
               ib = static_cast<long long>(std::bit_cast<std::uint64_t>(b));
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

// quaternionToEuler frame after frame (the definition quaternionsToEuler and toMotion must meet bit for bit): the
// quaternion of rotation r at quats(f, 4 r), previous the row before or the seed.
RowMatrix oneFrameAtATime(const std::vector<RotationLayout>& layouts, const RowMatrix& quats, const double* seed,
                          int width) {
  RowMatrix out = RowMatrix::Zero(quats.rows(), width);
  for (int f = 0; f < quats.rows(); ++f)
    for (size_t r = 0; r < layouts.size(); ++r) {
      const double* p = quats.row(f).data() + 4 * r;
      quaternionToEuler(layouts[r], Eigen::Quaterniond(p[0], p[1], p[2], p[3]), f > 0 ? out.row(f - 1).data() : seed,
                        out.row(f).data());
    }
  return out;
}

void expectSameBits(const RowMatrix& expected, const RowMatrix& actual, const std::string& what) {
  ASSERT_EQ(expected.rows(), actual.rows()) << what;
  ASSERT_EQ(expected.cols(), actual.cols()) << what;
  for (int f = 0; f < expected.rows(); ++f)
    for (int k = 0; k < expected.cols(); ++k)
      ASSERT_EQ(std::bit_cast<std::uint64_t>(expected(f, k)), std::bit_cast<std::uint64_t>(actual(f, k)))
          << what << " frame " << f << " column " << k << ": " << expected(f, k) << " vs " << actual(f, k);
}

TEST(RotationBatch, QuaternionsToEulerEqualsOneFrameAtATime) {
  for (const char* rel : kClips) {
    const Clip c = test::laneClip(rel);
    auto q = toQuatMotion(c.skeleton, c.motion);
    ASSERT_TRUE(q.ok());
    const std::vector<RotationLayout>& layouts = q->layout.rotations;
    const int width = static_cast<int>(c.motion.values.cols());
    RowMatrix quats = q->values.rightCols(4 * q->layout.rotationCount());
    std::vector<int> dofs(4, 0);
    for (int r = 0; r < q->layout.rotationCount(); ++r) {
      const RotationLayout& l = layouts[static_cast<size_t>(r)];
      ++dofs[static_cast<size_t>(l.count)];
      auto set = [&](int f, const Eigen::Quaterniond& e) {
        quats(f, 4 * r) = e.w(), quats(f, 4 * r + 1) = e.x(), quats(f, 4 * r + 2) = e.y(), quats(f, 4 * r + 3) = e.z();
      };
      if (r % 3 == 1) {  // spins about the first axis, 20 degrees a frame: the angles wrap
        for (int f = 0; f < quats.rows(); ++f) {
          std::vector<double> row(c.motion.values.row(f).data(), c.motion.values.row(f).data() + width);
          row[static_cast<size_t>(l.column[0])] += 0.35 * f;
          set(f, eulerToQuaternion(l, row.data()));
        }
      }
      // Frames the lanes do not hold (the one-frame path decides): for 3 dofs gimbal lock (the middle rotation at
      // 90 degrees); for 1 dof a half turn about another axis (atan2 of two zeros); for 2 dofs a quarter turn about
      // the third axis (the singular pair's atan2 of two zeros).
      const double h = std::sqrt(0.5);
      for (int f : {5, 13, 16}) {
        if (l.count == 3) {
          std::vector<double> angles(static_cast<size_t>(width), 0.0);
          angles[static_cast<size_t>(l.column[1])] = std::numbers::pi / 2;
          angles[static_cast<size_t>(l.column[0])] = 0.3;
          set(f, eulerToQuaternion(l, angles.data()));
        } else if (l.count == 1) {
          Eigen::Quaterniond e(0.0, 0.0, 0.0, 0.0);
          e.vec()[(l.axis[0] + 1) % 3] = 1.0;
          set(f, e);
        } else {
          Eigen::Quaterniond e(h, 0.0, 0.0, 0.0);
          e.vec()[3 - l.axis[0] - l.axis[1]] = h;
          set(f, e);
        }
      }
    }
    EXPECT_GT(dofs[1] * dofs[2] * dofs[3], 0) << rel << ": joints of 1, 2 and 3 dofs";
    // Frame counts around the blocks (tails of every length), one frame, the whole clip; with and without a seed.
    const int all = static_cast<int>(quats.rows());
    for (int n : {all, all - 1, 1, 7, 8, 9, 15, 17, 22}) {
      const RowMatrix part = quats.topRows(n);
      for (const double* seed : {c.motion.values.row(0).data(), static_cast<const double*>(nullptr)}) {
        const RowMatrix single = oneFrameAtATime(layouts, part, seed, width);
        RowMatrix batch = RowMatrix::Zero(n, width);
        EulerScratch scratch;
        quaternionsToEuler(layouts, part.data(), part.cols(), n, seed, batch.data(), batch.cols(), scratch);
        expectSameBits(single, batch, std::string(rel) + " n " + std::to_string(n) + (seed ? " seed" : " no seed"));
      }
    }
  }
}

// Every order of axes (12 for 3 dofs, proper Euler ones included; 6 for 2; 3 for 1), each with its own compiled
// instance in the lanes: drifting angles that wrap, quaternions off the dof set (projected), jumps, gimbal lock.
TEST(RotationBatch, EveryAxisOrderEqualsOneFrameAtATime) {
  std::vector<RotationLayout> layouts;
  int width = 0;
  for (int count = 1; count <= 3; ++count)
    for (int i = 0; i < 3; ++i)
      for (int j = 0; j < 3; ++j)
        for (int k = 0; k < 3; ++k) {
          if ((count > 1 && j == i) || (count > 2 && k == j) || (count < 2 && j > 0) || (count < 3 && k > 0)) continue;
          RotationLayout l;
          l.count = count;
          l.axis = {i, j, k};
          for (int s = 0; s < count; ++s) l.column[static_cast<size_t>(s)] = width++;
          layouts.push_back(l);
        }
  ASSERT_EQ(layouts.size(), 21u);
  std::mt19937 rng(11);
  std::normal_distribution<double> step(0.0, 0.15), noise(0.0, 0.05);
  const int n = 203;
  RowMatrix quats(n, 4 * static_cast<int>(layouts.size()));
  std::vector<double> angles(static_cast<size_t>(width), 0.0);
  for (int f = 0; f < n; ++f) {
    for (double& a : angles) a += step(rng) + 0.3;  // about 17 degrees a frame: several turns over the clip
    if (f % 50 == 17)
      for (double& a : angles) a += 2.5;  // a jump: the other 3-dof solution may be the nearer
    for (size_t r = 0; r < layouts.size(); ++r) {
      const RotationLayout& l = layouts[r];
      std::vector<double> frame = angles;
      if (l.count == 3 && f % 40 == 9)  // gimbal lock: the middle angle where the outer and inner axes line up
        frame[static_cast<size_t>(l.column[1])] = l.axis[0] == l.axis[2] ? 0.0 : std::numbers::pi / 2;
      Eigen::Quaterniond q = eulerToQuaternion(l, frame.data());
      if (l.count < 3 && f % 3 == 0) q.coeffs() += Eigen::Vector4d(noise(rng), noise(rng), noise(rng), noise(rng));
      const int c = 4 * static_cast<int>(r);
      quats(f, c) = q.w(), quats(f, c + 1) = q.x(), quats(f, c + 2) = q.y(), quats(f, c + 3) = q.z();
    }
  }
  std::vector<double> seed(static_cast<size_t>(width), 1.0);
  for (const double* s : {static_cast<const double*>(seed.data()), static_cast<const double*>(nullptr)}) {
    const RowMatrix single = oneFrameAtATime(layouts, quats, s, width);
    RowMatrix batch = RowMatrix::Zero(n, width);
    EulerScratch scratch;
    quaternionsToEuler(layouts, quats.data(), quats.cols(), n, s, batch.data(), batch.cols(), scratch);
    expectSameBits(single, batch, s ? "seed" : "no seed");
  }
}

// toMotion on real clips as the preprocessing leaves them (filtered, normalised, 30 Hz), against the channel copy
// and quaternionToEuler frame after frame, bit for bit: whole clips and cut ones (tails), seeded and not.
TEST(RotationBatch, ToMotionAt30HzEqualsOneFrameAtATime) {
  for (const char* rel : {"hdm05/amc/throwBasketball/HDM_tr_throwBasketball_012_120.amc",
                          "hdm05/amc/lieDownFloor/HDM_bd_lieDownFloor_001_120.amc", "cmu/amc/05_01.amc"}) {
    const Clip c = test::laneClip(rel);
    auto q = toQuatMotion(c.skeleton, c.motion);
    ASSERT_TRUE(q.ok());
    auto p = preprocess(c.skeleton, std::move(*q), PreprocessOptions{});
    ASSERT_TRUE(p.ok());
    const int all = p->frameCount();
    ASSERT_GT(all, 40) << rel;
    for (int n : {all, all - 3, 29}) {
      QuatMotion part = *p;
      part.values = p->values.topRows(n).eval();
      for (const double* seed : {c.motion.values.row(0).data(), static_cast<const double*>(nullptr)}) {
        const RowMatrix quats = part.values.rightCols(4 * part.layout.rotationCount());
        RowMatrix expected = oneFrameAtATime(part.layout.rotations, quats, seed, part.layout.motionWidth);
        for (int f = 0; f < n; ++f)
          for (int k = 0; k < part.layout.channelCount(); ++k)
            expected(f, part.layout.channelColumns[static_cast<size_t>(k)]) = part.values(f, k);
        const Motion m = toMotion(part, seed);
        EXPECT_EQ(m.fps, part.fps);
        std::string what = std::string(rel) + " n ";
        what += std::to_string(n) + (seed ? " seed" : " no seed");
        expectSameBits(expected, m.values, what);
      }
    }
  }
}

// The block conversion and its plain twin (what the scalar build runs) give the same angles, seeded and not.
TEST(RotationBatch, QuaternionsToEulerEqualsItsPlainTwin) {
  const Clip c = test::laneClip(kClips[0]);
  auto q = toQuatMotion(c.skeleton, c.motion);
  ASSERT_TRUE(q.ok());
  const RowMatrix quats = q->values.rightCols(4 * q->layout.rotationCount());
  const int n = static_cast<int>(quats.rows());
  for (const double* seed : {c.motion.values.row(0).data(), static_cast<const double*>(nullptr)}) {
    RowMatrix block = RowMatrix::Zero(n, c.motion.values.cols()), plain = block;
    EulerScratch scratch;
    quaternionsToEuler(q->layout.rotations, quats.data(), quats.cols(), n, seed, block.data(), block.cols(), scratch);
    quaternionsToEulerFrames(q->layout.rotations, quats.data(), quats.cols(), n, seed, plain.data(), plain.cols());
    EXPECT_TRUE(block == plain) << (seed ? "seeded" : "no seed");
  }
}

// The AVX2 and AVX-512 lane loops (where this CPU has them) give the bits of the SSE2 ones, every block of frames.
TEST(RotationBatch, EveryLaneWidthGivesTheSameBits) {
  if (!detail::kSimd) GTEST_SKIP() << "the scalar build (MODEMORPH_SIMD=OFF) uses no lane loops";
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
  // the choice across joints: angles a few turns apart, some far beyond the round's range, some NaN (not held);
  // lane counts in whole registers and (at eight lanes) with a half-register group
  for (const auto& [kThree, kFew] : {std::pair{16, 24}, std::pair{12, 28}}) {
    std::mt19937 rng(3);
    std::uniform_real_distribution<double> angle(-12.0, 12.0);
    std::vector<double> cand(3 * kThree + kFew), prev(cand.size()), proper(kThree, 0.0);
    for (int j = 0; j < kThree; j += 3) proper[static_cast<size_t>(j)] = std::bit_cast<double>(~std::uint64_t{0});
    for (int trial = 0; trial < 200; ++trial) {
      for (double& x : cand) x = angle(rng);
      for (double& x : prev) x = angle(rng);
      for (size_t j = 0; j < cand.size(); ++j)
        if ((j + static_cast<size_t>(trial)) % 37 == 0) cand[j] = std::numeric_limits<double>::quiet_NaN();
      if (trial % 5 == 0) prev[static_cast<size_t>(trial % static_cast<int>(prev.size()))] = 1e300;
      std::vector<double> outA(prev.size()), outB(outA), fixA(kThree + kFew), fixB(fixA);
      const bool anyA = sse2.across(cand.data(), prev.data(), proper.data(), outA.data(), fixA.data(), kThree, kFew);
      EXPECT_EQ(anyA, std::count(fixA.begin(), fixA.end(), 1.0) > 0);
      for (const auto& [name, wide] : widths) {
        const bool anyB = wide.across(cand.data(), prev.data(), proper.data(), outB.data(), fixB.data(), kThree, kFew);
        EXPECT_EQ(anyA, anyB) << name;
        EXPECT_EQ(fixA, fixB) << name << " trial " << trial;
        for (int lane = 0; lane < kThree + kFew; ++lane) {
          if (fixA[static_cast<size_t>(lane)] != 0.0) continue;
          for (int k = 0; k < (lane < kThree ? 3 : 1); ++k) {
            const size_t at = static_cast<size_t>(lane < kThree ? k * kThree + lane : 3 * kThree + lane - kThree);
            ASSERT_EQ(std::bit_cast<std::uint64_t>(outA[at]), std::bit_cast<std::uint64_t>(outB[at]))
                << name << " trial " << trial << " lane " << lane;
          }
        }
      }
    }
  }
  {  // exact halves of a turn apart (the round's ties), zeros of either sign: the widths' rounding against SSE2's
    constexpr int kThree = 8, kFew = 32;
    std::vector<double> cand(3 * kThree + kFew, 0.0), prev(cand.size(), 0.0), proper(kThree, 0.0);
    std::vector<double> ties;
    for (int m = -7; m <= 7; m += 2)  // a with (0 - a) / (2 pi) = m / 2 exactly in the kernels' arithmetic
      for (double a = -m * std::numbers::pi, k = 0; k < 40; ++k, a = std::nextafter(a, 1e9))
        if ((0.0 - a) * detail::kInvTwoPiAngle == 0.5 * m) ties.push_back(a);
    ASSERT_GT(ties.size(), 7u);
    for (size_t j = 0; j < cand.size(); ++j) cand[j] = j % 5 == 4 ? (j % 2 ? -0.0 : 0.0) : ties[j % ties.size()];
    for (size_t j = 0; j < prev.size(); ++j) prev[j] = j % 3 == 0 ? -0.1 : j % 7 == 0 ? -0.0 : 0.0;
    std::vector<double> outA(prev.size()), outB(outA), fixA(kThree + kFew), fixB(fixA);
    sse2.across(cand.data(), prev.data(), proper.data(), outA.data(), fixA.data(), kThree, kFew);
    for (const auto& [name, wide] : widths) {
      wide.across(cand.data(), prev.data(), proper.data(), outB.data(), fixB.data(), kThree, kFew);
      EXPECT_EQ(fixA, fixB) << name;
      for (size_t i = 0; i < outA.size(); ++i)
        ASSERT_EQ(std::bit_cast<std::uint64_t>(outA[i]), std::bit_cast<std::uint64_t>(outB[i]))
            << name << " ties, " << i;
    }
  }
  const Clip c = test::laneClip(kClips[0]);
  auto layout = quatLayout(c.skeleton, c.motion);
  ASSERT_TRUE(layout.ok());
  const int n = 8 * (c.motion.frameCount() / 8);  // whole blocks at every width
  {  // the candidates of blocks of frames (NaN where they do not hold: zero quaternions here and there)
    auto q = toQuatMotion(c.skeleton, c.motion);
    ASSERT_TRUE(q.ok());
    RowMatrix quats = q->values.rightCols(4 * q->layout.rotationCount());
    for (int f = 0; f < n; f += 9) quats.row(f).setZero();  // not held anywhere
    EulerScratch a, b;
    RowMatrix first(1, c.motion.values.cols());
    // One frame, for the plan and its buffers.
    quaternionsToEuler(layout->rotations, quats.data(), quats.cols(), 1, nullptr, first.data(), first.cols(), a);
    b = a;
    for (int from = 0; from + kEulerBlock <= n; from += kEulerBlock) {
      const double* rows[kEulerBlock];
      for (int t = 0; t < kEulerBlock; ++t) rows[t] = quats.row(from + t).data();
      sse2.candidates(layout->rotations, rows, a);
      for (const auto& [name, wide] : widths) {
        wide.candidates(layout->rotations, rows, b);
        for (size_t i = 0; i < a.block.size(); ++i)
          ASSERT_EQ(std::bit_cast<std::uint64_t>(a.block[i]), std::bit_cast<std::uint64_t>(b.block[i]))
              << name << " candidates, frame " << from << " entry " << i;
      }
    }
  }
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
      for (size_t i = 0; i < 3; ++i)
        oa[i].assign(static_cast<size_t>(n), 0.0), ob[i].assign(static_cast<size_t>(n), 0.0);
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
        for (size_t k = 0; k < 3; ++k)
          v[k].push_back((i % 3 == 0 ? 4.0 : 0.1) * std::cos(0.3 * i + static_cast<double>(k)));
      }
      QuatSeries pa, pb;
      pa.resize(count);
      pb.resize(count);
      EXPECT_EQ(sse2.apply(a, frames, v, weights, taps, pa, 0), count);
      EXPECT_EQ(wide.apply(a, frames, v, weights, taps, pb, 0), count) << name;
      EXPECT_EQ(pa.values, pb.values) << name << " apply, joint " << r;
    }
  }
}

}  // namespace
}  // namespace mm
