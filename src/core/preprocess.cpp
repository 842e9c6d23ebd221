#include "core/preprocess.h"

namespace mm {

Result<QuatMotion> preprocess(const Skeleton& skeleton, QuatMotion clip, const PreprocessOptions& options) {
  if (options.filter)
    if (Status s = filterLeeShin(clip, options.filterOptions); !s) return s.error();
  if (options.normalize)
    if (Status s = normalizeRootAndFacing(skeleton, clip, options.normalizeOptions); !s) return s.error();
  if (options.resample) return resample(clip, options.fps);
  return clip;
}

Result<Motion> preprocess(const Skeleton& skeleton, const Motion& motion, const PreprocessOptions& options) {
  Result<QuatMotion> q = toQuatMotion(skeleton, motion);
  if (!q) return q.error();
  Result<QuatMotion> out = preprocess(skeleton, std::move(*q), options);
  if (!out) return out.error();
  return toMotion(*out, motion.frameCount() > 0 ? motion.values.row(0).data() : nullptr);
}

}  // namespace mm
