#include "core/preprocess/normalize.h"

#include <cmath>
#include <initializer_list>
#include <string_view>
#include <vector>

#include "core/motion/kinematics.h"
#include "core/motion/rotations.h"

namespace mm {

namespace {

int findFirst(const Skeleton& s, std::initializer_list<std::string_view> names) {
  for (std::string_view n : names)
    if (int j = s.findJoint(n); j >= 0) return j;
  return -1;
}

// The hip joints facingDirection takes (-1 where the skeleton has none).
int leftHip(const Skeleton& s) { return findFirst(s, {"lfemur", "LeftUpLeg", "LeftHip", "lhip"}); }
int rightHip(const Skeleton& s) { return findFirst(s, {"rfemur", "RightUpLeg", "RightHip", "rhip"}); }

// The channel values of frame 0, as toMotion gives them without a seed (one frame: no clip-sized conversion), of
// the joints that place the root and the hips (the root and the hips' ancestors); the other angles are left 0,
// since no origin the normalisation reads depends on them.
std::vector<double> firstFrameChannels(const Skeleton& skeleton, const QuatMotion& clip, int left, int right) {
  const QuatLayout& l = clip.layout;
  std::vector<double> row(static_cast<size_t>(l.motionWidth), 0.0);
  for (int c = 0; c < l.channelCount(); ++c)
    row[static_cast<size_t>(l.channelColumns[static_cast<size_t>(c)])] = clip.values(0, c);
  std::vector<bool> needed(skeleton.joints.size(), false);
  if (!needed.empty()) needed[0] = true;
  for (int hip : {left, right})
    for (int j = hip >= 0 ? skeleton.joints[static_cast<size_t>(hip)].parent : -1; j >= 0;
         j = skeleton.joints[static_cast<size_t>(j)].parent)
      needed[static_cast<size_t>(j)] = true;
  for (int r = 0; r < l.rotationCount(); ++r)
    if (needed[static_cast<size_t>(l.rotationJoints[static_cast<size_t>(r)])])
      quaternionToEuler(l.rotations[static_cast<size_t>(r)], clip.quat(0, r), nullptr, row.data());
  return row;
}

Eigen::Vector3d facingOf(const Pose& pose, int left, int right) {
  Eigen::Vector3d forward;
  if (left >= 0 && right >= 0) {
    const Eigen::Vector3d l = pose.origin[static_cast<size_t>(left)] - pose.origin[static_cast<size_t>(right)];
    forward = Eigen::Vector3d(-l.z(), 0.0, l.x());  // l x (0, 1, 0)
  } else {
    forward = pose.rotation[0] * Eigen::Vector3d::UnitZ();
    forward.y() = 0.0;
  }
  const double n = forward.norm();
  return n > 1e-12 ? Eigen::Vector3d(forward / n) : Eigen::Vector3d::UnitZ();
}

}  // namespace

Eigen::Vector3d facingDirection(const Skeleton& skeleton, const double* frame) {
  return facingOf(computePose(skeleton, frame), leftHip(skeleton), rightHip(skeleton));
}

Status transformRoot(const Skeleton& skeleton, QuatMotion& clip, double yaw, const Eigen::Vector3d& shift) {
  const Joint& root = skeleton.joints[0];
  int tcol[3] = {-1, -1, -1};
  for (size_t k = 0; k < root.channels.size(); ++k)
    if (isTranslation(root.channels[k]))
      tcol[channelAxis(root.channels[k])] = clip.layout.channelIndex(root.firstDof + static_cast<int>(k));
  if (tcol[0] < 0 || tcol[1] < 0 || tcol[2] < 0)
    return makeError("root '" + root.name + "' needs the translation channels tx ty tz to be moved or turned");
  const int r = clip.layout.rotationIndex(0);
  if (yaw != 0.0 && r < 0) return makeError("root '" + root.name + "' has no rotation channels to be turned");
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Matrix3d rc = root.rest * root.axis;
  const Eigen::Quaterniond g(Eigen::Matrix3d(rc.transpose() * turn * rc));
  for (int f = 0; f < clip.frameCount(); ++f) {
    double* row = clip.values.row(f).data();
    const Eigen::Vector3d p = root.offset + root.axis * Eigen::Vector3d(row[tcol[0]], row[tcol[1]], row[tcol[2]]);
    const Eigen::Vector3d t = root.axis.transpose() * (turn * p + shift - root.offset);
    for (int a = 0; a < 3; ++a) row[tcol[a]] = t[a];
    if (r >= 0 && yaw != 0.0) clip.setQuat(f, r, (g * clip.quat(f, r)).normalized());
  }
  if (r >= 0) alignHemispheres(clip, r);  // only the root's rotations changed
  return okStatus();
}

Status normalizeRootAndFacing(const Skeleton& skeleton, QuatMotion& clip, const NormalizeOptions& options) {
  if (clip.frameCount() == 0 || (!options.moveToOrigin && !options.turnToFacing)) return okStatus();
  const int left = leftHip(skeleton), right = rightHip(skeleton);
  const std::vector<double> first = firstFrameChannels(skeleton, clip, left, right);
  const Pose pose = computePose(skeleton, first.data());
  const Eigen::Vector3d p0 = pose.origin[0];
  double yaw = 0.0;
  if (options.turnToFacing) {
    const Eigen::Vector3d f = facingOf(pose, left, right);
    yaw = -std::atan2(f.x(), f.z());
  }
  // Turn about the vertical through the root's floor point at frame 0, then move that point to the origin.
  const Eigen::Vector3d c(p0.x(), 0.0, p0.z());
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix();
  const Eigen::Vector3d shift = options.moveToOrigin ? Eigen::Vector3d(-turn * c) : Eigen::Vector3d(c - turn * c);
  return transformRoot(skeleton, clip, yaw, shift);
}

Result<Motion> normalizeRootAndFacing(const Skeleton& skeleton, const Motion& motion, const NormalizeOptions& options) {
  Result<QuatMotion> q = toQuatMotion(skeleton, motion);
  if (!q) return q.error();
  if (Status s = normalizeRootAndFacing(skeleton, *q, options); !s) return s.error();
  return toMotion(*q, motion.frameCount() > 0 ? motion.values.row(0).data() : nullptr);
}

}  // namespace mm
