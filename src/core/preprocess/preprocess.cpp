#include "core/preprocess/preprocess.h"

namespace mm {

Result<QuatMotion> preprocess(const Skeleton& skeleton, QuatMotion clip, const PreprocessOptions& options) {
  if (options.filter && options.resample) {
    // Filter only the frames the resampling keeps, then normalise the (fewer) output frames: the same clip, since
    // the normalisation is one rigid motion of every frame, decided at frame 0 (copied by the resampling).
    Result<QuatMotion> r = filterLeeShinResampled(std::move(clip), options.filterOptions, options.fps);
    if (!r) return r.error();
    if (options.normalize)
      if (Status s = normalizeRootAndFacing(skeleton, *r, options.normalizeOptions); !s) return s.error();
    return r;
  }
  if (options.filter)
    if (Status s = filterLeeShin(clip, options.filterOptions); !s) return s.error();
  if (options.normalize)
    if (Status s = normalizeRootAndFacing(skeleton, clip, options.normalizeOptions); !s) return s.error();
  if (options.resample) return resample(clip, options.fps);
  return clip;
}

Result<Motion> preprocess(const Skeleton& skeleton, const Motion& motion, const PreprocessOptions& options) {
  const double* seed = motion.frameCount() > 0 ? motion.values.row(0).data() : nullptr;
  if (options.filter && options.resample) {
    // The same as below without holding the clip at its own rate as quaternions (see filterLeeShinResampled).
    Result<QuatMotion> r = filterLeeShinResampled(skeleton, motion, options.filterOptions, options.fps);
    if (!r) return r.error();
    if (options.normalize)
      if (Status s = normalizeRootAndFacing(skeleton, *r, options.normalizeOptions); !s) return s.error();
    return toMotion(*r, seed);
  }
  Result<QuatMotion> q = toQuatMotion(skeleton, motion);
  if (!q) return q.error();
  Result<QuatMotion> out = preprocess(skeleton, std::move(*q), options);
  if (!out) return out.error();
  return toMotion(*out, seed);
}

}  // namespace mm
