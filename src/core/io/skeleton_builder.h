// RawAsf -> Skeleton (see skeleton.h for the convention).
//
// Joints come depth-first from the root by the hierarchy (parents before children). For bone b with parent p:
// offset = p's direction * length (children of the root: the root position), tip = b's direction * length,
// axis C = rotation of b's `axis` angles in its order (first letter innermost: "XYZ" gives Rz*Ry*Rx), channels
// in dof order. The root's rest rotation is its orientation in the root `axis` order. Lengths become metres with
// lengthToMetres = (1/length unit) * 0.0254 (CMU/HDM05: length 0.45 -> 0.056444); angles become radians.
#pragma once

#include "core/base/error.h"
#include "core/io/asf.h"
#include "core/motion/skeleton.h"

namespace mm {

// Validates `raw` and builds the skeleton.
// Bones and the root position longer than this in metres are refused (a skeleton of mocap units gone wrong, and
// beyond it the writers' unit conversion and norms overflow to infinity).
inline constexpr double kMaxBoneMetres = 1e4;

Result<Skeleton> buildSkeleton(const RawAsf& raw);

}  // namespace mm
