#include "core/align/feature_set.h"

#include <algorithm>
#include <charconv>
#include <cmath>

#include "core/align/kinematic_features.h"

namespace mm {

const std::vector<std::string>& knownFeatureNames() {
  static const std::vector<std::string> kNames = {"com_acc",   "com_vel",  "com_pos",   "feet_acc",
                                                  "feet_vel",  "feet_pos", "hands_acc", "hands_vel",
                                                  "hands_pos", "angmom",   "rotations"};
  return kNames;
}

namespace {

std::string_view trim(std::string_view s, std::size_t& offset) {
  while (!s.empty() && (s.front() == ' ' || s.front() == '\t')) {
    s.remove_prefix(1);
    ++offset;
  }
  while (!s.empty() && (s.back() == ' ' || s.back() == '\t')) s.remove_suffix(1);
  return s;
}

std::string knownList() {
  std::string out;
  for (const std::string& n : knownFeatureNames()) out += (out.empty() ? "" : ", ") + n;
  return out;
}

}  // namespace

Result<FeatureSet> parseFeatureSet(std::string_view text, std::string_view source) {
  FeatureSet set;
  const std::string src(source);
  std::size_t start = 0;
  while (start <= text.size()) {
    const std::size_t comma = std::min(text.find(',', start), text.size());
    std::size_t col = start;
    std::string_view item = trim(text.substr(start, comma - start), col);
    const int column = static_cast<int>(col) + 1;
    if (item.empty())
      return makeError(src, 0, column, "empty feature name; expected name[:weight] from: " + knownList());
    FeatureSpec spec;
    const std::size_t colon = item.find(':');
    spec.name = std::string(item.substr(0, colon));
    if (std::find(knownFeatureNames().begin(), knownFeatureNames().end(), spec.name) == knownFeatureNames().end())
      return makeError(src, 0, column, "unknown feature '" + spec.name + "'; expected one of: " + knownList());
    if (colon != std::string_view::npos) {
      const std::string_view w = item.substr(colon + 1);
      const char* end = w.data() + w.size();
      auto [ptr, ec] = std::from_chars(w.data(), end, spec.weight);
      if (w.empty() || ec != std::errc() || ptr != end || !std::isfinite(spec.weight) || spec.weight <= 0.0)
        return makeError(src, 0, column + static_cast<int>(colon) + 1,
                         "weight of '" + spec.name + "' must be a positive number, got '" + std::string(w) + "'");
    }
    for (const FeatureSpec& f : set.features)
      if (f.name == spec.name) return makeError(src, 0, column, "feature '" + spec.name + "' given twice");
    set.features.push_back(spec);
    start = comma + 1;
  }
  return set;
}

std::string formatFeatureSet(const FeatureSet& set) {
  std::string out;
  for (const FeatureSpec& f : set.features) {
    if (!out.empty()) out += ',';
    out += f.name;
    if (f.weight != 1.0) {
      char buf[32];
      auto [ptr, ec] = std::to_chars(buf, buf + sizeof(buf), f.weight);
      (void)ec;
      out += ':' + std::string(buf, ptr);
    }
  }
  return out;
}

void FeatureExtractor::registerFeature(const std::string& name, FeatureFunction fn) {
  poseFunctions_.erase(name);
  functions_[name] = std::move(fn);
}

void FeatureExtractor::registerPoseFeature(const std::string& name, PoseFeatureFunction fn) {
  functions_.erase(name);
  poseFunctions_[name] = std::move(fn);
}

Result<RowMatrix> FeatureExtractor::compute(const std::string& name, const Skeleton& skeleton,
                                            const Motion& motion) const {
  return computeWith(name, skeleton, motion, nullptr);
}

Result<RowMatrix> FeatureExtractor::computeWith(const std::string& name, const Skeleton& skeleton, const Motion& motion,
                                                const std::vector<Pose>* poses) const {
  Result<RowMatrix> r = makeError("feature '" + name + "' is not available in this build");
  if (const auto it = functions_.find(name); it != functions_.end()) {
    r = it->second(skeleton, motion);
  } else if (const auto pit = poseFunctions_.find(name); pit != poseFunctions_.end()) {
    if (motion.values.cols() != skeleton.dofCount())
      return makeError("motion '" + motion.name + "' has " + std::to_string(motion.values.cols()) +
                       " values a frame, skeleton '" + skeleton.name + "' expects " +
                       std::to_string(skeleton.dofCount()));
    r = poses ? pit->second(skeleton, motion, *poses) : pit->second(skeleton, motion, poseTrack(skeleton, motion));
  } else {
    return r;
  }
  if (r.ok() && r->rows() != motion.frameCount())
    return makeError("feature '" + name + "' returned " + std::to_string(r->rows()) + " rows for " +
                     std::to_string(motion.frameCount()) + " frames");
  return r;
}

Result<std::vector<FeatureBlock>> FeatureExtractor::extract(const FeatureSet& set, const Skeleton& skeleton,
                                                            const Motion& motion) const {
  std::vector<FeatureBlock> blocks;
  std::vector<Pose> poses;  // one forward-kinematics pass for every pose feature of the set
  bool posesReady = false;
  for (const FeatureSpec& spec : set.features) {
    if (!posesReady && poseFunctions_.count(spec.name) && motion.values.cols() == skeleton.dofCount()) {
      poses = poseTrack(skeleton, motion);
      posesReady = true;
    }
    Result<RowMatrix> values = computeWith(spec.name, skeleton, motion, posesReady ? &poses : nullptr);
    if (!values) {
      Error e = values.error();
      if (e.file.empty()) e.file = motion.name;
      return e;
    }
    blocks.push_back({spec.name, spec.weight, std::move(values).value()});
  }
  return blocks;
}

FeatureExtractor defaultFeatureExtractor() {
  FeatureExtractor ex;
  registerKinematicFeatures(ex);
  registerPhysicsFeatures(ex);
  return ex;
}

}  // namespace mm
