// Resampling a clip to another frame rate (the paper's step d: 30 Hz).
//
// Output frame k sits at time t_k = k / fps; its count is floor(duration * fps) + 1 (duration = (n-1) / fps_in,
// with a 1e-9 tolerance so that 120 -> 30 of 121 frames gives 31). Source position s = k * fps_in / fps,
// i = floor(s), u = s - i: rotations are slerped between q_i and q_{i+1} (shorter arc), non-rotation channels
// interpolated linearly. When u is within 1e-9 of an integer the source frame is copied exactly, so an integer
// ratio (120 -> 30) gives exactly every 4th frame.
#pragma once

#include "core/base/error.h"
#include "core/motion/motion.h"
#include "core/motion/quat_motion.h"
#include "core/motion/skeleton.h"

namespace mm {

inline constexpr double kDefaultFps = 30.0;

// Frames of a clip of `frames` frames at `fpsIn` resampled to `fpsOut`.
int resampledFrameCount(int frames, double fpsIn, double fpsOut);

// Where output frame k of a clip of `frames` frames at `fpsIn` resampled to `fpsOut` reads: between source frames
// i and i + 1 at fraction u (u == 0: frame i exactly). Snapped as described above.
struct ResampleSource {
  int i = 0;
  double u = 0.0;
};
ResampleSource resampleSource(int k, int frames, double fpsIn, double fpsOut);

// The checks of resample: an empty Status or the error resample gives.
Status checkResampleRates(const QuatMotion& clip, double fps);

// Fails for fps <= 0 or above 10000, or a non-positive source rate.
Result<QuatMotion> resample(const QuatMotion& clip, double fps);

// Motion -> QuatMotion -> resample -> Motion (angles continued from the input's first frame).
Result<Motion> resample(const Skeleton& skeleton, const Motion& motion, double fps = kDefaultFps);

}  // namespace mm
