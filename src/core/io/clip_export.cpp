#include "core/io/clip_export.h"

#include "core/io/bvh.h"
#include "core/io/bvh_convert.h"
#include "core/io/clip_io.h"

namespace mm {

Status exportClip(const std::filesystem::path& path, const Skeleton& skeleton, const Motion& motion,
                  const WriteOptions& options, const std::filesystem::path& asfPath) {
  const std::string ext = lowerExtension(path);
  const bool asfForm = skeleton.convention == EulerConvention::kFirstInnermost;
  if (ext == ".bvh") {
    if (!asfForm) return saveBvh(path, skeleton, motion, {}, options);
    auto b = asfToBvh(skeleton, motion);
    if (!b) return makeError(path.string(), 0, 0, "cannot convert to BVH: " + b.error().message);
    return saveBvh(path, b->skeleton, b->motion, {}, options);
  }
  if (ext != ".amc") return makeError(path.string(), 0, 0, "unknown output type '" + ext + "': expected .amc or .bvh");
  const Skeleton* sk = &skeleton;
  const Motion* m = &motion;
  Clip converted;
  if (!asfForm) {
    auto a = bvhToAsf(skeleton, motion);
    if (!a) return makeError(path.string(), 0, 0, "cannot convert to AMC: " + a.error().message);
    converted = std::move(*a);
    sk = &converted.skeleton;
    m = &converted.motion;
  }
  if (Status s = saveAmc(path, *sk, *m, options); !s) return s;
  if (!asfPath.empty()) return saveAsf(asfPath, *sk, options);
  return okStatus();
}

}  // namespace mm
