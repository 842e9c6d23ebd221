#include "core/io/bvh_convert.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "core/motion/kinematics.h"

namespace mm {

Eigen::Vector3d eulerAngles(const Eigen::Matrix3d& r, const std::array<int, 3>& axes) {
  const int i = axes[0], j = axes[1], k = axes[2];
  const double s = ((j - i + 3) % 3 == 1) ? 1.0 : -1.0;                // +1 for the cyclic orders xyz, yzx, zxy
  const double cb = std::sqrt(r(j, k) * r(j, k) + r(k, k) * r(k, k));  // |cos b|
  const double b = std::atan2(s * r(i, k), cb);                        // atan2, not asin: exact near +-90 degrees
  double a = 0, c = 0;
  if (cb > 1e-12) {
    a = std::atan2(-s * r(j, k), r(k, k));
    c = std::atan2(-s * r(i, j), r(i, i));
  } else {  // gimbal lock: R = R_i(a) * R_j(b) with c = 0
    a = std::atan2(s * r(k, j), r(j, j));
  }
  return {a, b, c};
}

namespace {

constexpr std::array<int, 3> kZyx = {2, 1, 0};
constexpr double kBvhTurn = 2.0 * std::numbers::pi;

// Adds a multiple of 2 pi to `v` to bring it nearest to `previous` (continuous angle curves).
double unwrap(double v, double previous) { return v + kBvhTurn * std::round((previous - v) / kBvhTurn); }

Eigen::Vector3d directionOrZero(const Eigen::Vector3d& v) {
  const double n = v.norm();
  return n > 0.0 ? Eigen::Vector3d(v / n) : Eigen::Vector3d::Zero();
}

bool hasRotation(const Joint& j) { return std::any_of(j.channels.begin(), j.channels.end(), isRotation); }
bool hasTranslation(const Joint& j) { return std::any_of(j.channels.begin(), j.channels.end(), isTranslation); }
bool hasLength(const Joint& j) {
  return std::find(j.channels.begin(), j.channels.end(), Channel::kL) != j.channels.end();
}

Status checkInput(const Skeleton& s, const Motion& m) {
  if (s.joints.empty()) return makeError("the skeleton has no joints");
  if (m.values.cols() != s.dofCount())
    return makeError("motion has " + std::to_string(m.values.cols()) + " values per frame, the skeleton " +
                     std::to_string(s.dofCount()));
  for (size_t i = 0; i < s.joints.size(); ++i)
    if ((i == 0) != (s.joints[i].parent < 0) || s.joints[i].parent >= static_cast<int>(i))
      return makeError("joint '" + s.joints[i].name + "' is out of topological order");
  return Ok{};
}

// Writes the three angles of `r` into the rotation slots (channel order) of `row`, unwrapped against `prev`.
void putEuler(const Eigen::Matrix3d& r, const std::array<int, 3>& axes, const Joint& j, const double* prev,
              double* row) {
  const Eigen::Vector3d e = eulerAngles(r, axes);
  for (size_t k = 0; k < j.channels.size(); ++k) {
    const Channel c = j.channels[k];
    if (!isRotation(c)) continue;
    const int slot = static_cast<int>(std::find(axes.begin(), axes.end(), channelAxis(c)) - axes.begin());
    const int d = j.firstDof + static_cast<int>(k);
    row[d] = prev ? unwrap(e[slot], prev[d]) : e[slot];
  }
}

}  // namespace

Result<Clip> asfToBvh(const Skeleton& asf, const Motion& motion) {
  if (auto s = checkInput(asf, motion); !s) return s.error();
  Clip out;
  Skeleton& b = out.skeleton;
  b.name = asf.name;
  b.convention = EulerConvention::kFirstOutermost;
  b.lengthToMetres = 0.01;
  b.sourceAnglesInDegrees = true;
  for (size_t i = 0; i < asf.joints.size(); ++i) {
    const Joint& a = asf.joints[i];
    Joint j;
    j.name = a.name;
    j.parent = a.parent;
    j.offset = a.offset;
    j.tip = a.tip;
    const bool parentLength = a.parent >= 0 && hasLength(asf.joints[static_cast<size_t>(a.parent)]);
    if (hasTranslation(a) || parentLength) j.channels = {Channel::kTx, Channel::kTy, Channel::kTz};
    if (hasRotation(a) || !a.rest.isIdentity(0.0))
      for (Channel c : {Channel::kRz, Channel::kRy, Channel::kRx}) j.channels.push_back(c);
    b.joints.push_back(std::move(j));
  }
  b.assignDofIndices();

  Motion& m = out.motion;
  m.fps = motion.fps;
  m.name = motion.name;
  m.values = RowMatrix::Zero(motion.frameCount(), b.dofCount());
  for (int f = 0; f < motion.frameCount(); ++f) {
    const double* in = motion.values.row(f).data();
    double* row = m.values.row(f).data();
    const double* prev = f > 0 ? m.values.row(f - 1).data() : nullptr;
    for (size_t i = 0; i < asf.joints.size(); ++i) {
      const Joint& a = asf.joints[i];
      const Joint& j = b.joints[i];
      const int ji = static_cast<int>(i);
      if (hasTranslation(j)) {
        Eigen::Vector3d t = a.axis * channelTranslation(asf, ji, in);
        if (a.parent >= 0) {
          const Joint& pa = asf.joints[static_cast<size_t>(a.parent)];
          t += directionOrZero(pa.tip) * channelLength(asf, a.parent, in);
        }
        for (int k = 0; k < 3; ++k) row[j.firstDof + k] = t[k];
      }
      if (hasRotation(j)) putEuler(localRotation(asf, ji, in), kZyx, j, prev, row);
    }
  }
  return out;
}

namespace {

// An ASF bone name: blanks, commas and parentheses (separators in ASF) become '_'; unique among `taken`.
std::string asfName(std::string name, const Skeleton& taken) {
  for (char& c : name)
    if (c == ' ' || c == '\t' || c == ',' || c == '(' || c == ')') c = '_';
  if (name.empty()) name = "joint";
  std::string out = name;
  for (int k = 2; taken.findJoint(out) >= 0; ++k) out = name + "_" + std::to_string(k);
  return out;
}

Status checkBvhForAsf(const Skeleton& bvh, const Motion& motion) {
  if (auto s = checkInput(bvh, motion); !s) return s.error();
  if (bvh.convention != EulerConvention::kFirstOutermost)
    return makeError("bvhToAsf expects a BVH skeleton (first listed rotation outermost)");
  for (const Joint& j : bvh.joints)
    if (hasLength(j)) return makeError("joint '" + j.name + "' has a length channel, which BVH skeletons do not have");
  return Ok{};
}

constexpr double kAsfSamePoint = 1e-9;  // metres

// The root sits at the origin and moves by TX TY TZ (its OFFSET folded into them); its children start at one
// point: 0 if one of them is there, else the first child's offset.
Eigen::Vector3d asfRootPoint(const Skeleton& bvh) {
  const std::vector<int> rootKids = bvh.children(0);
  Eigen::Vector3d rootPoint = Eigen::Vector3d::Zero();
  if (!rootKids.empty()) rootPoint = bvh.joints[static_cast<size_t>(rootKids[0])].offset;
  for (int k : rootKids)
    if (bvh.joints[static_cast<size_t>(k)].offset.norm() <= kAsfSamePoint) rootPoint.setZero();
  return rootPoint;
}

// The ASF channels of BVH joint i: the root's six; else its translations, then three rotations (or its one or
// two in reverse order: the same matrix under the ASF convention).
std::vector<Channel> asfChannelsOf(const Joint& src, int i) {
  if (i == 0) return {Channel::kTx, Channel::kTy, Channel::kTz, Channel::kRx, Channel::kRy, Channel::kRz};
  std::vector<Channel> channels;
  std::vector<Channel> rot;
  for (Channel c : src.channels)
    if (isRotation(c)) rot.push_back(c);
  const bool fixedRotation = !src.axis.isIdentity(0.0) || !src.rest.isIdentity(0.0);
  if (hasTranslation(src)) channels = {Channel::kTx, Channel::kTy, Channel::kTz};
  if (rot.size() == 3 || fixedRotation) {
    for (Channel c : {Channel::kRx, Channel::kRy, Channel::kRz}) channels.push_back(c);
  } else {
    channels.insert(channels.end(), rot.rbegin(), rot.rend());  // same matrix under the ASF convention
  }
  return channels;
}

// The ASF skeleton of a BVH one, joint by joint in BVH order.
struct AsfSkeletonBuilder {
  AsfSkeletonBuilder(const Skeleton& b, Skeleton& out)
      : bvh(b), a(out), rootPoint(asfRootPoint(b)), newIndex(static_cast<size_t>(b.jointCount()), -1) {}

  const Skeleton& bvh;
  Skeleton& a;
  const Eigen::Vector3d rootPoint;
  std::vector<int> newIndex;  // per BVH joint: its ASF joint
  std::vector<int> source;    // per new joint: its BVH joint, or -1 for an inserted link bone

  void add(int i) {
    const Joint& src = bvh.joints[static_cast<size_t>(i)];
    Joint j;
    j.name = asfName(src.name, a);
    j.tip = i == 0 ? Eigen::Vector3d::Zero() : src.tip;  // an ASF root has no segment
    j.channels = asfChannelsOf(src, i);
    if (i != 0) hang(src, j);
    newIndex[static_cast<size_t>(i)] = a.jointCount();
    a.joints.push_back(std::move(j));
    source.push_back(i);
  }

  // ASF bones chain tip to origin: a joint elsewhere hangs from a dof-less link bone that reaches it.
  void hang(const Joint& src, Joint& j) {
    int parent = newIndex[static_cast<size_t>(src.parent)];
    const Eigen::Vector3d start = src.parent == 0 ? rootPoint : bvh.joints[static_cast<size_t>(src.parent)].tip;
    j.offset = src.offset;
    if ((src.offset - start).norm() > kAsfSamePoint) {
      Joint link;
      link.name = asfName(j.name + "_link", a);
      link.parent = parent;
      link.offset = start;
      link.tip = src.offset - start;
      a.joints.push_back(std::move(link));
      source.push_back(-1);
      parent = a.jointCount() - 1;
      j.offset = src.offset - start;
    }
    j.parent = parent;
  }
};

// One ASF joint's values of a frame from its BVH joint's: translations in the ASF axes (the root's OFFSET folded
// in), three rotations as Euler angles of the same matrix, one or two copied to their axis' slots.
void putAsfJointValues(const Skeleton& bvh, int si, const Joint& j, const double* in, const double* prev, double* row) {
  const Joint& src = bvh.joints[static_cast<size_t>(si)];
  if (hasTranslation(j)) {
    Eigen::Vector3d t = src.axis * channelTranslation(bvh, si, in);
    if (si == 0) t += src.offset;
    for (int k = 0; k < 3; ++k) row[j.firstDof + k] = t[k];
  }
  const int nrot = static_cast<int>(std::count_if(j.channels.begin(), j.channels.end(), isRotation));
  if (nrot == 3) {
    putEuler(localRotation(bvh, si, in), kZyx, j, prev, row);  // M = Rz * Ry * Rx: dof rx ry rz
  } else {
    for (size_t k = 0; k < j.channels.size(); ++k) {  // copy each rotation value to its axis' slot
      if (!isRotation(j.channels[k])) continue;
      for (size_t q = 0; q < src.channels.size(); ++q)
        if (src.channels[q] == j.channels[k])
          row[j.firstDof + static_cast<int>(k)] = in[src.firstDof + static_cast<int>(q)];
    }
  }
}

Motion asfMotionOf(const Skeleton& bvh, const Motion& motion, const Skeleton& a, const std::vector<int>& source) {
  Motion m;
  m.fps = motion.fps;
  m.name = motion.name;
  m.values = RowMatrix::Zero(motion.frameCount(), a.dofCount());
  for (int f = 0; f < motion.frameCount(); ++f) {
    const double* in = motion.values.row(f).data();
    double* row = m.values.row(f).data();
    const double* prev = f > 0 ? m.values.row(f - 1).data() : nullptr;
    for (int ai = 0; ai < a.jointCount(); ++ai) {
      const int si = source[static_cast<size_t>(ai)];
      if (si >= 0) putAsfJointValues(bvh, si, a.joints[static_cast<size_t>(ai)], in, prev, row);
    }
  }
  return m;
}

}  // namespace

Result<Clip> bvhToAsf(const Skeleton& bvh, const Motion& motion) {
  if (auto s = checkBvhForAsf(bvh, motion); !s) return s.error();
  Clip out;
  Skeleton& a = out.skeleton;
  a.name = bvh.name;
  a.convention = EulerConvention::kFirstInnermost;
  a.lengthToMetres = bvh.lengthToMetres;
  a.sourceAnglesInDegrees = true;
  AsfSkeletonBuilder builder(bvh, a);
  for (int i = 0; i < bvh.jointCount(); ++i) builder.add(i);
  a.assignDofIndices();
  out.motion = asfMotionOf(bvh, motion, a, builder.source);
  return out;
}

}  // namespace mm
