#include "core/io/skeleton_builder.h"

#include <cmath>
#include <numbers>

#include "core/motion/kinematics.h"

namespace mm {

Eigen::Matrix3d eulerFirstInnermost(const Eigen::Vector3d& anglesXyz, const int order[3]) {
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  for (int i = 0; i < 3; ++i) m = axisRotation(order[i], anglesXyz[order[i]]) * m;
  return m;
}

namespace {

double limitToSi(double v, Channel c, double angleScale, double lengthScale) {
  if (std::isinf(v)) return v;
  return v * (isRotation(c) ? angleScale : lengthScale);
}

std::vector<std::pair<double, double>> limitsToSi(const RawAsfBone& b, double angleScale, double lengthScale) {
  std::vector<std::pair<double, double>> out;
  for (size_t k = 0; k < b.limits.size(); ++k)
    out.emplace_back(limitToSi(b.limits[k].first, b.dofs[k], angleScale, lengthScale),
                     limitToSi(b.limits[k].second, b.dofs[k], angleScale, lengthScale));
  return out;
}

Eigen::Vector3d unitOrZero(const Eigen::Vector3d& v) {
  const double n = v.stableNorm();  // no overflow for huge components
  return n > 0.0 && std::isfinite(n) ? Eigen::Vector3d(v / n) : Eigen::Vector3d::Zero();
}

}  // namespace

Result<Skeleton> buildSkeleton(const RawAsf& raw) {
  if (Status st = raw.validate(); !st) return st.error();
  Result<AsfTree> treeResult = resolveHierarchy(raw);
  if (!treeResult) return treeResult.error();
  const AsfTree& tree = treeResult.value();

  const double toMetres = raw.lengthToMetres();
  const double angleScale = raw.degrees ? std::numbers::pi / 180.0 : 1.0;
  Skeleton s;
  s.name = raw.name;
  s.lengthToMetres = toMetres;
  s.sourceAnglesInDegrees = raw.degrees;
  s.convention = EulerConvention::kFirstInnermost;
  s.joints.reserve(raw.bones.size() + 1);

  Joint root;
  root.name = "root";
  root.channels = raw.rootOrder;
  int order[3];
  parseAxisOrder(raw.rootAxis, order);
  root.rest = eulerFirstInnermost(raw.rootOrientation * angleScale, order);
  s.joints.push_back(root);

  std::vector<int> jointOfBone(raw.bones.size(), -1);
  for (int b : tree.order) {
    const RawAsfBone& bone = raw.bones[static_cast<size_t>(b)];
    Joint j;
    j.name = bone.name;
    const int pb = tree.parent[static_cast<size_t>(b)];
    if (pb < 0) {
      j.parent = 0;
      j.offset = raw.rootPosition * toMetres;
    } else {
      const RawAsfBone& parent = raw.bones[static_cast<size_t>(pb)];
      j.parent = jointOfBone[static_cast<size_t>(pb)];
      j.offset = unitOrZero(parent.direction) * parent.length * toMetres;
    }
    j.tip = unitOrZero(bone.direction) * bone.length * toMetres;
    parseAxisOrder(bone.axisOrder, order);
    j.axis = eulerFirstInnermost(bone.axis * angleScale, order);
    j.channels = bone.dofs;
    j.limits = limitsToSi(bone, angleScale, toMetres);
    jointOfBone[static_cast<size_t>(b)] = static_cast<int>(s.joints.size());
    s.joints.push_back(std::move(j));
  }
  s.assignDofIndices();
  // Units can blow finite file values up (e.g. length 1e-300): refuse what no metre-based code can use, and
  // lengths beyond kMaxBoneMetres, whose conversion back to file units (writeAsf) could overflow.
  for (size_t i = 0; i < s.joints.size(); ++i) {
    const Joint& j = s.joints[i];
    const bool finite = j.offset.allFinite() && j.tip.allFinite() && j.axis.allFinite() && j.rest.allFinite();
    const bool sane = finite && j.offset.lpNorm<Eigen::Infinity>() <= kMaxBoneMetres &&
                      j.tip.lpNorm<Eigen::Infinity>() <= kMaxBoneMetres;
    if (sane) continue;
    const RawAsfBone* b = nullptr;
    for (const RawAsfBone& bone : raw.bones)
      if (bone.name == j.name) b = &bone;
    std::string what = "bone '" + j.name + "' is ";
    what += finite ? "longer than " + std::to_string(static_cast<long long>(kMaxBoneMetres)) + " m"
                   : "not finite in metres";
    what += " (length unit " + std::to_string(raw.length) + "); expected lengths and angles that fit a double ";
    what += "after unit conversion, and bones of at most " + std::to_string(static_cast<long long>(kMaxBoneMetres)) +
            " m (check the :units length and the bone lengths)";
    return makeError(raw.file, b ? b->nameLine : raw.rootLine, b ? b->nameColumn : 1, std::move(what));
  }
  return s;
}

}  // namespace mm
