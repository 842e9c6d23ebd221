// A clip carried as unit quaternions: one row per frame holding
//   [ the non-rotation channels (root tx ty tz, any other translation and `l` dofs), in Motion column order |
//     one quaternion (w x y z) per joint with rotation channels, in joint order ].
// Each quaternion is the joint's M (see rotations.h): q.toRotationMatrix() == channelRotation(...).
// Signs are kept on one hemisphere over time: q_t . q_{t-1} >= 0 for every joint.
//
// Motion -> QuatMotion is exact; QuatMotion -> Motion is exact for 3-dof joints and for 1- and 2-dof joints whose
// quaternion lies in their dof set (otherwise it is projected, see rotations.h), with angles continuous in time.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/motion/motion.h"
#include "core/motion/rotations.h"
#include "core/motion/skeleton.h"

namespace mm {

struct QuatLayout {
  std::vector<int> channelColumns;        // Motion column of each non-rotation value, ascending
  std::vector<int> rotationJoints;        // joints with at least one rotation channel, ascending
  std::vector<RotationLayout> rotations;  // one per rotationJoints entry
  int motionWidth = 0;                    // skeleton.dofCount()

  int channelCount() const { return static_cast<int>(channelColumns.size()); }
  int rotationCount() const { return static_cast<int>(rotationJoints.size()); }
  // Column of the w component of rotation r in a QuatMotion row (x, y, z follow).
  int quatColumn(int r) const { return channelCount() + 4 * r; }
  int width() const { return channelCount() + 4 * rotationCount(); }
  // Index r of a joint in rotationJoints, or -1.
  int rotationIndex(int joint) const;
  // QuatMotion column of Motion column `c` if it is a non-rotation channel, else -1.
  int channelIndex(int motionColumn) const;
};

Result<QuatLayout> quatLayout(const Skeleton& skeleton);
// The same, and fails when `motion` does not have the skeleton's number of values per frame.
Result<QuatLayout> quatLayout(const Skeleton& skeleton, const Motion& motion);

struct QuatMotion {
  QuatLayout layout;
  RowMatrix values;  // frames x layout.width()
  double fps = 120.0;
  std::string name;

  int frameCount() const { return static_cast<int>(values.rows()); }
  double duration() const { return frameCount() > 1 ? (frameCount() - 1) / fps : 0.0; }
  Eigen::Quaterniond quat(int frame, int r) const {
    const double* p = values.row(frame).data() + layout.quatColumn(r);
    return Eigen::Quaterniond(p[0], p[1], p[2], p[3]);
  }
  void setQuat(int frame, int r, const Eigen::Quaterniond& q) {
    double* p = values.row(frame).data() + layout.quatColumn(r);
    p[0] = q.w(), p[1] = q.x(), p[2] = q.y(), p[3] = q.z();
  }
};

// Fails when a joint's rotation layout has no inverse (rotationLayout) or the motion width does not match.
Result<QuatMotion> toQuatMotion(const Skeleton& skeleton, const Motion& motion);

// Back to channel values. `seed` (optional, a Motion row of the same skeleton) is the "previous frame" for
// frame 0, so that the first frame's angles come out nearest to it (e.g. the clip's original first frame).
Motion toMotion(const QuatMotion& quat, const double* seed = nullptr);

// Flips quaternion signs so that q_t . q_{t-1} >= 0 for every joint (q_0 keeps its sign).
void alignHemispheres(QuatMotion& quat);
// The same for rotation r alone.
void alignHemispheres(QuatMotion& quat, int r);

}  // namespace mm
