// What forward kinematics needs of a joint besides the frame, planned once per clip: shared by the per-frame pose
// (kinematics.cpp) and the batch over frames of the physics features (physics/detail/body_batch.h). Internal to
// the core (mm::detail).
#pragma once

#include <Eigen/Core>
#include <array>

#include "core/motion/skeleton.h"

namespace mm::detail {

inline Eigen::Vector3d unitOrZero(const Eigen::Vector3d& v) {
  const double n = v.norm();
  return n > 0.0 ? Eigen::Vector3d(v / n) : Eigen::Vector3d::Zero();
}

// rest * C and the columns of the joint's channels.
inline constexpr int kPlannedRotations = 6;  // more rotation channels on one joint (a strange file): read from it

struct JointPlan {
  Eigen::Matrix3d restAxis;
  int rotations = 0;                                                    // -1: more than kPlannedRotations
  std::array<int, kPlannedRotations> rotationAxis{}, rotationColumn{};  // in the order they multiply (poseJoint)
  std::array<int, 3> translationColumn{-1, -1, -1};  // per axis x, y, z (the last such channel), or -1
  int lengthColumn = -1;                             // the first `l` channel, or -1
};

inline JointPlan planJoint(const Skeleton& skeleton, const Joint& j) {
  JointPlan plan;
  plan.restAxis.noalias() = j.rest * j.axis;
  const int nc = static_cast<int>(j.channels.size());
  for (int k = 0; k < nc; ++k) {
    const Channel c = j.channels[static_cast<size_t>(k)];
    if (isTranslation(c)) plan.translationColumn[static_cast<size_t>(channelAxis(c))] = j.firstDof + k;
    else if (c == Channel::kL && plan.lengthColumn < 0) plan.lengthColumn = j.firstDof + k;
  }
  // M = R_last ... R_first (first channel innermost, ASF) or R_first ... R_last (BVH), applied left to right.
  const bool firstInnermost = skeleton.convention == EulerConvention::kFirstInnermost;
  for (int s = 0; s < nc; ++s) {
    const int k = firstInnermost ? nc - 1 - s : s;
    const Channel c = j.channels[static_cast<size_t>(k)];
    if (!isRotation(c) || plan.rotations < 0) continue;
    if (plan.rotations == kPlannedRotations) {
      plan.rotations = -1;
      continue;
    }
    plan.rotationAxis[static_cast<size_t>(plan.rotations)] = channelAxis(c);
    plan.rotationColumn[static_cast<size_t>(plan.rotations)] = j.firstDof + k;
    ++plan.rotations;
  }
  return plan;
}

inline double valueAt(const double* frame, int column) { return column >= 0 ? frame[column] : 0.0; }

}  // namespace mm::detail
