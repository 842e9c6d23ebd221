#include "core/motion/euler_branch.h"

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "core/motion/rotations.h"

namespace mm {

namespace {

constexpr double kBranchPi = std::numbers::pi;
constexpr double kBranchTwoPi = 2.0 * std::numbers::pi;
constexpr double kSecondCannotWin = 2.4;  // < (pi/2)^2

// unwrapNear(x, ref) without its library call when x is already within 3 radians of ref (the multiple of
// 2 pi it would add is then 0: the same value, bit for bit).
double nearest(double x, double ref) { return std::abs(ref - x) < 3.0 ? x : unwrapNear(x, ref); }

// As rotations.cpp: each angle next to the previous frame's (or wrapped to (-pi, pi]); the squared distance.
double settleOnBranch(const RotationLayout& l, double* angles, const double* previous) {
  double d = 0.0;
  for (int s = 0; s < l.count; ++s) {
    const double ref = previous ? previous[l.column[static_cast<size_t>(s)]] : 0.0;
    if (previous) {
      angles[s] = nearest(angles[s], ref);
    } else {
      angles[s] = std::remainder(angles[s], kBranchTwoPi);
      if (angles[s] <= -kBranchPi) angles[s] += kBranchTwoPi;
    }
    d += (angles[s] - ref) * (angles[s] - ref);
  }
  return d;
}

}  // namespace

Status rebranchMotion(const Skeleton& skeleton, Motion& motion, const double* seed) {
  if (motion.values.cols() != skeleton.dofCount())
    return makeError("motion '" + motion.name + "' has " + std::to_string(motion.values.cols()) +
                     " values per frame, skeleton '" + skeleton.name + "' expects " +
                     std::to_string(skeleton.dofCount()));
  std::vector<RotationLayout> layouts;
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    Result<RotationLayout> l = rotationLayout(skeleton, j);
    if (!l) return l.error();
    if (l->count > 0) layouts.push_back(*l);
  }
  for (int f = 0; f < motion.frameCount(); ++f) {
    double* row = motion.values.row(f).data();
    const double* previous = f > 0 ? motion.values.row(f - 1).data() : seed;
    for (const RotationLayout& l : layouts) {
      double first[3], second[3];
      for (int s = 0; s < l.count; ++s) first[s] = row[l.column[static_cast<size_t>(s)]];
      const double d1 = settleOnBranch(l, first, previous);
      const double* best = first;
      // The other solution moves the outer and inner angles by pi: each then differs from the previous frame
      // by at least pi - |its difference before|, so it cannot be nearer when d1 < (pi/2)^2.
      if (l.count == 3 && !(previous && d1 < kSecondCannotWin)) {
        second[0] = first[0] + kBranchPi;
        second[1] = l.axis[0] == l.axis[2] ? -first[1] : kBranchPi - first[1];
        second[2] = first[2] + kBranchPi;
        if (settleOnBranch(l, second, previous) < d1) best = second;
      }
      for (int s = 0; s < l.count; ++s) row[l.column[static_cast<size_t>(s)]] = best[s];
    }
  }
  return okStatus();
}

}  // namespace mm
