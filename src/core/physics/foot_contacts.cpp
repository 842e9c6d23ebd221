#include "core/physics/foot_contacts.h"

#include <algorithm>
#include <cmath>

#include "core/motion/kinematics.h"

namespace mm {

void cleanContactRuns(std::vector<unsigned char>& mask, int minSpan, int maxGap) {
  const int n = static_cast<int>(mask.size());
  for (int f = 0; f < n;) {  // short runs out
    if (!mask[static_cast<size_t>(f)]) {
      ++f;
      continue;
    }
    int e = f;
    while (e < n && mask[static_cast<size_t>(e)]) ++e;
    if (e - f < minSpan) std::fill(mask.begin() + f, mask.begin() + e, 0);
    f = e;
  }
  int lastEnd = -1;          // one past the last run seen
  for (int f = 0; f < n;) {  // short gaps between runs filled
    if (!mask[static_cast<size_t>(f)]) {
      ++f;
      continue;
    }
    if (lastEnd >= 0 && f - lastEnd <= maxGap) std::fill(mask.begin() + lastEnd, mask.begin() + f, 1);
    int e = f;
    while (e < n && mask[static_cast<size_t>(e)]) ++e;
    lastEnd = e;
    f = e;
  }
}

Result<FootContacts> detectFootContacts(const Skeleton& skeleton, const Motion& motion, const FootContactOptions& o) {
  if (motion.frameCount() < 2) return makeError("foot contacts need at least 2 frames");
  if (!(motion.fps > 0.0) || !std::isfinite(motion.fps)) return makeError("foot contacts need a positive frame rate");
  if (!(o.enterHeightMetres >= 0.0) || !(o.exitHeightMetres >= o.enterHeightMetres) || !(o.enterSpeed >= 0.0) ||
      !(o.exitSpeed >= o.enterSpeed) || !(o.minSpanSeconds >= 0.0) || !(o.maxGapSeconds >= 0.0))
    return makeError("foot contacts: thresholds must be >= 0 and each exit threshold at least its enter threshold");
  if (motion.values.cols() != skeleton.dofCount())
    return makeError("foot contacts: the clip has " + std::to_string(motion.values.cols()) +
                     " values per frame, the skeleton " + std::to_string(skeleton.dofCount()));
  const std::vector<FootPoint> points = footPoints(skeleton);
  if (points.empty())
    return makeError("foot contacts: the skeleton '" + skeleton.name + "' has no foot joints (lfoot, ltoes, ...)");
  const int n = motion.frameCount();
  const int minSpan = static_cast<int>(std::lround(o.minSpanSeconds * motion.fps));
  const int maxGap = static_cast<int>(std::lround(o.maxGapSeconds * motion.fps));
  const Eigen::MatrixXd origins = jointOrigins(skeleton, motion);
  FootContacts out;
  for (const FootPoint& p : points) {
    const int c = 3 * p.joint + 1;  // y
    const double floor = origins.col(c).minCoeff();
    std::vector<unsigned char> mask(static_cast<size_t>(n), 0);
    bool in = false;
    for (int f = 0; f < n; ++f) {
      const int a = std::max(f - 1, 0), b = std::min(f + 1, n - 1);
      const double speed = std::abs(origins(b, c) - origins(a, c)) * motion.fps / (b - a);
      const double height = origins(f, c) - floor;
      in = in ? height <= o.exitHeightMetres && speed <= o.exitSpeed
              : height <= o.enterHeightMetres && speed <= o.enterSpeed;
      mask[static_cast<size_t>(f)] = in ? 1 : 0;
    }
    cleanContactRuns(mask, minSpan, maxGap);
    double sum = 0.0;
    int count = 0;
    for (int f = 0; f < n; ++f)
      if (mask[static_cast<size_t>(f)]) {
        sum += origins(f, c) - floor;
        ++count;
      }
    out.points.push_back(p.name);
    out.joints.push_back(p.joint);
    out.mask.push_back(std::move(mask));
    out.floor.push_back(floor);
    out.contactHeight.push_back(count ? sum / count : 0.0);
  }
  return out;
}

}  // namespace mm
