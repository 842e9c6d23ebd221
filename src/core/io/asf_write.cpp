// Skeleton -> ASF text (see writeAsf in asf.h).
#include <charconv>
#include <cmath>
#include <numbers>

#include "core/io/asf.h"

namespace mm {

namespace {

// Shortest text that reads back to the same double.
void putNumber(std::string& out, double v) {
  if (std::isinf(v)) {
    out += v > 0 ? "inf" : "-inf";
    return;
  }
  if (v == 0.0) v = 0.0;  // no "-0"
  char buf[32];
  auto r = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, r.ptr);
}

void putVector(std::string& out, const Eigen::Vector3d& v) {
  for (int i = 0; i < 3; ++i) {
    out += ' ';
    putNumber(out, v[i]);
  }
}

void putChannels(std::string& out, const std::vector<Channel>& channels, bool upper) {
  for (Channel c : channels) {
    out += ' ';
    for (char ch : channelName(c)) out += upper ? static_cast<char>(ch - 'a' + 'A') : ch;
  }
}

// Angles about x, y, z with C = Rz(az) * Ry(ay) * Rx(ax).
Eigen::Vector3d xyzAngles(const Eigen::Matrix3d& c) {
  const Eigen::Vector3d zyx = c.eulerAngles(2, 1, 0);
  return {zyx[2], zyx[1], zyx[0]};
}

}  // namespace

namespace {
Status checkAsfShape(const Skeleton& s) {
  constexpr double kTol = 1e-9;  // metres
  if (s.joints.empty()) return makeError("cannot write an ASF: the skeleton has no joints");
  if (!(s.lengthToMetres > 0.0)) return makeError("cannot write an ASF: lengthToMetres must be positive");
  const Joint& root = s.joints.front();
  if (root.offset.norm() > kTol || !root.axis.isApprox(Eigen::Matrix3d::Identity()))
    return makeError("cannot write an ASF: the root must sit at the origin with an identity axis");
  const std::vector<int> rootChildren = s.children(0);
  for (size_t i = 0; i < s.joints.size(); ++i) {
    const Joint& j = s.joints[i];
    if (j.name.empty() || j.name.find_first_of(" \t\r\n,()") != std::string::npos)
      return makeError("cannot write an ASF: joint name '" + j.name +
                       "' is empty or has blanks, commas or parentheses");
    if (i == 0) continue;
    if (!j.rest.isApprox(Eigen::Matrix3d::Identity()))
      return makeError("cannot write an ASF: joint '" + j.name + "' has a rest rotation (only the root may)");
    const Eigen::Vector3d expected = j.parent == 0 ? s.joints[static_cast<size_t>(rootChildren[0])].offset
                                                   : s.joints[static_cast<size_t>(j.parent)].tip;
    if ((j.offset - expected).norm() > kTol)
      return makeError("cannot write an ASF: joint '" + j.name +
                       "' does not sit at its parent's segment end (ASF bones chain tip to origin)");
  }
  return okStatus();
}
}  // namespace

Result<std::string> writeAsf(const Skeleton& skeleton) {
  if (Status st = checkAsfShape(skeleton); !st) return st.error();
  const double unitsPerMetre = 1.0 / skeleton.lengthToMetres;
  const double toDeg = 180.0 / std::numbers::pi;
  std::string out;
  out += "# ASF written by modemorph\n:version 1.10\n:name ";
  out += skeleton.name.empty() ? "modemorph" : skeleton.name;
  out += "\n:units\n  mass 1.0\n  length ";
  putNumber(out, 0.0254 / skeleton.lengthToMetres);
  out += "\n  angle deg\n:documentation\n  written by modemorph\n:root\n  order";
  const Joint& root = skeleton.joints.front();
  putChannels(out, root.channels, true);
  out += "\n  axis XYZ\n  position";
  const std::vector<int> rootChildren = skeleton.children(0);
  const Eigen::Vector3d position =
      rootChildren.empty() ? Eigen::Vector3d::Zero() : skeleton.joints[static_cast<size_t>(rootChildren[0])].offset;
  putVector(out, position * unitsPerMetre);
  out += "\n  orientation";
  putVector(out, xyzAngles(root.rest) * toDeg);
  out += "\n:bonedata\n";
  for (size_t i = 1; i < skeleton.joints.size(); ++i) {
    const Joint& j = skeleton.joints[i];
    const double len = j.tip.norm();
    out += "  begin\n    id " + std::to_string(i) + "\n    name " + j.name + "\n    direction";
    putVector(out, len > 0.0 ? Eigen::Vector3d(j.tip / len) : Eigen::Vector3d(0, 0, 0));
    out += "\n    length ";
    putNumber(out, len * unitsPerMetre);
    out += "\n    axis";
    putVector(out, xyzAngles(j.axis) * toDeg);
    out += " XYZ\n";
    if (!j.channels.empty()) {
      out += "    dof";
      putChannels(out, j.channels, false);
      out += '\n';
    }
    for (size_t k = 0; k < j.limits.size() && k < j.channels.size(); ++k) {
      const double scale = isRotation(j.channels[k]) ? toDeg : unitsPerMetre;
      out += k == 0 ? "    limits (" : "           (";
      putNumber(out, std::isinf(j.limits[k].first) ? j.limits[k].first : j.limits[k].first * scale);
      out += ' ';
      putNumber(out, std::isinf(j.limits[k].second) ? j.limits[k].second : j.limits[k].second * scale);
      out += ")\n";
    }
    out += "  end\n";
  }
  out += ":hierarchy\n  begin\n";
  for (int p = 0; p < skeleton.jointCount(); ++p) {
    const std::vector<int> kids = skeleton.children(p);
    if (kids.empty()) continue;
    out += "    " + skeleton.joints[static_cast<size_t>(p)].name;
    for (int c : kids) out += " " + skeleton.joints[static_cast<size_t>(c)].name;
    out += '\n';
  }
  out += "  end\n";
  return out;
}

}  // namespace mm
