#include "core/align/warp.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/motion/rotations.h"

namespace mm {

Result<std::vector<double>> warpTimes(const WarpPath& path, int firstFrames, int secondFrames, Reference reference) {
  if (!isValidPath(path, firstFrames, secondFrames))
    return makeError("warp: the path is not a valid " + std::to_string(firstFrames) + " x " +
                     std::to_string(secondFrames) + " warping path");
  const bool refFirst = reference == Reference::kFirst;
  const int n = refFirst ? firstFrames : secondFrames;
  std::vector<double> sum(static_cast<std::size_t>(n), 0.0), count(static_cast<std::size_t>(n), 0.0);
  for (const PathStep& s : path) {
    const std::size_t r = static_cast<std::size_t>(refFirst ? s.i : s.j);
    sum[r] += refFirst ? s.j : s.i;
    count[r] += 1.0;
  }
  std::vector<double> t(static_cast<std::size_t>(n));
  for (std::size_t r = 0; r < t.size(); ++r) {
    t[r] = sum[r] / count[r];  // a valid path visits every row and column
    if (r > 0) t[r] = std::max(t[r], t[r - 1]);
  }
  return t;
}

std::vector<double> smoothWarpTimes(const std::vector<double>& times, int halfWidth) {
  const int n = static_cast<int>(times.size());
  std::vector<double> out(times.size());
  for (int i = 0; i < n; ++i) {
    const int r = std::max(0, std::min({halfWidth, i, n - 1 - i}));
    double sum = 0.0;
    for (int k = i - r; k <= i + r; ++k) sum += times[static_cast<std::size_t>(k)];
    out[static_cast<std::size_t>(i)] = sum / (2 * r + 1);
    if (i > 0)
      out[static_cast<std::size_t>(i)] =
          std::max(out[static_cast<std::size_t>(i)], out[static_cast<std::size_t>(i - 1)]);
  }
  return out;
}

Result<Motion> sampleMotion(const Skeleton& skeleton, const Motion& motion, const std::vector<double>& times,
                            double fps) {
  const int frames = motion.frameCount();
  if (frames < 1) return makeError("warp: clip '" + motion.name + "' has no frames");
  if (motion.values.cols() != skeleton.dofCount())
    return makeError("warp: clip '" + motion.name + "' has " + std::to_string(motion.values.cols()) +
                     " values a frame, its skeleton " + std::to_string(skeleton.dofCount()));
  std::vector<RotationLayout> slerped;  // joints with 3 rotation channels
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    Result<RotationLayout> l = rotationLayout(skeleton, j);
    if (!l) return l.error();
    if (l->count == 3) slerped.push_back(*l);
  }
  Motion out;
  out.name = motion.name;
  out.fps = fps;
  out.values.resize(static_cast<Eigen::Index>(times.size()), motion.values.cols());
  std::vector<double> lerped(static_cast<std::size_t>(motion.values.cols()));
  for (std::size_t r = 0; r < times.size(); ++r) {
    const double t = times[r];
    if (!(t >= 0.0 && t <= frames - 1))
      return makeError("warp: time " + std::to_string(t) + " outside the clip's frames 0.." +
                       std::to_string(frames - 1));
    const int f0 = std::min(static_cast<int>(std::floor(t)), frames - 1);
    const int f1 = std::min(f0 + 1, frames - 1);
    const double u = t - f0;
    const double* v0 = motion.values.row(f0).data();
    const double* v1 = motion.values.row(f1).data();
    double* dst = out.values.row(static_cast<Eigen::Index>(r)).data();
    for (Eigen::Index c = 0; c < motion.values.cols(); ++c) dst[c] = (1.0 - u) * v0[c] + u * v1[c];
    if (u == 0.0 || f0 == f1) continue;
    // 3-dof joints: slerp, then back to the channels nearest the linearly interpolated angles.
    std::copy(dst, dst + motion.values.cols(), lerped.begin());
    for (const RotationLayout& l : slerped) {
      const Eigen::Quaterniond q = slerpShortest(eulerToQuaternion(l, v0), eulerToQuaternion(l, v1), u);
      quaternionToEuler(l, q, lerped.data(), dst);
    }
  }
  return out;
}

Result<Motion> warpToReference(const Skeleton& skeleton, const Motion& other, const WarpPath& path, int referenceFrames,
                               double referenceFps, Reference reference) {
  const bool refFirst = reference == Reference::kFirst;
  Result<std::vector<double>> t = warpTimes(path, refFirst ? referenceFrames : other.frameCount(),
                                            refFirst ? other.frameCount() : referenceFrames, reference);
  if (!t) return t.error();
  return sampleMotion(skeleton, other, *t, referenceFps);
}

}  // namespace mm
