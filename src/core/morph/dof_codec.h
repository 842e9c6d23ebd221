// How a clip becomes the DOF values of the data tensor and back (see morph_model.h for the units):
//   Euler:      every channel value; rotations in degrees, translations and `l` dofs in centimetres.
//   Quaternion: the non-rotation channels in centimetres, then per rotating joint the quaternion (w x y z) of its
//               M scaled by 360/pi, so that a rotation of one degree moves the components by about one.
// Decoding a quaternion block renormalises each joint (synthesised values are not unit length) and converts back
// to the skeleton's channels with angles continued from a seed frame.
#pragma once

#include <Eigen/Core>
#include <vector>

#include "core/base/error.h"
#include "core/dataset/manifest.h"
#include "core/motion/motion.h"
#include "core/motion/quat_motion.h"
#include "core/motion/skeleton.h"

namespace mm {

inline constexpr double kCentimetresPerMetre = 100.0;
inline constexpr double kQuaternionScale = 360.0 / 3.14159265358979323846;

class DofCodec {
 public:
  static Result<DofCodec> make(const Skeleton& skeleton, Representation representation);

  Representation representation() const { return representation_; }
  int width() const { return width_; }  // DOF values per frame
  // DOF names for tables and plots ("lfemur.rx", "lfemur.q.w", "root.tx").
  const std::vector<std::string>& names() const { return names_; }

  // frames x width(), column-major (one tensor cell). `hemisphere` (optional, width() values of a reference
  // frame 0) flips each joint's quaternion sequence onto the reference's hemisphere.
  Result<Eigen::MatrixXd> encode(const Motion& motion, const Eigen::VectorXd* hemisphere = nullptr) const;
  // Back to channel values at `fps`; `seed` (optional Motion row) guides the first frame's angles.
  Motion decode(const Eigen::MatrixXd& values, double fps, const double* seed = nullptr) const;

  // Columns of a Motion row that are rotation channels (compared in degrees by the paper's error E).
  const std::vector<int>& rotationColumns() const { return rotationColumns_; }

 private:
  Representation representation_ = Representation::kEuler;
  Skeleton skeleton_;
  QuatLayout quat_;
  int width_ = 0;
  std::vector<std::string> names_;
  std::vector<int> rotationColumns_;
  std::vector<bool> columnIsRotation_;  // per Motion column
};

// True when two skeletons store the same channels in the same order (same joint names and channel lists).
bool sameChannelLayout(const Skeleton& a, const Skeleton& b);

}  // namespace mm
