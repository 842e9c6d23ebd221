// The built skeleton: a parent-index array of joints in topological order (parents before children),
// shared by ASF and BVH sources. Lengths in metres, Y up, angles in radians.
//
// Kinematics (see kinematics.h): joint j rotates about its origin. With R(parent) the parent's world
// rotation, origin(j) = origin(parent) + R(parent) * offset(j), and
//   R(j) = R(parent) * rest(j) * axis(j) * M(j) * axis(j)^-1,
// where M(j) is built from the joint's rotation channels and `axis` is the ASF bone frame C
// (identity for BVH). For an ASF bone, `offset` is the parent bone's direction * length and `tip` its own.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace mm {

// One degree of freedom of a joint. kL changes the bone length (ASF `l` dof).
enum class Channel { kTx, kTy, kTz, kRx, kRy, kRz, kL };

bool isRotation(Channel c);
bool isTranslation(Channel c);
// 0, 1, 2 for x, y, z; -1 for kL.
int channelAxis(Channel c);
// "tx", "ry", "l", ...
std::string_view channelName(Channel c);

// How the rotation channels of a joint compose into M.
//   kFirstInnermost (ASF/AMC): the first listed rotation is applied first: dof "rx ry rz" -> M = Rz*Ry*Rx.
//   kFirstOutermost (BVH):     the first listed rotation is outermost:     "Zrot Yrot Xrot" -> M = Rz*Ry*Rx.
enum class EulerConvention { kFirstInnermost, kFirstOutermost };

struct Joint {
  std::string name;
  int parent = -1;                                     // -1 for the root only
  Eigen::Vector3d offset = Eigen::Vector3d::Zero();    // origin relative to the parent origin, parent frame
  Eigen::Vector3d tip = Eigen::Vector3d::Zero();       // segment end in the joint's own frame (0 = none)
  Eigen::Matrix3d axis = Eigen::Matrix3d::Identity();  // ASF bone frame C
  Eigen::Matrix3d rest = Eigen::Matrix3d::Identity();  // fixed rotation before C (ASF root orientation)
  std::vector<Channel> channels;                       // in the order the values are stored
  int firstDof = 0;                                    // index of the first value in a frame row
  // ASF limits per channel (radians, metres), when given.
  std::vector<std::pair<double, double>> limits;
};

struct Skeleton {
  std::string name;
  std::vector<Joint> joints;  // joints[0] is the root; parent < index for every other joint
  EulerConvention convention = EulerConvention::kFirstInnermost;
  // Factor that turned the source's length unit into metres (ASF: (1/length)*0.0254; BVH: given).
  double lengthToMetres = 1.0;
  // Angle unit of the source ("deg" or "rad"), so writers can reproduce it.
  bool sourceAnglesInDegrees = true;

  int jointCount() const { return static_cast<int>(joints.size()); }
  // Total number of values in one frame (sum of channel counts).
  int dofCount() const;
  // Case-insensitive lookup; -1 when absent.
  int findJoint(std::string_view name) const;
  std::vector<int> children(int joint) const;
  // Recomputes firstDof from the channel lists.
  void assignDofIndices();
};

// Case-insensitive ASCII comparison (bone names are case-insensitive in ASF).
bool iequals(std::string_view a, std::string_view b);

}  // namespace mm
