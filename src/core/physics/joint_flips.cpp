#include "core/physics/joint_flips.h"

#include <algorithm>
#include <cmath>

#include "core/motion/kinematics.h"

namespace mm {

JointJumps measureJointJumps(const Skeleton& skeleton, const Motion& motion, double thresholdDegrees,
                             const std::vector<double>* allowed) {
  constexpr double kDeg = 180.0 / 3.14159265358979323846;
  JointJumps out;
  const int joints = skeleton.jointCount();
  out.frames = motion.frameCount();
  out.perJointMax.assign(static_cast<size_t>(joints), 0.0);
  if (motion.frameCount() < 2 || motion.values.cols() != skeleton.dofCount()) return out;
  std::vector<Eigen::Matrix3d> previous(static_cast<size_t>(joints));
  for (int j = 0; j < joints; ++j)
    previous[static_cast<size_t>(j)] = localRotation(skeleton, j, motion.values.row(0).data());
  for (int f = 1; f < motion.frameCount(); ++f) {
    bool flip = false;
    for (int j = 0; j < joints; ++j) {
      const Eigen::Matrix3d r = localRotation(skeleton, j, motion.values.row(f).data());
      const double c = std::clamp(((previous[static_cast<size_t>(j)].transpose() * r).trace() - 1.0) / 2.0, -1.0, 1.0);
      const double jump = std::acos(c) * kDeg;
      previous[static_cast<size_t>(j)] = r;
      double& m = out.perJointMax[static_cast<size_t>(j)];
      m = std::max(m, jump);
      if (jump > out.maxJumpDegrees) {
        out.maxJumpDegrees = jump;
        out.maxJoint = skeleton.joints[static_cast<size_t>(j)].name;
        out.maxFrame = f;
      }
      const double limit = allowed && static_cast<size_t>(j) < allowed->size()
                               ? std::max(thresholdDegrees, (*allowed)[static_cast<size_t>(j)])
                               : thresholdDegrees;
      if (jump > limit) flip = true;
    }
    if (flip) ++out.flipFrames;
  }
  return out;
}

}  // namespace mm
