// A hand-made skeleton with the 31 CMU/HDM05 ASF joint names and roughly HDM05 bone lengths (metres), for tests
// of the body model and the physics features without reading files. Root: tx ty tz rx ry rz; every other bone:
// rx ry rz, axis identity; bone offsets are the parent bone's direction * length, as built from an ASF file.
#pragma once

#include <Eigen/Core>
#include <string>

#include "core/motion/skeleton.h"

namespace mm::test {

inline Skeleton asfLikeSkeleton() {
  struct Bone {
    const char* name;
    const char* parent;
    Eigen::Vector3d dir;
    double length;
  };
  const Bone bones[] = {
      {"lhipjoint", "root", {0.57, -0.78, 0.26}, 0.13},
      {"lfemur", "lhipjoint", {0.34, -0.94, 0}, 0.41},
      {"ltibia", "lfemur", {0.34, -0.94, 0}, 0.39},
      {"lfoot", "ltibia", {0.14, -0.38, 0.92}, 0.13},
      {"ltoes", "lfoot", {0, 0, 1}, 0.065},
      {"rhipjoint", "root", {-0.57, -0.78, 0.26}, 0.13},
      {"rfemur", "rhipjoint", {-0.34, -0.94, 0}, 0.41},
      {"rtibia", "rfemur", {-0.34, -0.94, 0}, 0.39},
      {"rfoot", "rtibia", {-0.14, -0.38, 0.92}, 0.13},
      {"rtoes", "rfoot", {0, 0, 1}, 0.065},
      {"lowerback", "root", {0.02, 1, -0.04}, 0.125},
      {"upperback", "lowerback", {0.03, 1, -0.07}, 0.124},
      {"thorax", "upperback", {0.02, 1, -0.06}, 0.125},
      {"lowerneck", "thorax", {-0.12, 0.99, 0.1}, 0.098},
      {"upperneck", "lowerneck", {0.25, 0.96, -0.1}, 0.099},
      {"head", "upperneck", {0.09, 0.99, -0.06}, 0.1},
      {"lclavicle", "thorax", {0.95, 0.24, -0.2}, 0.2},
      {"lhumerus", "lclavicle", {1, 0, 0}, 0.3},
      {"lradius", "lhumerus", {1, 0, 0}, 0.22},
      {"lwrist", "lradius", {1, 0, 0}, 0.085},
      {"lhand", "lwrist", {1, 0, 0}, 0.07},
      {"lfingers", "lhand", {1, 0, 0}, 0.058},
      {"lthumb", "lwrist", {0.7, 0, 0.7}, 0.08},
      {"rclavicle", "thorax", {-0.95, 0.24, -0.2}, 0.2},
      {"rhumerus", "rclavicle", {-1, 0, 0}, 0.3},
      {"rradius", "rhumerus", {-1, 0, 0}, 0.22},
      {"rwrist", "rradius", {-1, 0, 0}, 0.085},
      {"rhand", "rwrist", {-1, 0, 0}, 0.07},
      {"rfingers", "rhand", {-1, 0, 0}, 0.058},
      {"rthumb", "rwrist", {-0.7, 0, 0.7}, 0.08},
  };
  Skeleton s;
  s.name = "asf-like";
  Joint root;
  root.name = "root";
  root.channels = {Channel::kTx, Channel::kTy, Channel::kTz, Channel::kRx, Channel::kRy, Channel::kRz};
  s.joints.push_back(root);
  for (const Bone& b : bones) {
    Joint j;
    j.name = b.name;
    j.parent = s.findJoint(b.parent);
    j.offset = s.joints[static_cast<size_t>(j.parent)].tip;
    j.tip = b.dir.normalized() * b.length;
    j.channels = {Channel::kRx, Channel::kRy, Channel::kRz};
    s.joints.push_back(j);
  }
  s.assignDofIndices();
  return s;
}

}  // namespace mm::test
