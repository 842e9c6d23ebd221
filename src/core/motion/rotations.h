// Per-joint conversions between Euler rotation channels and unit quaternions.
//
// Which rotation the quaternion holds: q is the quaternion of M(j), the rotation built from the joint's
// rotation channels in the bone's axis frame C, exactly what kinematics.h channelRotation returns
// (q.toRotationMatrix() == channelRotation). The joint's rotation relative to its parent is then
// rest * C * q * C^-1 (localRotation). C and rest are constant per joint, so slerp, the Lee-Shin filter and
// any blending commute with the conjugation: working on M is the same as working on the local rotation.
//
// Composition order follows Skeleton::convention. RotationLayout lists the rotation channels outermost
// first: for ASF (kFirstInnermost) "dof rx ry rz" is M = Rz*Ry*Rx, i.e. layout axes {z, y, x}; for BVH
// (kFirstOutermost) "Zrot Yrot Xrot" is M = Rz*Ry*Rx, layout axes {z, y, x} as well.
//
// Back to channels (quaternionToEuler):
//   3 dofs, outer axis i, middle j, inner k (i != j, j != k; i == k "proper Euler" allowed): closed form.
//     The outer angle a solves (M e_k) . (R_i(a) e_j) = 0, which has two solutions a and a + pi: these are
//     the two Euler solutions. For each, b and c follow exactly from R_i(a)^T M = R_j(b) R_k(c).
//     Gimbal lock (M e_k parallel to e_i within 1e-12): a is free; the previous frame's a is kept (0 without
//     one) and b, c absorb the rest, so the pose stays exact.
//   2 dofs, outer i, inner j (i != j): least squares in the quaternion metric. <q, q_i(a) q_j(b)> is the
//     bilinear form x^T B y with x = (cos a/2, sin a/2), y = (cos b/2, sin b/2) and
//     B = [[w, q_j], [q_i, s q_u]] (u the third axis, e_i x e_j = s e_u), so the best (a, b) comes from the
//     top singular vectors of B: the globally closest 2-dof rotation to q. Exact when q is representable.
//   1 dof about axis k: the twist of the swing-twist decomposition, a = 2 atan2(q_k, w), which is also the
//     least-squares projection onto rotations about k.
// Continuity: every angle is moved by a multiple of 2 pi to lie nearest the previous frame's angle, and of
// the two 3-dof solutions the one nearest the previous frame (sum of squared differences) is taken. Without
// a previous frame, angles are wrapped to (-pi, pi] and the solution with the smaller sum of squares wins.
#pragma once

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <array>

#include "core/base/error.h"
#include "core/motion/skeleton.h"

namespace mm {

// The rotation channels of one joint.
struct RotationLayout {
  int count = 0;                // 0..3 rotation channels
  std::array<int, 3> axis{};    // axis (0 x, 1 y, 2 z) of each rotation, outermost first
  std::array<int, 3> column{};  // column of that rotation's value in a frame row, same order
};

// Fails (naming the joint) when two successive rotations share an axis (e.g. "rx rx") or there are more than
// three rotation channels: such layouts have no well-defined inverse.
Result<RotationLayout> rotationLayout(const Skeleton& skeleton, int joint);

// M as a unit quaternion from the angles frame[column[k]].
Eigen::Quaterniond eulerToQuaternion(const RotationLayout& layout, const double* frame);

// Writes frame[column[k]] so that the rotation equals q (or its projection onto the joint's dofs, above).
// `previous` is the previous frame row in the same layout (its angles guide continuity) or nullptr.
void quaternionToEuler(const RotationLayout& layout, const Eigen::Quaterniond& q, const double* previous,
                       double* frame);

// Unit-quaternion maps with the half-angle convention: exp(v) = (cos|v|, sin|v| v/|v|), so log(q) is half
// the rotation vector. logMap takes the shorter arc (it flips q to w >= 0 first).
Eigen::Vector3d logMap(const Eigen::Quaterniond& q);
Eigen::Quaterniond expMap(const Eigen::Vector3d& v);

// Spherical interpolation along the shorter arc, t in [0, 1]; exact at t = 0 and t = 1.
Eigen::Quaterniond slerpShortest(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b, double t);

// Angle between two rotations in radians, in [0, pi].
double rotationAngle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b);

// sin x and cos x within a few 1e-16 for |x| < 1e6 (Cody-Waite reduction, Taylor series; std::sin and std::cos
// beyond). The arithmetic of the lane kernels' sinCosKernel (simd/lane_math.h), so the one-frame and the batch
// conversions give the same bits.
void sinCos(double x, double& s, double& c);

// x + 2 pi k closest to `reference`.
double unwrapNear(double x, double reference);

}  // namespace mm
