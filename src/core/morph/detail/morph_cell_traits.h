// Per cell of a model, what synthesis needs beyond the tensor (core/morph/clip_synthesis.h): the foot contacts of
// the cell's own preprocessed clip carried onto the reference timeline through its warp, the height each foot point
// stood at, and the bones of its skeleton. Computed by the model build, saved in the model file.
#pragma once

#include <vector>

#include "core/base/error.h"
#include "core/motion/motion.h"
#include "core/motion/skeleton.h"
#include "core/physics/foot_skating.h"

namespace mm::detail {

struct CellTraits {
  ContactMask contacts;          // per foot point, per timeline frame
  std::vector<double> contactY;  // per foot point: world y where it stood (floor + mean contact height)
  std::vector<double> bones;     // per joint the offset (x y z), then per joint the tip (metres)
};

// `warp`: per timeline frame, the frame of `motion` shown there (MorphModel::cellWarpTimes). A skeleton without
// foot joints gives no contacts (empty mask), not an error.
Result<CellTraits> cellTraits(const Skeleton& skeleton, const Motion& motion, const std::vector<double>& warp);

// Per joint the offset (x y z), then per joint the tip: 6 numbers a joint.
std::vector<double> bonesOf(const Skeleton& skeleton);

}  // namespace mm::detail
