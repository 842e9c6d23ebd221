// The built-in data set, so that a fresh clone without motion data still shows everything: a procedurally
// generated walking skeleton (ASF form, Y up, facing +Z), 2 actors x 2 styles x 2 repetitions. Actors differ by
// bone lengths and pace, styles by step height and arm swing ("walk", "march"), repetitions by a small change of
// amplitude and phase. The clips are written as ASF/AMC files and described by a Manifest built in code, so the
// model is built by the same buildMorphModel as any real data set.
#pragma once

#include <filesystem>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/dataset/manifest.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"

namespace mm::app {

struct WalkParams {
  double boneScale = 1.0;  // limb lengths
  double pace = 1.0;       // cycles per second
  double hipSwing = 0.45;  // radians, hip flexion amplitude
  double kneeLift = 0.9;   // radians, knee flexion in swing
  double armSwing = 0.35;  // radians, shoulder swing amplitude
  double lean = 0.05;      // radians, trunk forward lean
  double phase = 0.0;      // radians
};

inline constexpr double kBuiltinSourceFps = 60.0;
inline constexpr int kBuiltinFrames = 132;  // 2.2 s

// The walker's skeleton for one actor (bone lengths scaled).
Skeleton walkerSkeleton(double boneScale);
// `frames` frames at kBuiltinSourceFps; the root is lifted so the lowest foot touches y = 0.
Motion walkerMotion(const Skeleton& skeleton, const WalkParams& params, int frames = kBuiltinFrames);

struct BuiltinCell {
  std::vector<int> at;  // actor, style, repetition
  WalkParams params;
};

// The natural modes (actor: tall, short; style: walk, march; repetition: 1, 2) and the cells' parameters.
std::vector<NaturalMode> builtinModes();
std::vector<BuiltinCell> builtinCells();

// Writes the ASF and AMC files into `dir` (created) and returns the manifest over them.
Result<Manifest> writeBuiltinDataset(const std::filesystem::path& dir);

// Where the app keeps it: $XDG_CACHE_HOME/modemorph/builtin-walk, else ~/.cache/modemorph/builtin-walk, else a
// folder in the temporary directory.
std::filesystem::path builtinDatasetDir();

}  // namespace mm::app
