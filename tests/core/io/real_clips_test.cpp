// Every AMC clip of the shared mocap folder, parsed once in a shared fixture: plausible poses, feet on the floor,
// and the AMC writer's round trip.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "core/io/amc.h"
#include "core/io/asf.h"
#include "core/io/clip_io.h"
#include "core/io/skeleton_builder.h"
#include "core/motion/kinematics.h"
#include "support/test_data.h"
#include "support/tolerances.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

struct LoadedClip {
  std::string file;         // relative to the data root
  std::string motionClass;  // INDEX.tsv motion_class
  std::string asf;
  Clip clip;
};

class RealClips : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    if (!test::dataAvailable()) return;
    clips_ = new std::vector<LoadedClip>();
    errors_ = new std::vector<std::string>();
    std::ifstream index(test::dataRoot() / "INDEX.tsv");
    std::string line;
    std::getline(index, line);
    std::map<std::string, Skeleton> skeletons;
    while (std::getline(index, line)) {
      std::istringstream row(line);
      LoadedClip c;
      std::getline(row, c.file, '\t');
      std::string db, subject;
      std::getline(row, db, '\t');
      std::getline(row, subject, '\t');
      std::getline(row, c.motionClass, '\t');
      if (lowerExtension(c.file) != ".amc") continue;
      const fs::path amc = test::dataRoot() / c.file;
      Result<fs::path> asf = pairedAsf(amc);
      if (!asf) {
        errors_->push_back(asf.error().what());
        continue;
      }
      c.asf = asf->string();
      auto it = skeletons.find(c.asf);
      if (it == skeletons.end()) {
        Result<Skeleton> s = loadAsf(*asf);
        if (!s) {
          errors_->push_back(s.error().what());
          continue;
        }
        it = skeletons.emplace(c.asf, std::move(s).value()).first;
      }
      Result<Motion> m = loadAmc(amc, it->second);
      if (!m) {
        errors_->push_back(m.error().what());
        continue;
      }
      c.clip = Clip{it->second, std::move(m).value(), *asf, amc};
      clips_->push_back(std::move(c));
    }
  }
  static void TearDownTestSuite() {
    delete clips_;
    delete errors_;
    clips_ = nullptr;
    errors_ = nullptr;
  }
  void SetUp() override { MM_REQUIRE_DATA(); }

  static std::vector<LoadedClip>* clips_;
  static std::vector<std::string>* errors_;
};

std::vector<LoadedClip>* RealClips::clips_ = nullptr;
std::vector<std::string>* RealClips::errors_ = nullptr;

constexpr int kAmcFilesInData = 337;
using test::kFootFloorMetres;
using test::kMaxStandingHeight;
using test::kMinStandingHeight;
using test::kStyledFootFloorMetres;

TEST_F(RealClips, EveryAmcParses) {
  for (const std::string& e : *errors_) ADD_FAILURE() << e;
  EXPECT_EQ(static_cast<int>(clips_->size()), kAmcFilesInData);
  for (const LoadedClip& c : *clips_) {
    EXPECT_EQ(c.clip.skeleton.jointCount(), 31) << c.file;
    EXPECT_GT(c.clip.motion.frameCount(), 0) << c.file;
    EXPECT_TRUE(c.clip.motion.values.allFinite()) << c.file;
  }
}

TEST_F(RealClips, StandingHeightIsHuman) {
  double lo = 1e9, hi = 0.0;
  for (const LoadedClip& c : *clips_) {
    const double h = restHeight(c.clip.skeleton);
    lo = std::min(lo, h);
    hi = std::max(hi, h);
    EXPECT_GT(h, kMinStandingHeight) << c.file;
    EXPECT_LT(h, kMaxStandingHeight) << c.file;
  }
  std::printf("[ figures  ] rest height over all clips: %.3f .. %.3f m\n", lo, hi);
}

// Lowest world y over a clip of one foot's points: the ankle (foot origin), the foot's segment end and the toes' end.
double lowestFootPoint(const Clip& c, const char* foot, const char* toes) {
  const Skeleton& s = c.skeleton;
  const size_t f = static_cast<size_t>(s.findJoint(foot)), t = static_cast<size_t>(s.findJoint(toes));
  Pose pose;
  double lo = 1e9;
  for (int i = 0; i < c.motion.frameCount(); ++i) {
    computePose(s, c.motion.values.row(i).data(), pose);
    lo = std::min({lo, pose.origin[f].y(), pose.tip[f].y(), pose.tip[t].y()});
  }
  return lo;
}

TEST_F(RealClips, FirstFrameStandsUpright) {
  for (const LoadedClip& c : *clips_) {
    if (c.motionClass == "lie_down") continue;
    const Skeleton& s = c.clip.skeleton;
    const Pose p = computePose(s, c.clip.motion.values.row(0).data());
    const double head = p.tip[static_cast<size_t>(s.findJoint("head"))].y();
    const double foot = std::min(p.tip[static_cast<size_t>(s.findJoint("ltoes"))].y(),
                                 p.tip[static_cast<size_t>(s.findJoint("rtoes"))].y());
    EXPECT_GT(head - foot, 1.0) << c.file << ": head " << head << " m, toes " << foot << " m";
  }
}

TEST_F(RealClips, WalkingFeetReachTheFloor) {
  int walks = 0;
  double lo = 1e9, hi = -1e9, worstLeftRight = 0.0;
  for (const LoadedClip& c : *clips_) {
    if (c.motionClass != "locomotion" && c.motionClass != "walk") continue;
    ++walks;
    const double l = lowestFootPoint(c.clip, "lfoot", "ltoes");
    const double r = lowestFootPoint(c.clip, "rfoot", "rtoes");
    lo = std::min({lo, l, r});
    hi = std::max({hi, l, r});
    worstLeftRight = std::max(worstLeftRight, std::abs(l - r));
    // CMU subject 131 walks in Michael Jackson style: its left toes dip up to 8.2 cm below the floor in 3 of 8 clips.
    const bool styled = c.file.rfind("cmu/amc/131_", 0) == 0;
    const double tol = styled ? kStyledFootFloorMetres : kFootFloorMetres;
    EXPECT_NEAR(l, 0.0, tol) << c.file << " left foot";
    EXPECT_NEAR(r, 0.0, tol) << c.file << " right foot";
    EXPECT_LT(std::abs(l - r), 2 * tol) << c.file;
  }
  EXPECT_GT(walks, 50);
  std::printf(
      "[ figures  ] %d locomotion clips: lowest foot point per foot over a clip in %.1f .. %.1f cm, "
      "left-right difference at most %.1f cm\n",
      walks, lo * 100, hi * 100, worstLeftRight * 100);
}

// read -> write -> read gives the same values: 1e-6 degrees for angles, 1e-9 m for translations.
TEST_F(RealClips, AmcRoundTripsEveryClip) {
  double worstDeg = 0.0, worstMetres = 0.0;
  for (const LoadedClip& c : *clips_) {
    const Skeleton& s = c.clip.skeleton;
    const std::string text = writeAmc(s, c.clip.motion);
    Result<RawAmc> raw = parseAmc(text, c.file + " (written)");
    ASSERT_TRUE(raw.ok()) << raw.error().what();
    Result<Motion> back = buildMotion(*raw, s);
    ASSERT_TRUE(back.ok()) << back.error().what();
    ASSERT_EQ(back->values.rows(), c.clip.motion.values.rows()) << c.file;
    for (const Joint& j : s.joints)
      for (size_t k = 0; k < j.channels.size(); ++k) {
        const int col = j.firstDof + static_cast<int>(k);
        const double d = (back->values.col(col) - c.clip.motion.values.col(col)).cwiseAbs().maxCoeff();
        if (isRotation(j.channels[k])) worstDeg = std::max(worstDeg, d * 180.0 / 3.141592653589793);
        else worstMetres = std::max(worstMetres, d);
      }
  }
  EXPECT_LT(worstDeg, test::kRoundTripDegrees);
  EXPECT_LT(worstMetres, test::kRoundTripMetres);
  std::printf("[ figures  ] AMC round trip over %zu clips: max %.3g deg, %.3g m\n", clips_->size(), worstDeg,
              worstMetres);
}

// writeAsf -> parseAsf -> buildSkeleton gives the same skeleton and the same first-frame pose, for every ASF.
TEST_F(RealClips, AsfRoundTripsEverySkeleton) {
  std::set<std::string> done;
  for (const LoadedClip& c : *clips_) {
    if (!done.insert(c.asf).second) continue;
    const Skeleton& a = c.clip.skeleton;
    Result<std::string> text = writeAsf(a);
    ASSERT_TRUE(text.ok()) << c.asf << ": " << text.error().what();
    Result<RawAsf> raw = parseAsf(*text, c.asf + " (written)");
    ASSERT_TRUE(raw.ok()) << raw.error().what();
    Result<Skeleton> b = buildSkeleton(*raw);
    ASSERT_TRUE(b.ok()) << b.error().what();
    ASSERT_EQ(a.jointCount(), b->jointCount());
    EXPECT_NEAR(a.lengthToMetres, b->lengthToMetres, test::kExact);
    for (int j = 0; j < a.jointCount(); ++j) {
      const Joint& x = a.joints[static_cast<size_t>(j)];
      const Joint& y = b->joints[static_cast<size_t>(j)];
      EXPECT_EQ(x.name, y.name);
      EXPECT_EQ(x.channels, y.channels);
      EXPECT_LT((x.axis - y.axis).cwiseAbs().maxCoeff(), test::kAsfRoundTripRotation) << c.asf << " " << x.name;
      EXPECT_EQ(x.limits.size(), y.limits.size());
    }
    const Pose p = computePose(a, c.clip.motion.values.row(0).data());
    const Pose q = computePose(*b, c.clip.motion.values.row(0).data());
    for (size_t j = 0; j < p.origin.size(); ++j) {
      EXPECT_LT((p.origin[j] - q.origin[j]).norm(), test::kAsfRoundTripMetres) << c.asf;
      EXPECT_LT((p.tip[j] - q.tip[j]).norm(), test::kAsfRoundTripMetres) << c.asf;
    }
  }
  EXPECT_EQ(done.size(), 12u);
}

}  // namespace
}  // namespace mm
