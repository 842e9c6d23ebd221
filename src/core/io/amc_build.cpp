// RawAmc::validate and buildMotion: the raw motion checked against a skeleton and turned into radians and metres.
#include <numbers>

#include "core/io/amc.h"
#include "core/io/text/text_scan.h"

namespace mm {

namespace {

std::string channelList(const Joint& j) {
  std::string out;
  for (Channel c : j.channels) {
    if (!out.empty()) out += ' ';
    out += channelName(c);
  }
  return out;
}

std::string plural(size_t n, const char* word) { return std::to_string(n) + " " + word + (n == 1 ? "" : "s"); }

}  // namespace

Status RawAmc::validate(const Skeleton& skeleton) const {
  if (frames.empty()) return makeError(file, std::max(1, lastLine), 1, "no frames; expected at least one frame");
  // Bone names -> joints.
  std::vector<int> jointOf(boneNames.size(), -1);
  for (size_t b = 0; b < boneNames.size(); ++b) {
    jointOf[b] = skeleton.findJoint(boneNames[b]);
    if (jointOf[b] < 0)
      return makeError(file, boneNameLine[b], boneNameColumn[b],
                       "unknown bone '" + printable(boneNames[b]) + "'; expected a bone of skeleton '" + skeleton.name +
                           "' (check that the AMC and ASF belong together)");
  }
  std::vector<int> seenInFrame(static_cast<size_t>(skeleton.jointCount()), -1);
  std::vector<int> seenLine(static_cast<size_t>(skeleton.jointCount()), 0);
  for (size_t fi = 0; fi < frames.size(); ++fi) {
    const RawAmcFrame& f = frames[fi];
    const long long expected = static_cast<long long>(frames.front().number) + static_cast<long long>(fi);
    if (f.number != expected)
      return makeError(file, f.line, 1,
                       "frame number " + std::to_string(f.number) + " out of order; expected " +
                           std::to_string(expected) + " (frames must count up by one from " +
                           std::to_string(frames.front().number) + ")");
    int lastLineOfFrame = f.line;
    for (std::uint32_t k = 0; k < f.lineCount; ++k) {
      const RawAmcLine& l = lines[f.firstLine + k];
      lastLineOfFrame = l.line;
      const size_t j = static_cast<size_t>(jointOf[static_cast<size_t>(l.bone)]);
      const Joint& joint = skeleton.joints[j];
      if (seenInFrame[j] == static_cast<int>(fi))
        return makeError(file, l.line, l.column,
                         "bone '" + joint.name + "' appears twice in frame " + std::to_string(f.number) +
                             " (first on line " + std::to_string(seenLine[j]) + "); expected one line per bone");
      seenInFrame[j] = static_cast<int>(fi);
      seenLine[j] = l.line;
      if (l.count != joint.channels.size())
        return makeError(file, l.line, l.column,
                         "bone '" + joint.name + "' has " + plural(l.count, "value") + "; expected " +
                             plural(joint.channels.size(), "value") +
                             (joint.channels.empty() ? "" : " (" + channelList(joint) + ")") +
                             (&l == &lines.back() && l.count < joint.channels.size() && l.line >= lastLine
                                  ? " (the file ends here: truncated?)"
                                  : ""));
    }
    for (size_t j = 0; j < seenInFrame.size(); ++j) {
      const Joint& joint = skeleton.joints[j];
      if (joint.channels.empty() || seenInFrame[j] == static_cast<int>(fi)) continue;
      const bool last = fi + 1 == frames.size();
      return makeError(file, lastLineOfFrame, 1,
                       std::string(last ? "last frame " : "frame ") + std::to_string(f.number) + " (from line " +
                           std::to_string(f.line) + ") has no line for bone '" + joint.name + "'" +
                           (last ? " (truncated file?)" : "") + "; expected one line per bone with dofs (" +
                           channelList(joint) + ")");
    }
  }
  return okStatus();
}

Result<Motion> buildMotion(const RawAmc& raw, const Skeleton& skeleton, double fps, std::string name) {
  if (Status st = raw.validate(skeleton); !st) return st.error();
  if (!(fps > 0.0) || fps > 1e6) return makeError("frame rate " + std::to_string(fps) + " must be in (0, 1e6] Hz");
  const bool degrees = raw.degrees.value_or(skeleton.sourceAnglesInDegrees);
  const double angleScale = degrees ? std::numbers::pi / 180.0 : 1.0;
  const int dofs = skeleton.dofCount();
  std::vector<double> scale(static_cast<size_t>(dofs), 1.0);
  for (const Joint& j : skeleton.joints)
    for (size_t k = 0; k < j.channels.size(); ++k)
      scale[static_cast<size_t>(j.firstDof) + k] = isRotation(j.channels[k]) ? angleScale : skeleton.lengthToMetres;
  std::vector<int> jointOf(raw.boneNames.size());
  for (size_t b = 0; b < raw.boneNames.size(); ++b) jointOf[b] = skeleton.findJoint(raw.boneNames[b]);

  Motion m;
  m.fps = fps;
  m.name = std::move(name);
  m.values.resize(static_cast<Eigen::Index>(raw.frames.size()), dofs);
  for (size_t fi = 0; fi < raw.frames.size(); ++fi) {
    const RawAmcFrame& f = raw.frames[fi];
    double* row = m.values.row(static_cast<Eigen::Index>(fi)).data();
    for (std::uint32_t k = 0; k < f.lineCount; ++k) {
      const RawAmcLine& l = raw.lines[f.firstLine + k];
      const int first = skeleton.joints[static_cast<size_t>(jointOf[static_cast<size_t>(l.bone)])].firstDof;
      const double* src = raw.values.data() + l.first;
      for (std::uint32_t v = 0; v < l.count; ++v)
        row[first + static_cast<int>(v)] = src[v] * scale[static_cast<size_t>(first) + v];
    }
  }
  return m;
}

}  // namespace mm
