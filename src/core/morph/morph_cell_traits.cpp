#include "core/morph/detail/morph_cell_traits.h"

#include <algorithm>
#include <cmath>

#include "core/physics/foot_contacts.h"

namespace mm::detail {

std::vector<double> bonesOf(const Skeleton& skeleton) {
  std::vector<double> out;
  for (const Joint& j : skeleton.joints) out.insert(out.end(), j.offset.data(), j.offset.data() + 3);
  for (const Joint& j : skeleton.joints) out.insert(out.end(), j.tip.data(), j.tip.data() + 3);
  return out;
}

Result<CellTraits> cellTraits(const Skeleton& skeleton, const Motion& motion, const std::vector<double>& warp) {
  CellTraits out;
  out.bones = bonesOf(skeleton);
  if (footPoints(skeleton).empty()) return out;
  auto own = detectFootContacts(skeleton, motion);
  if (!own) return own.error();
  const int frames = motion.frameCount();
  for (size_t p = 0; p < own->mask.size(); ++p) {
    std::vector<unsigned char> onTimeline(warp.size(), 0);
    for (size_t t = 0; t < warp.size(); ++t) {
      const int f = std::clamp(static_cast<int>(std::lround(warp[t])), 0, frames - 1);
      onTimeline[t] = own->mask[p][static_cast<size_t>(f)];
    }
    out.contacts.push_back(std::move(onTimeline));
    out.contactY.push_back(own->floor[p] + own->contactHeight[p]);
  }
  return out;
}

}  // namespace mm::detail
