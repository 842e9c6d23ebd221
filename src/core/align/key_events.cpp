#include "core/align/key_events.h"

#include <algorithm>
#include <cmath>
#include <map>

#include "core/motion/kinematics.h"
#include "core/physics/foot_skating.h"

namespace mm {

namespace {

struct EffectorName {
  const char* part;
  const char* asf;
  const char* bvh;
};
constexpr EffectorName kEffectors[] = {{"left hand", "lhand", "LeftHand"},
                                       {"right hand", "rhand", "RightHand"},
                                       {"left foot", "lfoot", "LeftFoot"},
                                       {"right foot", "rfoot", "RightFoot"},
                                       {"head", "head", "Head"}};

// Where the largest (or, with `lowest`, the smallest) value is when it is pronounced (key_events.h): the first
// and last frame of the run near it and the extreme's frame; nothing (first = -1) when it is not.
struct Extreme {
  int first = -1, last = -1, at = -1;
};
Extreme pronouncedExtreme(const std::vector<double>& v, bool lowest, double minRange, double share, double span) {
  const auto bounds = std::minmax_element(v.begin(), v.end());  // (no structured binding: lambdas capture it)
  const double low = *bounds.first, high = *bounds.second, range = high - low;
  if (!(range >= minRange)) return {};
  const auto extreme = lowest ? bounds.first : bounds.second;
  auto near = [&](double x) { return lowest ? x <= low + share * range : x >= high - share * range; };
  size_t first = v.size(), last = 0;
  for (size_t f = 0; f < v.size(); ++f)
    if (near(v[f])) {
      first = std::min(first, f);
      last = f;
    }
  // One run, allowing gaps of up to kEventPeakGap frames (noise around a plateau), else two separate extremes.
  int gap = 0;
  for (size_t f = first; f <= last; ++f) {
    gap = near(v[f]) ? 0 : gap + 1;
    if (gap > kEventPeakGap) return {};
  }
  if (static_cast<double>(last - first + 1) > span * static_cast<double>(v.size())) return {};
  return {static_cast<int>(first), static_cast<int>(last), static_cast<int>(extreme - v.begin())};
}

// Highest, lowest and fastest frame of one tip track (frames x 3 columns of `tips` from column `c`).
void addEffectorEvents(const Eigen::MatrixXd& tips, Eigen::Index c, double fps, const std::string& part,
                       std::vector<KeyEvent>& out) {
  const Eigen::Index n = tips.rows();
  std::vector<double> height(static_cast<size_t>(n)), speed(static_cast<size_t>(n));
  for (Eigen::Index f = 0; f < n; ++f) {
    height[static_cast<size_t>(f)] = tips(f, c + 1);
    const Eigen::Index a = f == 0 ? 0 : f - 1, b = f == n - 1 ? n - 1 : f + 1;
    speed[static_cast<size_t>(f)] =
        (tips.block<1, 3>(b, c) - tips.block<1, 3>(a, c)).norm() * fps / static_cast<double>(b - a);
  }
  // Heights may stay near their extreme a while (a hand at a shelf): when the part gets there and when it leaves,
  // unless the clip starts or ends there.
  const int last = static_cast<int>(n) - 1;
  for (const auto& [name, lowest] : {std::pair{" high", false}, std::pair{" low", true}})
    if (const Extreme e = pronouncedExtreme(height, lowest, kEventHeightRange, kEventPlateauShare, 1.0); e.at >= 0) {
      if (e.first > 0) out.push_back({part + " gets" + name, e.first});
      if (e.last < last) out.push_back({part + " leaves" + name, e.last});
    }
  if (const Extreme e = pronouncedExtreme(speed, false, kEventSpeedRange, kEventPeakShare, kEventPeakSpan); e.at >= 0)
    out.push_back({part + " fastest", e.at});
}

// The first landing and the last lift-off of one foot point's contact frames.
void addContactEvents(const std::vector<unsigned char>& contact, const std::string& point, std::vector<KeyEvent>& out) {
  const int n = static_cast<int>(contact.size());
  for (int f = 1; f < n; ++f)
    if (contact[static_cast<size_t>(f)] && !contact[static_cast<size_t>(f - 1)]) {
      out.push_back({point + " contact start", f});
      break;
    }
  for (int f = n - 2; f >= 0; --f)
    if (contact[static_cast<size_t>(f)] && !contact[static_cast<size_t>(f + 1)]) {
      out.push_back({point + " contact end", f});
      break;
    }
}

}  // namespace

Result<std::vector<KeyEvent>> findKeyEvents(const Skeleton& skeleton, const Motion& motion) {
  if (motion.frameCount() < 3) return makeError("key events need at least 3 frames");
  if (!(motion.fps > 0.0)) return makeError("key events need a positive frame rate");
  const Eigen::MatrixXd tips = jointTips(skeleton, motion);
  std::vector<KeyEvent> out;
  bool found = false;
  for (const EffectorName& e : kEffectors) {
    int j = skeleton.findJoint(e.asf);
    if (j < 0) j = skeleton.findJoint(e.bvh);
    if (j < 0) continue;
    found = true;
    addEffectorEvents(tips, 3 * static_cast<Eigen::Index>(j), motion.fps, e.part, out);
  }
  if (!found) return makeError("key events: no hand, foot or head joint in skeleton '" + skeleton.name + "'");
  ContactMask contacts;
  if (auto feet = measureFootSkating(skeleton, motion, {}, nullptr, &contacts); feet.ok())
    for (size_t p = 0; p < feet->points.size() && p < contacts.size(); ++p)
      addContactEvents(contacts[p], feet->points[p].point, out);
  return out;
}

std::vector<EventSpread> eventSpread(const std::vector<std::vector<KeyEvent>>& perCell,
                                     const std::vector<int>& frameCounts, int timelineFrames) {
  std::vector<EventSpread> out;
  if (perCell.empty() || perCell.size() != frameCounts.size()) return out;
  // Fractions of each event name per cell; an event is kept when every cell has it.
  std::vector<std::map<std::string, double>> fractions(perCell.size());
  for (size_t c = 0; c < perCell.size(); ++c) {
    if (frameCounts[c] < 2) return out;
    for (const KeyEvent& e : perCell[c])
      fractions[c].emplace(e.name, e.frame / static_cast<double>(frameCounts[c] - 1));
  }
  for (const KeyEvent& e : perCell[0]) {
    EventSpread s;
    s.name = e.name;
    double sum = 0.0;
    for (const auto& f : fractions) {
      const auto it = f.find(e.name);
      if (it == f.end()) break;
      sum += it->second;
      ++s.cells;
    }
    if (s.cells != static_cast<int>(perCell.size())) continue;
    s.meanFraction = sum / s.cells;
    double squares = 0.0;
    for (const auto& f : fractions) squares += (f.at(e.name) - s.meanFraction) * (f.at(e.name) - s.meanFraction);
    s.fraction = std::sqrt(squares / s.cells);
    s.frames = s.fraction * (timelineFrames > 1 ? timelineFrames - 1 : 0);
    out.push_back(s);
  }
  return out;
}

}  // namespace mm
