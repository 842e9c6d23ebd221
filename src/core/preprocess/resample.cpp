#include "core/preprocess/resample.h"

#include <cmath>
#include <string>

#include "core/motion/rotations.h"

namespace mm {

namespace {
constexpr double kSnap = 1e-9;  // source positions this close to a frame are that frame
}

int resampledFrameCount(int frames, double fpsIn, double fpsOut) {
  if (frames <= 0) return 0;
  return static_cast<int>(std::floor((frames - 1) * fpsOut / fpsIn + kSnap)) + 1;
}

ResampleSource resampleSource(int k, int n, double fpsIn, double fpsOut) {
  const double s = k * fpsIn / fpsOut;
  int i = static_cast<int>(std::floor(s));
  double u = s - i;
  if (u > 1.0 - kSnap) ++i, u = 0.0;
  if (u < kSnap) u = 0.0;
  if (i >= n - 1) i = n - 1, u = 0.0;
  return {i, u};
}

Status checkResampleRates(const QuatMotion& clip, double fps) {
  if (!(fps > 0.0) || fps > 10000.0)
    return makeError("frame rate must be in (0, 10000] Hz, got " + std::to_string(fps));
  if (!(clip.fps > 0.0)) return makeError("clip '" + clip.name + "' has no positive frame rate");
  return okStatus();
}

Result<QuatMotion> resample(const QuatMotion& clip, double fps) {
  if (Status st = checkResampleRates(clip, fps); !st) return st.error();
  QuatMotion out;
  out.layout = clip.layout;
  out.name = clip.name;
  out.fps = fps;
  const int n = clip.frameCount();
  const int m = resampledFrameCount(n, clip.fps, fps);
  out.values.resize(m, clip.values.cols());
  const int nc = clip.layout.channelCount();
  for (int k = 0; k < m; ++k) {
    const auto [i, u] = resampleSource(k, n, clip.fps, fps);
    if (u == 0.0) {
      out.values.row(k) = clip.values.row(i);
      continue;
    }
    for (int c = 0; c < nc; ++c) out.values(k, c) = (1.0 - u) * clip.values(i, c) + u * clip.values(i + 1, c);
    for (int r = 0; r < clip.layout.rotationCount(); ++r)
      out.setQuat(k, r, slerpShortest(clip.quat(i, r), clip.quat(i + 1, r), u));
  }
  alignHemispheres(out);
  return out;
}

Result<Motion> resample(const Skeleton& skeleton, const Motion& motion, double fps) {
  Result<QuatMotion> q = toQuatMotion(skeleton, motion);
  if (!q) return q.error();
  Result<QuatMotion> r = resample(*q, fps);
  if (!r) return r.error();
  return toMotion(*r, motion.frameCount() > 0 ? motion.values.row(0).data() : nullptr);
}

}  // namespace mm
