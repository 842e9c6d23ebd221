#include "app/shared/blend_cells.h"

#include <algorithm>
#include <cmath>
#include <utility>

#include "render/scene_builder.h"

namespace mm::app {

std::vector<int> blendedCells(const MorphModel& model, const std::vector<Eigen::VectorXd>& weights) {
  // Cells are the model's linear indices (mode 0 fastest), as alignedClip and cellSkeleton take them; the
  // manifest may list its cells in any order.
  const Manifest& man = model.manifest();
  std::vector<std::pair<double, int>> found;
  for (const ManifestCell& mc : man.cells) {
    const long c = man.linearIndex(mc.at);
    if (c < 0 || c >= model.cellCount()) continue;
    double w = 1.0;
    for (size_t m = 0; m < weights.size() && m < mc.at.size(); ++m) w *= weights[m][mc.at[m]];
    if (std::abs(w) > 1e-9) found.emplace_back(-std::abs(w), static_cast<int>(c));
  }
  std::stable_sort(found.begin(), found.end());
  std::vector<int> out;
  for (const auto& [w, c] : found) out.push_back(c);
  return out;
}

std::string cellName(const MorphModel& model, int cell) {
  const Manifest& man = model.manifest();
  for (const ManifestCell& mc : man.cells) {
    if (man.linearIndex(mc.at) != cell) continue;
    std::string out;
    for (size_t m = 0; m < mc.at.size() && m < man.modes.size(); ++m) {
      if (!out.empty()) out += " ";
      out += man.modes[m].labels[static_cast<size_t>(mc.at[m])];
    }
    return out;
  }
  return "?";
}

glm::vec3 originalColour(int k) {
  static constexpr glm::vec3 kColours[] = {render::kRed,   render::kOrange,       render::kBlue,
                                           render::kGreen, {0.62f, 0.35f, 0.75f}, render::kGrey};
  return kColours[static_cast<size_t>(k) % (sizeof(kColours) / sizeof(kColours[0]))];
}

}  // namespace mm::app
