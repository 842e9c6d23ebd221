// Alignment through the whole model on takes whose time warps are known: one real CMU walk (131_01: start, walk,
// stop; preprocessed to 30 Hz, 249 frames) sampled along four smooth monotone warps of other lengths, written as AMC
// and built as a data set (actor x style x repetition = 1 x 1 x 4). Each aligned cell shows, at timeline frame t, frame
// w_c(t) of its take (MorphModel::cellWarpTimes), which is base frame s_c(w_c(t)). A right alignment shows the
// same base frame in every cell: onto the reference take, the reference's own; onto a template, one common time.
// Checked where the body moves (an end of a limb faster than kKnownWarpMovingSpeed): where it stands still, any
// frame of the stillness is as right as another.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <string>
#include <vector>

#include "core/align/warp.h"
#include "core/io/clip_io.h"
#include "core/morph/morph_model.h"
#include "core/motion/kinematics.h"
#include "core/preprocess/preprocess.h"
#include "core/studies/alignment_study.h"
#include "support/test_data.h"

namespace mm {
namespace {

namespace fs = std::filesystem;

constexpr double kKnownWarpFps = 30.0;
constexpr double kKnownWarpMovingSpeed =
    1.0;                                  // m/s of the fastest segment tip: slower, a frame off moves no tip 3.3 cm
constexpr double kKnownWarpFrames = 1.0;  // the goal: every moving frame within 1 frame at 30 Hz

// Take c: length ratio * base frames, base time s(k) = (B - 1) g(k / (L - 1)), g(u) = u + a sin(2 pi u) / (2 pi).
struct KnownWarp {
  double lengthRatio;
  double wobble;  // a: the local speed varies between 1 - a and 1 + a times the take's mean speed
};
constexpr KnownWarp kKnownWarps[] = {{1.0, 0.0}, {0.85, 0.3}, {1.2, -0.25}, {1.1, 0.2}};

std::vector<double> knownBaseTimes(const KnownWarp& w, int baseFrames) {
  const int frames = static_cast<int>(std::lround(baseFrames * w.lengthRatio));
  std::vector<double> s(static_cast<size_t>(frames));
  for (int k = 0; k < frames; ++k) {
    const double u = k / double(frames - 1);
    s[static_cast<size_t>(k)] = (baseFrames - 1) * (u + w.wobble * std::sin(2 * M_PI * u) / (2 * M_PI));
  }
  s.back() = baseFrames - 1;  // no round-off past the last frame
  return s;
}

// s at a fractional take frame.
double knownBaseTimeAt(const std::vector<double>& s, double frame) {
  const int f0 = std::min(static_cast<int>(std::floor(frame)), static_cast<int>(s.size()) - 1);
  const int f1 = std::min(f0 + 1, static_cast<int>(s.size()) - 1);
  const double u = frame - f0;
  return (1.0 - u) * s[static_cast<size_t>(f0)] + u * s[static_cast<size_t>(f1)];
}

struct KnownWarpSet {
  fs::path dir;
  Manifest manifest;
  std::vector<std::vector<double>> baseTimes;  // per take
  std::vector<bool> moving;                    // per base frame
  ~KnownWarpSet() {
    std::error_code ec;
    if (!dir.empty()) fs::remove_all(dir, ec);
  }
};

void makeKnownWarpSet(KnownWarpSet& set) {
  const fs::path asf = test::dataRoot() / "cmu/asf/131.asf";
  auto clip = loadAsfAmc(asf, test::dataRoot() / "cmu/amc/131_01.amc");
  ASSERT_TRUE(clip.ok()) << clip.error().what();
  auto base = preprocess(clip->skeleton, clip->motion, PreprocessOptions{});
  ASSERT_TRUE(base.ok()) << base.error().what();
  const int frames = base->frameCount();
  const Eigen::MatrixXd tips = jointTips(clip->skeleton, *base);
  for (int f = 0; f < frames; ++f) {
    const int a = std::max(0, f - 1), b = std::min(frames - 1, f + 1);
    double fastest = 0.0;
    for (Eigen::Index j = 0; j + 2 < tips.cols(); j += 3)
      fastest = std::max(fastest, (tips.block(b, j, 1, 3) - tips.block(a, j, 1, 3)).norm() * kKnownWarpFps / (b - a));
    set.moving.push_back(fastest > kKnownWarpMovingSpeed);
  }
  set.dir = fs::temp_directory_path() / ("modemorph-known-warp-" + std::to_string(::getpid()));
  fs::create_directories(set.dir);
  Manifest& m = set.manifest;
  m.name = "known-warps";
  m.dataRoot = test::dataRoot();
  m.modes = {{"actor", {"131"}}, {"style", {"walk"}}, {"repetition", {"1", "2", "3", "4"}}};
  m.reference = {0, 0, 0};
  m.sourceFps = kKnownWarpFps;  // the takes are written at 30 Hz: no resampling, frames are base frames
  m.fps = kKnownWarpFps;
  m.alignment.features = "hands_pos:2,hands_vel,feet_pos";
  for (size_t r = 0; r < std::size(kKnownWarps); ++r) {
    set.baseTimes.push_back(knownBaseTimes(kKnownWarps[r], frames));
    auto take = sampleMotion(clip->skeleton, *base, set.baseTimes.back(), kKnownWarpFps);
    ASSERT_TRUE(take.ok()) << take.error().what();
    const fs::path file = set.dir / ("take" + std::to_string(r + 1) + ".amc");
    ASSERT_TRUE(saveAmc(file, clip->skeleton, *take).ok());
    ManifestCell c;
    c.at = {0, 0, static_cast<int>(r)};
    c.motion = file;
    c.skeleton = asf;
    m.cells.push_back(c);
  }
}

struct KnownWarpErrors {
  double mean = 0.0, max = 0.0;
  int frames = 0;
};

// At each moving timeline frame, how far each cell's base frame lies from the reference cell's (take) or from the
// cells' mean (a template timeline).
KnownWarpErrors knownWarpErrors(const KnownWarpSet& set, const MorphModel& model, bool ontoReference) {
  KnownWarpErrors e;
  double sum = 0.0;
  int count = 0;
  for (int t = 0; t < model.frameCount(); ++t) {
    std::vector<double> base;
    for (int c = 0; c < model.cellCount(); ++c)
      base.push_back(
          knownBaseTimeAt(set.baseTimes[static_cast<size_t>(c)], model.cellWarpTimes(c)[static_cast<size_t>(t)]));
    double centre = 0.0;
    for (double b : base) centre += b / static_cast<double>(base.size());
    if (ontoReference) centre = base[0];
    if (!set.moving[static_cast<size_t>(
            std::clamp(static_cast<int>(std::lround(centre)), 0, static_cast<int>(set.moving.size()) - 1))])
      continue;
    ++e.frames;
    for (double b : base) {
      sum += std::abs(b - centre);
      ++count;
      e.max = std::max(e.max, std::abs(b - centre));
    }
  }
  e.mean = count ? sum / count : 0.0;
  return e;
}

KnownWarpErrors knownWarpBuild(const KnownWarpSet& set, const AlignmentOptions& alignment, const char* name) {
  Manifest m = set.manifest;
  m.alignment = alignment;
  auto model = buildMorphModel(m);
  EXPECT_TRUE(model.ok()) << name << ": " << model.error().what();
  if (!model) return {};
  EXPECT_EQ(model->frameCount(), static_cast<int>(set.baseTimes[0].size())) << name;
  for (int c = 0; c < model->cellCount(); ++c)
    if (model->cellWarpTimes(c).size() != static_cast<size_t>(model->frameCount())) {
      ADD_FAILURE() << name << ": cell " << c << " has no warp times";
      return {};
    }
  const KnownWarpErrors e = knownWarpErrors(
      set, *model, alignment.method != AlignmentMethod::kDtw || alignment.reference == AlignmentReference::kTake);
  std::printf("[ figure ] %s: %d moving frames, base-frame error mean %.2f, max %.2f frames\n", name, e.frames, e.mean,
              e.max);
  EXPECT_GT(e.frames, model->frameCount() / 2) << name;
  return e;
}

TEST(KnownWarps, EveryTimelineFrameShowsTheSameMomentOfTheMotion) {
  MM_REQUIRE_DATA();
  KnownWarpSet set;
  makeKnownWarpSet(set);
  if (HasFatalFailure()) return;
  // What `modemorph manifest` writes with DTW: a slope limit, centred windows, smoothed warp times.
  AlignmentOptions chosen = set.manifest.alignment;
  chosen.maxRun = kChosenAlignmentRun;
  chosen.centreWindow = true;
  chosen.smooth = kChosenAlignmentSmooth;
  struct Variant {
    const char* name;
    AlignmentReference reference;
  };
  for (const Variant& v :
       {Variant{"onto the take", AlignmentReference::kTake}, Variant{"per style", AlignmentReference::kStyle},
        Variant{"mean template", AlignmentReference::kMean}}) {
    AlignmentOptions a = chosen;
    a.reference = v.reference;
    const KnownWarpErrors e = knownWarpBuild(set, a, v.name);
    EXPECT_LE(e.max, kKnownWarpFrames) << v.name;
  }
  // The paper's windows (forward) and unsmoothed paths: about a frame and a half off at the walk's first step,
  // where one take is played 1.46 times as fast as the reference.
  AlignmentOptions paper = set.manifest.alignment;
  const KnownWarpErrors p = knownWarpBuild(set, paper, "forward windows, unsmoothed, onto the take");
  EXPECT_GT(p.max, kKnownWarpFrames);
  // Linear normalisation cannot undo the wobbles: the same measure shows it.
  AlignmentOptions linear = set.manifest.alignment;
  linear.method = AlignmentMethod::kLinear;
  const KnownWarpErrors l = knownWarpBuild(set, linear, "linear");
  EXPECT_GT(l.max, 5 * kKnownWarpFrames);
}

}  // namespace
}  // namespace mm
