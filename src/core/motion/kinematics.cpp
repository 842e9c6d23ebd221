#include "core/motion/kinematics.h"

#include <algorithm>
#include <array>
#include <cmath>

#include "core/motion/kinematics_plan.h"
#include "core/motion/rotations.h"

namespace mm {

Eigen::Matrix3d axisRotation(int axis, double radians) {
  static const Eigen::Vector3d kAxes[3] = {Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitY(),
                                           Eigen::Vector3d::UnitZ()};
  return Eigen::AngleAxisd(radians, kAxes[axis]).toRotationMatrix();
}

Eigen::Matrix3d channelRotation(const Skeleton& skeleton, int joint, const double* frame) {
  const Joint& j = skeleton.joints[static_cast<size_t>(joint)];
  Eigen::Matrix3d m = Eigen::Matrix3d::Identity();
  const double* v = frame + j.firstDof;
  const bool firstInnermost = skeleton.convention == EulerConvention::kFirstInnermost;
  for (size_t k = 0; k < j.channels.size(); ++k) {
    const Channel c = j.channels[k];
    if (!isRotation(c)) continue;
    // m <- R m (rows p, q change) or m R (columns p, q change), R the rotation about `axis` (see axisRotation).
    const int axis = channelAxis(c), p = (axis + 1) % 3, q = (axis + 2) % 3;
    double sn, cs;
    sinCos(v[k], sn, cs);
    if (firstInnermost) {
      const Eigen::RowVector3d rp = m.row(p), rq = m.row(q);
      m.row(p) = cs * rp - sn * rq;
      m.row(q) = sn * rp + cs * rq;
    } else {
      const Eigen::Vector3d cp = m.col(p), cq = m.col(q);
      m.col(p) = cs * cp + sn * cq;
      m.col(q) = cs * cq - sn * cp;
    }
  }
  return m;
}

Eigen::Matrix3d localRotation(const Skeleton& skeleton, int joint, const double* frame) {
  const Joint& j = skeleton.joints[static_cast<size_t>(joint)];
  return j.rest * j.axis * channelRotation(skeleton, joint, frame) * j.axis.transpose();
}

Eigen::Vector3d channelTranslation(const Skeleton& skeleton, int joint, const double* frame) {
  const Joint& j = skeleton.joints[static_cast<size_t>(joint)];
  Eigen::Vector3d t = Eigen::Vector3d::Zero();
  for (size_t k = 0; k < j.channels.size(); ++k)
    if (isTranslation(j.channels[k])) t[channelAxis(j.channels[k])] = frame[j.firstDof + static_cast<int>(k)];
  return t;
}

double channelLength(const Skeleton& skeleton, int joint, const double* frame) {
  const Joint& j = skeleton.joints[static_cast<size_t>(joint)];
  for (size_t k = 0; k < j.channels.size(); ++k)
    if (j.channels[k] == Channel::kL) return frame[j.firstDof + static_cast<int>(k)];
  return 0.0;
}

namespace {

using detail::JointPlan;
using detail::planJoint;
using detail::unitOrZero;
using detail::valueAt;

// w <- w * R_axis(radians): the product with an axis rotation changes two columns (see channelRotation).
void rotateColumns(Eigen::Matrix3d& w, int axis, double radians) {
  const int p = (axis + 1) % 3, q = (axis + 2) % 3;
  double sn, cs;
  sinCos(radians, sn, cs);
  const Eigen::Vector3d cp = w.col(p), cq = w.col(q);
  w.col(p) = cs * cp + sn * cq;
  w.col(q) = cs * cq - sn * cp;
}

// Joint i of a pose whose parents are done; `parentLength` is the parent's `l` value (0 without). The world
// rotation parent * rest * C * M * C^-1 is evaluated as ((parent * (rest * C)) * M) * C^T with M applied as
// axis rotations on the columns: no matrix is built for M (it is channelRotation).
void poseJoint(const Skeleton& skeleton, size_t i, const JointPlan& plan, const double* frame, double parentLength,
               Pose& pose) {
  const Joint& j = skeleton.joints[i];
  const Eigen::Vector3d t(valueAt(frame, plan.translationColumn[0]), valueAt(frame, plan.translationColumn[1]),
                          valueAt(frame, plan.translationColumn[2]));
  const double l = valueAt(frame, plan.lengthColumn);
  Eigen::Vector3d local = j.offset + j.axis * t;
  Eigen::Matrix3d w;
  if (j.parent < 0) {
    w = plan.restAxis;
    pose.origin[i] = local;
  } else {
    const size_t p = static_cast<size_t>(j.parent);
    // A parent's `l` dof lengthens its segment and moves the children that sit at its tip.
    if (parentLength != 0.0) local += unitOrZero(skeleton.joints[p].tip) * parentLength;
    w.noalias() = pose.rotation[p] * plan.restAxis;
    pose.origin[i] = pose.origin[p] + pose.rotation[p] * local;
  }
  for (int r = 0; r < plan.rotations; ++r)
    rotateColumns(w, plan.rotationAxis[static_cast<size_t>(r)], frame[plan.rotationColumn[static_cast<size_t>(r)]]);
  if (plan.rotations < 0) {
    const int nc = static_cast<int>(j.channels.size());
    const bool firstInnermost = skeleton.convention == EulerConvention::kFirstInnermost;
    for (int s = 0; s < nc; ++s) {
      const int k = firstInnermost ? nc - 1 - s : s;
      const Channel c = j.channels[static_cast<size_t>(k)];
      if (isRotation(c)) rotateColumns(w, channelAxis(c), frame[j.firstDof + k]);
    }
  }
  pose.rotation[i].noalias() = w * j.axis.transpose();
  pose.tip[i] = pose.origin[i] + pose.rotation[i] * (l != 0.0 ? Eigen::Vector3d(j.tip + unitOrZero(j.tip) * l) : j.tip);
}

void resizePose(size_t n, Pose& pose) {
  pose.rotation.resize(n);
  pose.origin.resize(n);
  pose.tip.resize(n);
}

// Plans of every joint, made once for all frames of a clip: the same arithmetic as computePose, bit for bit.
class PosePlan {
 public:
  explicit PosePlan(const Skeleton& skeleton) : skeleton_(skeleton) {
    for (const Joint& j : skeleton.joints) plans_.push_back(planJoint(skeleton, j));
  }
  void compute(const double* frame, Pose& pose) const {
    const size_t n = plans_.size();
    resizePose(n, pose);
    for (size_t i = 0; i < n; ++i) {
      const int parent = skeleton_.joints[i].parent;
      const double pl = parent < 0 ? 0.0 : valueAt(frame, plans_[static_cast<size_t>(parent)].lengthColumn);
      poseJoint(skeleton_, i, plans_[i], frame, pl, pose);
    }
  }

 private:
  const Skeleton& skeleton_;
  std::vector<JointPlan> plans_;
};

}  // namespace

void computePose(const Skeleton& skeleton, const double* frame, Pose& pose) {
  const size_t n = skeleton.joints.size();
  resizePose(n, pose);
  for (size_t i = 0; i < n; ++i) {
    const int parent = skeleton.joints[i].parent;
    poseJoint(skeleton, i, planJoint(skeleton, skeleton.joints[i]), frame,
              parent < 0 ? 0.0 : channelLength(skeleton, parent, frame), pose);
  }
}

std::vector<Pose> poseTrack(const Skeleton& skeleton, const Motion& motion) {
  const PosePlan plan(skeleton);
  std::vector<Pose> poses(static_cast<size_t>(motion.frameCount()));
  for (int f = 0; f < motion.frameCount(); ++f)
    plan.compute(motion.values.row(f).data(), poses[static_cast<size_t>(f)]);
  return poses;
}

Pose computePose(const Skeleton& skeleton, const double* frame) {
  Pose p;
  computePose(skeleton, frame, p);
  return p;
}

namespace {
template <class Pick>
Eigen::MatrixXd collect(const Skeleton& skeleton, const Motion& motion, Pick pick) {
  const int n = skeleton.jointCount();
  Eigen::MatrixXd out(motion.frameCount(), 3 * n);
  const PosePlan plan(skeleton);
  Pose pose;
  for (int f = 0; f < motion.frameCount(); ++f) {
    plan.compute(motion.values.row(f).data(), pose);
    for (int j = 0; j < n; ++j) out.block<1, 3>(f, 3 * j) = pick(pose, j).transpose();
  }
  return out;
}
}  // namespace

Eigen::MatrixXd jointOrigins(const Skeleton& skeleton, const Motion& motion) {
  return collect(skeleton, motion, [](const Pose& p, int j) { return p.origin[static_cast<size_t>(j)]; });
}

Eigen::MatrixXd jointTips(const Skeleton& skeleton, const Motion& motion) {
  return collect(skeleton, motion, [](const Pose& p, int j) { return p.tip[static_cast<size_t>(j)]; });
}

Eigen::MatrixXd allPoints(const Skeleton& skeleton, const Motion& motion, std::vector<std::string>* names) {
  std::vector<int> tipJoints;
  for (int j = 0; j < skeleton.jointCount(); ++j)
    if (skeleton.joints[static_cast<size_t>(j)].tip.squaredNorm() > 0.0) tipJoints.push_back(j);
  const int n = skeleton.jointCount();
  const int count = n + static_cast<int>(tipJoints.size());
  if (names) {
    names->clear();
    for (const Joint& j : skeleton.joints) names->push_back(j.name);
    for (int j : tipJoints) names->push_back(skeleton.joints[static_cast<size_t>(j)].name + ".tip");
  }
  Eigen::MatrixXd out(motion.frameCount(), 3 * count);
  Pose pose;
  for (int f = 0; f < motion.frameCount(); ++f) {
    computePose(skeleton, motion.values.row(f).data(), pose);
    for (int j = 0; j < n; ++j) out.block<1, 3>(f, 3 * j) = pose.origin[static_cast<size_t>(j)].transpose();
    for (size_t k = 0; k < tipJoints.size(); ++k)
      out.block<1, 3>(f, 3 * (n + static_cast<int>(k))) = pose.tip[static_cast<size_t>(tipJoints[k])].transpose();
  }
  return out;
}

double restHeight(const Skeleton& skeleton) {
  std::vector<double> zeros(static_cast<size_t>(std::max(1, skeleton.dofCount())), 0.0);
  const Pose p = computePose(skeleton, zeros.data());
  double lo = 0.0, hi = 0.0;
  bool first = true;
  auto take = [&](const Eigen::Vector3d& v) {
    if (first) {
      lo = hi = v.y();
      first = false;
    }
    lo = std::min(lo, v.y());
    hi = std::max(hi, v.y());
  };
  for (size_t i = 0; i < p.origin.size(); ++i) {
    take(p.origin[i]);
    take(p.tip[i]);
  }
  return hi - lo;
}

}  // namespace mm
