// Conversion between an ASF-form skeleton (ASF Euler convention, bone frames C, root orientation) and a BVH-form
// skeleton (BVH convention, identity frames), keeping every joint's world position and rotation.
//
// asfToBvh: one BVH joint per ASF joint with the same name, parent, offset (the parent bone's vector) and tip (the
//   End Site of a leaf). Each BVH joint frame is the ASF joint's world frame, so its BVH rotation is the ASF local
//   rotation rest * C * M * C^-1, written as Zrotation Yrotation Xrotation (for a bone with C = I and dof rx ry rz
//   these are the AMC's own numbers). A joint gets rotation channels only when it has rotation dofs or a rest
//   rotation: a dof-less bone's local rotation is C * I * C^-1 = I in every frame, so it gets `CHANNELS 0`.
//   Translation dofs, and the `l` dof of a parent (which moves the children at its tip), become position channels.
//   Not representable: an `l` dof on a leaf bone lengthens its End Site, which BVH keeps fixed (CMU/HDM05 have none).
// bvhToAsf: the reverse, an ASF-shaped skeleton (writeAsf can write it) with identity bone frames whose 3-rotation
//   joints get dofs rx ry rz (values re-expressed by decomposing the BVH rotation as Rz * Ry * Rx); 1- and
//   2-rotation joints keep their axes, in the reversed order (which composes to the same matrix under the ASF
//   convention). Translations stay tx ty tz. The root gets TX TY TZ RX RY RZ with its OFFSET folded into TX TY TZ.
//   ASF bones chain tip to origin, so a BVH joint that does not start at its parent's segment end (or, below the
//   root, at the common start of the root's children) hangs from an inserted dof-less bone `<name>_link` (in
//   16_15.bvh: lfemur_link and rfemur_link, which are the ASF's lhipjoint and rhipjoint). Names with blanks, commas
//   or parentheses get '_' instead.
#pragma once

#include <array>

#include "core/base/error.h"
#include "core/io/bvh.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"

namespace mm {

Result<Clip> asfToBvh(const Skeleton& asf, const Motion& motion);
Result<Clip> bvhToAsf(const Skeleton& bvh, const Motion& motion);

// Euler angles (radians) of `r` = R_a0(x) * R_a1(y) * R_a2(z) for three distinct axes (0, 1, 2 = x, y, z),
// outermost first; the middle angle in [-pi/2, pi/2]. At gimbal lock the last angle is 0.
Eigen::Vector3d eulerAngles(const Eigen::Matrix3d& r, const std::array<int, 3>& axes);

}  // namespace mm
