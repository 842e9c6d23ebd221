#include "core/morph/dof_codec.h"

#include <cmath>
#include <numbers>

namespace mm {

namespace {
constexpr double kDegPerRad = 180.0 / std::numbers::pi;
}

bool sameChannelLayout(const Skeleton& a, const Skeleton& b) {
  if (a.joints.size() != b.joints.size()) return false;
  for (size_t i = 0; i < a.joints.size(); ++i)
    if (!iequals(a.joints[i].name, b.joints[i].name) || a.joints[i].channels != b.joints[i].channels ||
        a.joints[i].parent != b.joints[i].parent)
      return false;
  return a.convention == b.convention;
}

Result<DofCodec> DofCodec::make(const Skeleton& skeleton, Representation representation) {
  DofCodec c;
  c.representation_ = representation;
  c.skeleton_ = skeleton;
  c.columnIsRotation_.assign(static_cast<size_t>(skeleton.dofCount()), false);
  for (const Joint& j : skeleton.joints)
    for (size_t k = 0; k < j.channels.size(); ++k) {
      const int col = j.firstDof + static_cast<int>(k);
      if (isRotation(j.channels[k])) {
        c.columnIsRotation_[static_cast<size_t>(col)] = true;
        c.rotationColumns_.push_back(col);
      }
    }
  if (representation == Representation::kEuler) {
    c.width_ = skeleton.dofCount();
    for (const Joint& j : skeleton.joints)
      for (Channel ch : j.channels) c.names_.push_back(j.name + "." + std::string(channelName(ch)));
    return c;
  }
  auto layout = quatLayout(skeleton);
  if (!layout) return layout.error();
  c.quat_ = std::move(*layout);
  c.width_ = c.quat_.width();
  for (int col : c.quat_.channelColumns) {
    for (const Joint& j : skeleton.joints)
      for (size_t k = 0; k < j.channels.size(); ++k)
        if (j.firstDof + static_cast<int>(k) == col)
          c.names_.push_back(j.name + "." + std::string(channelName(j.channels[k])));
  }
  for (int joint : c.quat_.rotationJoints)
    for (const char* q : {".q.w", ".q.x", ".q.y", ".q.z"})
      c.names_.push_back(skeleton.joints[static_cast<size_t>(joint)].name + q);
  return c;
}

Result<Eigen::MatrixXd> DofCodec::encode(const Motion& motion, const Eigen::VectorXd* hemisphere) const {
  if (motion.values.cols() != skeleton_.dofCount())
    return makeError("motion has " + std::to_string(motion.values.cols()) + " values a frame, the skeleton " +
                     std::to_string(skeleton_.dofCount()));
  const Eigen::Index frames = motion.values.rows();
  Eigen::MatrixXd out(frames, width_);
  if (representation_ == Representation::kEuler) {
    for (Eigen::Index c = 0; c < width_; ++c) {
      const double s = columnIsRotation_[static_cast<size_t>(c)] ? kDegPerRad : kCentimetresPerMetre;
      out.col(c) = motion.values.col(c) * s;
    }
    return out;
  }
  auto q = toQuatMotion(skeleton_, motion);
  if (!q) return q.error();
  alignHemispheres(*q);
  const int channels = quat_.channelCount();
  for (int c = 0; c < channels; ++c) out.col(c) = q->values.col(c) * kCentimetresPerMetre;
  for (int r = 0; r < quat_.rotationCount(); ++r) {
    const int col = quat_.quatColumn(r);
    double sign = 1.0;
    if (hemisphere && frames > 0) {
      double dot = 0.0;
      for (int k = 0; k < 4; ++k) dot += q->values(0, col + k) * (*hemisphere)[col + k];
      if (dot < 0.0) sign = -1.0;
    }
    for (int k = 0; k < 4; ++k) out.col(col + k) = q->values.col(col + k) * (sign * kQuaternionScale);
  }
  return out;
}

Motion DofCodec::decode(const Eigen::MatrixXd& values, double fps, const double* seed) const {
  const Eigen::Index frames = values.rows();
  Motion m;
  m.fps = fps;
  if (representation_ == Representation::kEuler) {
    m.values.resize(frames, width_);
    for (Eigen::Index c = 0; c < width_; ++c) {
      const double s = columnIsRotation_[static_cast<size_t>(c)] ? kDegPerRad : kCentimetresPerMetre;
      m.values.col(c) = values.col(c) / s;
    }
    return m;
  }
  QuatMotion q;
  q.layout = quat_;
  q.fps = fps;
  q.values.resize(frames, quat_.width());
  const int channels = quat_.channelCount();
  for (int c = 0; c < channels; ++c) q.values.col(c) = values.col(c) / kCentimetresPerMetre;
  for (Eigen::Index f = 0; f < frames; ++f)
    for (int r = 0; r < quat_.rotationCount(); ++r) {
      const int col = quat_.quatColumn(r);
      Eigen::Quaterniond v(values(f, col), values(f, col + 1), values(f, col + 2), values(f, col + 3));
      if (v.norm() < 1e-12) v = Eigen::Quaterniond::Identity();
      q.setQuat(static_cast<int>(f), r, v.normalized());
    }
  return toMotion(q, seed);
}

}  // namespace mm
