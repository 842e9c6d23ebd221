// BVH writer: hierarchy depth-first with End Sites at the leaves, then one line of values per frame, numbers
// formatted with std::to_chars (fixed, `decimals` digits), no per-value allocation.
#include <charconv>
#include <cmath>
#include <numbers>
#include <vector>

#include "core/io/bvh.h"

namespace mm {

std::string_view bvhChannelName(Channel c) {
  switch (c) {
    case Channel::kTx:
      return "Xposition";
    case Channel::kTy:
      return "Yposition";
    case Channel::kTz:
      return "Zposition";
    case Channel::kRx:
      return "Xrotation";
    case Channel::kRy:
      return "Yrotation";
    case Channel::kRz:
      return "Zrotation";
    case Channel::kL:
      return "";
  }
  return "";
}

namespace {

void appendNumber(std::string& out, double v, int decimals) {
  char buf[64];
  auto [p, ec] = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::fixed, decimals);
  if (ec != std::errc()) {  // astronomically large: fall back to the shortest exact form
    p = std::to_chars(buf, buf + sizeof buf, v).ptr;
  }
  std::string_view s(buf, static_cast<size_t>(p - buf));
  // "-0.000000" -> "0.000000": the same number, and stable across round trips.
  if (s.size() > 1 && s[0] == '-' && s.find_first_not_of("0.", 1) == std::string_view::npos) s.remove_prefix(1);
  out += s;
}

Status checkWritable(const Skeleton& sk, const Motion& m) {
  if (sk.joints.empty()) return makeError("cannot write a BVH file of a skeleton without joints");
  if (sk.convention != EulerConvention::kFirstOutermost)
    return makeError("the skeleton uses the ASF Euler convention; convert it with asfToBvh before writing BVH");
  for (size_t i = 0; i < sk.joints.size(); ++i) {
    const Joint& j = sk.joints[i];
    if ((i == 0) != (j.parent < 0) || j.parent >= static_cast<int>(i))
      return makeError("joint '" + j.name + "' is out of topological order (parents must come first, one root)");
    if (j.name.empty() || j.name.find_first_of("{}\r\n") != std::string::npos)
      return makeError("joint " + std::to_string(i) + " has a name BVH cannot hold: '" + j.name + "'");
    if (!j.axis.isIdentity(1e-12) || !j.rest.isIdentity(1e-12))
      return makeError("joint '" + j.name + "' has an ASF axis or rest rotation; convert with asfToBvh first");
    for (Channel c : j.channels)
      if (c == Channel::kL) return makeError("joint '" + j.name + "' has a length (l) channel, which BVH cannot hold");
    for (size_t k = 0; k < i; ++k)
      if (iequals(sk.joints[k].name, j.name)) return makeError("duplicate joint name '" + j.name + "'");
  }
  if (m.values.cols() != sk.dofCount())
    return makeError("motion has " + std::to_string(m.values.cols()) + " values per frame, the skeleton " +
                     std::to_string(sk.dofCount()));
  if (!m.values.allFinite()) return makeError("motion contains NaN or infinite values");
  if (!(m.fps > 0) || !std::isfinite(m.fps)) return makeError("motion has no positive frame rate");
  return Ok{};
}

// Each joint's children, in index order.
std::vector<std::vector<int>> bvhChildren(const Skeleton& sk) {
  const int n = sk.jointCount();
  std::vector<std::vector<int>> kids(static_cast<size_t>(n));
  for (int j = 1; j < n; ++j) kids[static_cast<size_t>(sk.joints[static_cast<size_t>(j)].parent)].push_back(j);
  return kids;
}

// The HIERARCHY section, appended to `out` joint by joint, depth-first with an explicit stack.
struct BvhHierarchyWriter {
  BvhHierarchyWriter(const Skeleton& s, const BvhWriteOptions& o, std::string& text) : sk(s), opt(o), out(text) {}

  const Skeleton& sk;
  const BvhWriteOptions& opt;
  std::string& out;
  std::vector<int> order;  // depth-first pre-order: the order of the values in each frame
  bool overflow = false;   // a length that becomes infinite in the output unit

  void indent(int depth) { out.append(static_cast<size_t>(depth) * 2, ' '); }
  void vec(const Eigen::Vector3d& v) {
    for (int k = 0; k < 3; ++k) {
      out += ' ';
      const double x = v[k] * opt.metresToUnit;
      overflow |= !std::isfinite(x);
      appendNumber(out, x, opt.decimals);
    }
    out += '\n';
  }

  // ROOT or JOINT, its name, '{', OFFSET and CHANNELS.
  void openJoint(int joint, int depth) {
    const Joint& j = sk.joints[static_cast<size_t>(joint)];
    order.push_back(joint);
    indent(depth);
    out += joint == 0 ? "ROOT " : "JOINT ";
    out += j.name;
    out += '\n';
    indent(depth);
    out += "{\n";
    Eigen::Vector3d offset = j.offset;
    for (Channel c : j.channels)
      if (isTranslation(c)) offset[channelAxis(c)] = 0.0;  // the channel carries it (absolute positions)
    indent(depth + 1);
    out += "OFFSET";
    vec(offset);
    indent(depth + 1);
    out += "CHANNELS " + std::to_string(j.channels.size());
    for (Channel c : j.channels) {
      out += ' ';
      out += bvhChannelName(c);
    }
    out += '\n';
  }

  // A leaf's End Site at its tip.
  void endSite(const Joint& j, int depth) {
    indent(depth + 1);
    out += "End Site\n";
    indent(depth + 1);
    out += "{\n";
    indent(depth + 2);
    out += "OFFSET";
    vec(j.tip);
    indent(depth + 1);
    out += "}\n";
  }

  void write(const std::vector<std::vector<int>>& kids) {
    struct Item {
      int joint;
      int depth;
      bool close;
    };
    std::vector<Item> stack{{0, 0, false}};
    while (!stack.empty()) {
      const Item it = stack.back();
      stack.pop_back();
      if (it.close) {
        indent(it.depth);
        out += "}\n";
        continue;
      }
      openJoint(it.joint, it.depth);
      const std::vector<int>& ch = kids[static_cast<size_t>(it.joint)];
      if (ch.empty()) endSite(sk.joints[static_cast<size_t>(it.joint)], it.depth);
      stack.push_back({it.joint, it.depth, true});
      for (auto k = ch.rbegin(); k != ch.rend(); ++k) stack.push_back({*k, it.depth + 1, false});
    }
  }
};

void appendBvhMotionHeader(std::string& out, const Motion& m) {
  out += "MOTION\nFrames: " + std::to_string(m.frameCount()) + "\nFrame Time: ";
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, 1.0 / m.fps, std::chars_format::general, 10);
  out.append(buf, r.ptr);
  out += '\n';
}

// One line per frame, the values in the hierarchy's `order`: degrees, and lengths in the output unit.
Status appendBvhFrames(std::string& out, const Skeleton& sk, const Motion& m, const BvhWriteOptions& opt,
                       const std::vector<int>& order) {
  constexpr double kDeg = 180.0 / std::numbers::pi;
  out.reserve(out.size() + static_cast<size_t>(m.frameCount()) * static_cast<size_t>(sk.dofCount()) *
                               static_cast<size_t>(opt.decimals + 6));
  for (int f = 0; f < m.frameCount(); ++f) {
    const double* row = m.values.row(f).data();
    bool first = true;
    for (int ji : order) {
      const Joint& j = sk.joints[static_cast<size_t>(ji)];
      for (size_t k = 0; k < j.channels.size(); ++k) {
        const Channel c = j.channels[k];
        double v = row[j.firstDof + static_cast<int>(k)];
        v = isRotation(c) ? v * kDeg : (v + j.offset[channelAxis(c)]) * opt.metresToUnit;
        if (!std::isfinite(v))
          return makeError("frame " + std::to_string(f + 1) + ", joint '" + j.name + "': value out of range for BVH");
        if (!first) out += ' ';
        first = false;
        appendNumber(out, v, opt.decimals);
      }
    }
    out += '\n';
  }
  return Ok{};
}

}  // namespace

Result<std::string> writeBvh(const Skeleton& sk, const Motion& m, const BvhWriteOptions& opt) {
  if (auto s = checkWritable(sk, m); !s) return s.error();
  std::string out = "HIERARCHY\n";
  BvhHierarchyWriter hierarchy(sk, opt, out);
  hierarchy.write(bvhChildren(sk));
  if (hierarchy.overflow) return makeError("an OFFSET or End Site is out of range in the BVH length unit");
  appendBvhMotionHeader(out, m);
  if (auto s = appendBvhFrames(out, sk, m, opt, hierarchy.order); !s) return s.error();
  return out;
}

Status saveBvh(const std::filesystem::path& path, const Skeleton& skeleton, const Motion& motion,
               const BvhWriteOptions& options, const WriteOptions& write) {
  auto text = writeBvh(skeleton, motion, options);
  if (!text) {
    Error e = text.error();
    e.file = path.string();
    return e;
  }
  return writeFileAtomic(path, *text, write);
}

}  // namespace mm
