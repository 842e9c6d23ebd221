#include "core/warp.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <string>

#include "core/kinematics.h"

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

namespace {

double wrapNear(double angle, double near) {
  return angle + 2.0 * M_PI * std::round((near - angle) / (2.0 * M_PI));
}

struct RotationChannels {
  int count = 0;
  int index[3] = {0, 0, 0};  // positions within the joint's channel list
  int axis[3] = {0, 0, 0};
};

RotationChannels rotationChannels(const Joint& j) {
  RotationChannels rc;
  for (std::size_t k = 0; k < j.channels.size(); ++k)
    if (isRotation(j.channels[k]) && rc.count < 3) {
      rc.index[rc.count] = static_cast<int>(k);
      rc.axis[rc.count] = channelAxis(j.channels[k]);
      ++rc.count;
    }
  return rc;
}

}  // namespace

Eigen::Vector3d eulerFromRotation(const Skeleton& skeleton, int joint, const Eigen::Matrix3d& m,
                                  const Eigen::Vector3d& near) {
  const RotationChannels rc = rotationChannels(skeleton.joints[static_cast<std::size_t>(joint)]);
  const bool innermost = skeleton.convention == EulerConvention::kFirstInnermost;
  // Outer-to-inner axis order of the product M = R(o0) R(o1) R(o2).
  const int o0 = innermost ? rc.axis[2] : rc.axis[0], o1 = rc.axis[1], o2 = innermost ? rc.axis[0] : rc.axis[2];
  const Eigen::Vector3d e = m.eulerAngles(o0, o1, o2);
  const bool proper = o0 == o2;
  const Eigen::Vector3d alt(e[0] + M_PI, proper ? -e[1] : M_PI - e[1], e[2] + M_PI);
  Eigen::Vector3d best = e;
  double bestDist = -1.0;
  const Eigen::Vector3d nearOuter = innermost ? Eigen::Vector3d(near[2], near[1], near[0]) : near;
  for (const Eigen::Vector3d& cand : {e, alt}) {
    const Eigen::Matrix3d rebuilt = axisRotation(o0, cand[0]) * axisRotation(o1, cand[1]) * axisRotation(o2, cand[2]);
    if ((rebuilt - m).norm() > 1e-6) continue;
    Eigen::Vector3d w;
    for (int k = 0; k < 3; ++k) w[k] = wrapNear(cand[k], nearOuter[k]);
    const double d = (w - nearOuter).squaredNorm();
    if (bestDist < 0.0 || d < bestDist) {
      bestDist = d;
      best = w;
    }
  }
  return innermost ? Eigen::Vector3d(best[2], best[1], best[0]) : best;
}

Result<Motion> sampleMotion(const Skeleton& skeleton, const Motion& motion, const std::vector<double>& times,
                            double fps) {
  const int frames = motion.frameCount();
  if (frames < 1) return makeError("warp: clip '" + motion.name + "' has no frames");
  if (motion.values.cols() != skeleton.dofCount())
    return makeError("warp: clip '" + motion.name + "' has " + std::to_string(motion.values.cols()) +
                     " values a frame, its skeleton " + std::to_string(skeleton.dofCount()));
  Motion out;
  out.name = motion.name;
  out.fps = fps;
  out.values.resize(static_cast<Eigen::Index>(times.size()), motion.values.cols());
  std::vector<RotationChannels> rcs;
  for (const Joint& j : skeleton.joints) rcs.push_back(rotationChannels(j));
  for (std::size_t r = 0; r < times.size(); ++r) {
    const double t = times[r];
    if (!(t >= 0.0 && t <= frames - 1))
      return makeError("warp: time " + std::to_string(t) + " outside the clip's frames 0.." + std::to_string(frames - 1));
    const int f0 = std::min(static_cast<int>(std::floor(t)), frames - 1);
    const int f1 = std::min(f0 + 1, frames - 1);
    const double u = t - f0;
    const double* v0 = motion.values.row(f0).data();
    const double* v1 = motion.values.row(f1).data();
    double* dst = out.values.row(static_cast<Eigen::Index>(r)).data();
    for (Eigen::Index c = 0; c < motion.values.cols(); ++c) dst[c] = (1.0 - u) * v0[c] + u * v1[c];
    if (u == 0.0) continue;
    for (int j = 0; j < skeleton.jointCount(); ++j) {
      const RotationChannels& rc = rcs[static_cast<std::size_t>(j)];
      if (rc.count != 3) continue;
      const Joint& joint = skeleton.joints[static_cast<std::size_t>(j)];
      const Eigen::Quaterniond q0(channelRotation(skeleton, j, v0));
      const Eigen::Quaterniond q1(channelRotation(skeleton, j, v1));
      const Eigen::Matrix3d m = q0.slerp(u, q1).toRotationMatrix();
      Eigen::Vector3d near;
      for (int k = 0; k < 3; ++k) near[k] = dst[joint.firstDof + rc.index[k]];
      const Eigen::Vector3d e = eulerFromRotation(skeleton, j, m, near);
      for (int k = 0; k < 3; ++k) dst[joint.firstDof + rc.index[k]] = e[k];
    }
  }
  return out;
}

Result<Motion> warpToReference(const Skeleton& skeleton, const Motion& other, const WarpPath& path,
                               int referenceFrames, double referenceFps, Reference reference) {
  const bool refFirst = reference == Reference::kFirst;
  Result<std::vector<double>> t = warpTimes(path, refFirst ? referenceFrames : other.frameCount(),
                                            refFirst ? other.frameCount() : referenceFrames, reference);
  if (!t) return t.error();
  return sampleMotion(skeleton, other, *t, referenceFps);
}

}  // namespace mm
