// A hand-made humanoid for render tests that need no data: 1.75 m tall, BVH-style joints (no ASF axes),
// root translation + rotation, three rotation channels per other joint.
#pragma once

#include <cmath>

#include "core/motion/motion.h"
#include "core/motion/skeleton.h"

namespace mm::render::test {

inline Skeleton handMadeSkeleton() {
  Skeleton s;
  s.name = "handmade";
  s.convention = EulerConvention::kFirstOutermost;
  auto add = [&](const char* name, int parent, Eigen::Vector3d offset, Eigen::Vector3d tip = Eigen::Vector3d::Zero()) {
    Joint j;
    j.name = name;
    j.parent = parent;
    j.offset = offset;
    j.tip = tip;
    if (parent < 0) j.channels = {Channel::kTx, Channel::kTy, Channel::kTz, Channel::kRz, Channel::kRy, Channel::kRx};
    else j.channels = {Channel::kRz, Channel::kRy, Channel::kRx};
    s.joints.push_back(j);
    return s.jointCount() - 1;
  };
  const int root = add("root", -1, {0, 0, 0});
  for (int side = 0; side < 2; ++side) {
    const double x = side == 0 ? 0.09 : -0.09;
    const int hip = add(side == 0 ? "lfemur" : "rfemur", root, {x, -0.05, 0});
    const int knee = add(side == 0 ? "ltibia" : "rtibia", hip, {0, -0.43, 0});
    const int ankle = add(side == 0 ? "lfoot" : "rfoot", knee, {0, -0.42, 0});
    add(side == 0 ? "ltoes" : "rtoes", ankle, {0, -0.05, 0.10}, {0, 0, 0.06});
  }
  const int spine = add("lowerback", root, {0, 0.10, 0});
  const int chest = add("thorax", spine, {0, 0.25, 0});
  const int neck = add("lowerneck", chest, {0, 0.22, 0});
  add("head", neck, {0, 0.08, 0}, {0, 0.20, 0});
  for (int side = 0; side < 2; ++side) {
    const double x = side == 0 ? 1.0 : -1.0;
    const int clav = add(side == 0 ? "lclavicle" : "rclavicle", chest, {0.0, 0.17, 0});
    const int shoulder = add(side == 0 ? "lhumerus" : "rhumerus", clav, {x * 0.18, 0.0, 0});
    const int elbow = add(side == 0 ? "lradius" : "rradius", shoulder, {x * 0.29, 0, 0});
    add(side == 0 ? "lhand" : "rhand", elbow, {x * 0.25, 0, 0}, {x * 0.08, 0, 0});
  }
  s.assignDofIndices();
  return s;
}

// A short clip: arms down, the legs swinging as in a walk, the root moving forward along +z.
inline Motion handMadeWalk(const Skeleton& s, int frames = 40) {
  Motion m;
  m.fps = 30;
  m.name = "handmade_walk";
  m.values = RowMatrix::Zero(frames, s.dofCount());
  auto rot = [&](const char* joint, int axisSlot, int f, double radians) {
    const Joint& j = s.joints[static_cast<size_t>(s.findJoint(joint))];
    m.values(f, j.firstDof + axisSlot) = radians;  // slots: 0 = z, 1 = y, 2 = x
  };
  for (int f = 0; f < frames; ++f) {
    const double phase = 2.0 * M_PI * f / 20.0;
    m.values(f, 0) = 0.0;
    m.values(f, 1) = 0.95;
    m.values(f, 2) = 0.035 * f;
    rot("lfemur", 2, f, -0.45 * std::sin(phase));
    rot("rfemur", 2, f, 0.45 * std::sin(phase));
    rot("ltibia", 2, f, 0.5 * std::max(0.0, std::cos(phase)));
    rot("rtibia", 2, f, 0.5 * std::max(0.0, -std::cos(phase)));
    rot("lhumerus", 0, f, -1.25);
    rot("rhumerus", 0, f, 1.25);
    rot("lhumerus", 1, f, 0.3 * std::sin(phase));
    rot("rhumerus", 1, f, 0.3 * std::sin(phase));
    rot("lradius", 1, f, 0.3);
    rot("rradius", 1, f, -0.3);
  }
  return m;
}

}  // namespace mm::render::test
