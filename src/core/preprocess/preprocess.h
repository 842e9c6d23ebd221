// The paper's preprocessing chain (section 4: a) Lee-Shin filter, [b) time alignment: dtw, not here],
// c) normalisation of root position and heading, d) resampling to 30 Hz), run on one clip in that order (with
// filter and resampling both on, the filter runs only at the kept frames and the normalisation after resampling:
// the same result, see filterLeeShinResampled).
// The clip is turned into quaternions once, every chosen step works on that QuatMotion, and the result is
// turned back into the skeleton's channels once, with angles continued from the input's first frame.
#pragma once

#include "core/base/error.h"
#include "core/motion/motion.h"
#include "core/motion/quat_motion.h"
#include "core/motion/skeleton.h"
#include "core/preprocess/lee_shin_filter.h"
#include "core/preprocess/normalize.h"
#include "core/preprocess/resample.h"

namespace mm {

struct PreprocessOptions {
  bool filter = true;
  LeeShinOptions filterOptions;
  bool normalize = true;
  NormalizeOptions normalizeOptions;
  bool resample = true;
  double fps = kDefaultFps;
};

// The chosen steps on a QuatMotion.
Result<QuatMotion> preprocess(const Skeleton& skeleton, QuatMotion clip, const PreprocessOptions& options);

// Motion -> QuatMotion -> steps -> Motion.
Result<Motion> preprocess(const Skeleton& skeleton, const Motion& motion, const PreprocessOptions& options);

}  // namespace mm
