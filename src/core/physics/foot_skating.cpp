#include "core/physics/foot_skating.h"

#include <algorithm>
#include <cmath>
#include <initializer_list>

#include "core/motion/kinematics.h"

namespace mm {

namespace {

constexpr double kCmPerMetre = 100.0;

int findAny(const Skeleton& s, std::initializer_list<const char*> names) {
  for (const char* n : names)
    if (int j = s.findJoint(n); j >= 0) return j;
  return -1;
}

}  // namespace

std::vector<FootPoint> footPoints(const Skeleton& skeleton) {
  const FootPoint candidates[] = {{"left ankle", findAny(skeleton, {"lfoot", "LeftFoot", "LeftAnkle"})},
                                  {"left ball", findAny(skeleton, {"ltoes", "LeftToeBase", "LeftToe"})},
                                  {"right ankle", findAny(skeleton, {"rfoot", "RightFoot", "RightAnkle"})},
                                  {"right ball", findAny(skeleton, {"rtoes", "RightToeBase", "RightToe"})}};
  std::vector<FootPoint> points;
  for (const FootPoint& p : candidates)
    if (p.joint >= 0) points.push_back(p);
  return points;
}

SlideStats slideStats(std::vector<double> speeds) {
  SlideStats s;
  s.samples = static_cast<int>(speeds.size());
  if (speeds.empty()) return s;
  std::sort(speeds.begin(), speeds.end());
  double sum = 0.0;
  for (double v : speeds) sum += v;
  s.meanCmPerS = kCmPerMetre * sum / static_cast<double>(speeds.size());
  const size_t rank = static_cast<size_t>(std::ceil(0.95 * static_cast<double>(speeds.size())));
  s.p95CmPerS = kCmPerMetre * speeds[std::max<size_t>(rank, 1) - 1];
  s.maxCmPerS = kCmPerMetre * speeds.back();
  return s;
}

namespace {

// `given`: contact frames to use instead of the detector's.
Result<FootSkating> measure(const Skeleton& skeleton, const Motion& motion, const FootSkatingOptions& options,
                            const ContactMask* given, std::vector<std::vector<double>>* contactSpeeds,
                            ContactMask* contactsOut) {
  if (motion.frameCount() < 2) return makeError("foot skating needs at least 2 frames");
  if (!(motion.fps > 0.0) || !std::isfinite(motion.fps)) return makeError("foot skating needs a positive frame rate");
  if (!(options.contactHeightMetres >= 0.0) || !(options.contactVerticalSpeed >= 0.0))
    return makeError("foot skating: the contact thresholds must be >= 0");
  if (motion.values.cols() != skeleton.dofCount())
    return makeError("foot skating: the clip has " + std::to_string(motion.values.cols()) +
                     " values per frame, the "
                     "skeleton " +
                     std::to_string(skeleton.dofCount()));
  const std::vector<FootPoint> points = footPoints(skeleton);
  if (points.empty())
    return makeError("foot skating: the skeleton '" + skeleton.name +
                     "' has no foot joints (lfoot, ltoes, rfoot, rtoes or LeftFoot, LeftToeBase, ...)");

  const int n = motion.frameCount();
  if (given && (given->size() != points.size()))
    return makeError("foot skating: contact frames given for " + std::to_string(given->size()) +
                     " foot points, the "
                     "skeleton has " +
                     std::to_string(points.size()));
  for (size_t p = 0; given && p < given->size(); ++p)
    if (static_cast<int>((*given)[p].size()) != n)
      return makeError("foot skating: contact frames given for " + std::to_string((*given)[p].size()) +
                       " frames, the clip has " + std::to_string(n));
  if (contactsOut) contactsOut->assign(points.size(), std::vector<unsigned char>(static_cast<size_t>(n), 0));
  const Eigen::MatrixXd origins = jointOrigins(skeleton, motion);  // frames x 3 joints
  FootSkating out;
  out.frames = n;
  if (contactSpeeds) contactSpeeds->clear();
  std::vector<double> pooled, speeds;
  for (size_t pi = 0; pi < points.size(); ++pi) {
    const FootPoint& p = points[pi];
    const int c = 3 * p.joint;
    FootPointSkating r;
    r.point = p.name;
    r.joint = skeleton.joints[static_cast<size_t>(p.joint)].name;
    r.floorMetres = origins.col(c + 1).minCoeff();
    speeds.clear();
    // Contact per frame; a slide sample per pair of consecutive contact frames (touch-down and lift-off frames,
    // half in the air, give none).
    bool previous = false;
    for (int f = 0; f < n; ++f) {
      const int a = std::max(f - 1, 0), b = std::min(f + 1, n - 1);
      const double vy = (origins(b, c + 1) - origins(a, c + 1)) * motion.fps / (b - a);
      const double height = origins(f, c + 1) - r.floorMetres;
      const bool contact = given
                               ? (*given)[pi][static_cast<size_t>(f)] != 0
                               : height <= options.contactHeightMetres && std::abs(vy) <= options.contactVerticalSpeed;
      if (contact) ++r.contactFrames;
      if (contactsOut) (*contactsOut)[pi][static_cast<size_t>(f)] = contact ? 1 : 0;
      if (contact && previous) {
        const double dx = origins(f, c) - origins(f - 1, c), dz = origins(f, c + 2) - origins(f - 1, c + 2);
        speeds.push_back(std::sqrt(dx * dx + dz * dz) * motion.fps);
      }
      previous = contact;
    }
    pooled.insert(pooled.end(), speeds.begin(), speeds.end());
    if (contactSpeeds) contactSpeeds->push_back(speeds);
    r.slide = slideStats(speeds);
    out.contactFrames += r.contactFrames;
    out.points.push_back(std::move(r));
  }
  out.pooled = slideStats(std::move(pooled));
  return out;
}

}  // namespace

Result<FootSkating> measureFootSkating(const Skeleton& skeleton, const Motion& motion,
                                       const FootSkatingOptions& options,
                                       std::vector<std::vector<double>>* contactSpeeds, ContactMask* contacts) {
  return measure(skeleton, motion, options, nullptr, contactSpeeds, contacts);
}

Result<FootSkating> measureFootSlideAt(const Skeleton& skeleton, const Motion& motion, const ContactMask& contacts,
                                       std::vector<std::vector<double>>* contactSpeeds) {
  return measure(skeleton, motion, {}, &contacts, contactSpeeds, nullptr);
}

}  // namespace mm
