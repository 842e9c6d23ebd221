// A clip: one row of channel values per frame, laid out by a Skeleton (Joint::firstDof, Joint::channels).
// Angles in radians, translations in metres, `l` dofs in metres.
#pragma once

#include <Eigen/Core>
#include <string>

namespace mm {

using RowMatrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

struct Motion {
  RowMatrix values;    // frames x skeleton.dofCount()
  double fps = 120.0;  // frames per second
  std::string name;    // usually the file stem

  int frameCount() const { return static_cast<int>(values.rows()); }
  double duration() const { return frameCount() > 1 ? (frameCount() - 1) / fps : 0.0; }
};

}  // namespace mm
