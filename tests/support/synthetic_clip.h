// A small hand-made ASF-like skeleton and a smooth clip on it, for the rotation and preprocessing tests:
// root (tx ty tz rx ry rz), two hips (3 dofs, lfemur at +X), a knee (1 dof, tilted axis frame C), an ankle
// (2 dofs), a spine joint in BVH-like order. Joint angles follow sums of sines; the root walks along a curve.
#pragma once

#include <cmath>
#include <numbers>

#include "core/motion/kinematics.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"

namespace mm::test {

// Appends a joint to a hand-made skeleton (call assignDofIndices when done).
inline void addJoint(Skeleton& s, const char* name, int parent, const Eigen::Vector3d& offset,
                     const Eigen::Vector3d& tip, std::vector<Channel> channels) {
  Joint j;
  j.name = name;
  j.parent = parent;
  j.offset = offset;
  j.tip = tip;
  j.channels = std::move(channels);
  s.joints.push_back(std::move(j));
}

// A root with one translation channel and no feet, and a still clip on it: for "no foot joints" errors.
inline Skeleton stickSkeleton() {
  Skeleton s;
  s.name = "stick";
  addJoint(s, "root", -1, Eigen::Vector3d::Zero(), Eigen::Vector3d::Zero(), {Channel::kTx});
  s.assignDofIndices();
  return s;
}
inline Motion stillClip(int frames, int dofs, double fps = 30.0) {
  Motion m;
  m.fps = fps;
  m.values = RowMatrix::Zero(frames, dofs);
  return m;
}

inline Skeleton syntheticSkeleton() {
  Skeleton s;
  s.name = "synthetic";
  auto add = [&](const char* name, int parent, Eigen::Vector3d offset, Eigen::Vector3d tip, std::vector<Channel> ch) {
    addJoint(s, name, parent, offset, tip, std::move(ch));
  };
  using C = Channel;
  add("root", -1, {0, 0, 0}, {0, 0, 0}, {C::kTx, C::kTy, C::kTz, C::kRx, C::kRy, C::kRz});
  add("lfemur", 0, {0.1, -0.05, 0}, {0, -0.4, 0}, {C::kRx, C::kRy, C::kRz});
  add("ltibia", 1, {0, -0.4, 0}, {0, -0.4, 0}, {C::kRx});
  add("lfoot", 2, {0, -0.4, 0}, {0, 0, 0.15}, {C::kRx, C::kRz});
  add("rfemur", 0, {-0.1, -0.05, 0}, {0, -0.4, 0}, {C::kRz, C::kRx, C::kRy});
  add("spine", 0, {0, 0.1, 0}, {0, 0.5, 0}, {C::kRy, C::kRz, C::kRx});
  s.joints[2].axis = Eigen::AngleAxisd(0.4, Eigen::Vector3d(1, 2, 3).normalized()).toRotationMatrix();
  s.joints[3].axis = Eigen::AngleAxisd(-0.7, Eigen::Vector3d(0, 1, 1).normalized()).toRotationMatrix();
  s.joints[5].axis = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
  s.assignDofIndices();
  return s;
}

// `frames` frames at `fps`; the root turns through `turns` full circles of heading (ry) over the clip.
inline Motion syntheticMotion(const Skeleton& s, int frames, double fps = 120.0, double turns = 0.3) {
  Motion m;
  m.fps = fps;
  m.name = "synthetic";
  m.values.resize(frames, s.dofCount());
  for (int f = 0; f < frames; ++f) {
    const double t = f / fps;
    double* r = m.values.row(f).data();
    r[0] = 0.8 * t + 0.3;
    r[1] = 0.95 + 0.02 * std::sin(7 * t);
    r[2] = 0.2 * std::sin(1.3 * t) - 1.0;
    r[3] = 0.1 * std::sin(2.1 * t);
    r[4] = 0.5 + 2 * std::numbers::pi * turns * t / std::max(1e-9, (frames - 1) / fps);
    r[5] = 0.05 * std::cos(3.0 * t);
    for (int k = 6; k < s.dofCount(); ++k) r[k] = 0.6 * std::sin(1.7 * t + 0.9 * k) + 0.2 * std::cos(4.3 * t + k);
  }
  return m;
}

inline double maxPositionError(const Skeleton& s, const Motion& a, const Motion& b) {
  return (jointTips(s, a) - jointTips(s, b)).cwiseAbs().maxCoeff() +
         (jointOrigins(s, a) - jointOrigins(s, b)).cwiseAbs().maxCoeff();
}

}  // namespace mm::test
