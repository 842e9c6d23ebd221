#include "core/motion/two_bone_ik.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>
#include <utility>
#include <vector>

#include "core/motion/kinematics.h"

namespace mm {

namespace {

constexpr double kIkTinyMetres = 1e-12;  // shorter vectors have no usable direction

// The middle joint's hinge in one pose: |c - a|^2 = base + 2 amplitude cos(t - straightTurn) for a knee turn t
// about `axis` (see the header).
struct IkHinge {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitX();  // n, world, unit
  double base = 0.0;                                // |u|^2 + |v|^2 + 2 k
  double amplitude = 0.0;                           // hypot(A, B)
  double straightTurn = 0.0;                        // the turn that straightens the chain, in (-pi, pi]
  double fullReach() const { return std::sqrt(std::max(0.0, base + 2.0 * amplitude)); }
  double smallestReach() const { return std::sqrt(std::max(0.0, base - 2.0 * amplitude)); }
};

IkHinge ikHingeOf(const Skeleton& skeleton, const TwoBoneChain& chain, const Pose& pose) {
  const size_t upper = static_cast<size_t>(chain.upper), middle = static_cast<size_t>(chain.middle);
  const Eigen::Vector3d u = pose.origin[middle] - pose.origin[upper];
  const Eigen::Vector3d v = pose.origin[static_cast<size_t>(chain.end)] - pose.origin[middle];
  const Joint& joint = skeleton.joints[middle];
  const Eigen::Matrix3d channelFrame = pose.rotation[upper] * joint.rest * joint.axis;  // world axes of M
  IkHinge h;
  const Eigen::Vector3d normal = u.cross(v);
  if (chain.middleLayout.count == 1) h.axis = channelFrame.col(chain.middleLayout.axis[0]).normalized();
  else if (normal.norm() > kTwoBoneStraightSine * u.norm() * v.norm()) h.axis = normal.normalized();
  else h.axis = channelFrame.col(0).normalized();
  const Eigen::Vector3d along = h.axis.dot(v) * h.axis;
  const Eigen::Vector3d across = v - along;
  const double a = u.dot(across), b = u.dot(h.axis.cross(across));
  h.base = u.squaredNorm() + v.squaredNorm() + 2.0 * u.dot(along);
  h.amplitude = std::hypot(a, b);
  h.straightTurn = std::atan2(b, a);
  return h;
}

double ikWrapPi(double x) {
  x = std::remainder(x, 2.0 * std::numbers::pi);
  return x <= -std::numbers::pi ? x + 2.0 * std::numbers::pi : x;
}

// The knee turn about the hinge that puts c at `reach` from a, on the input's side of the straight leg.
double ikKneeTurn(const IkHinge& h, double reach) {
  if (!(h.amplitude > kIkTinyMetres * kIkTinyMetres)) return 0.0;  // hinge along a bone: the turn changes nothing
  const double cosine = std::clamp((reach * reach - h.base) / (2.0 * h.amplitude), -1.0, 1.0);
  const double bend = std::acos(cosine);                                   // |deviation from straight| at that reach
  const double inputSide = ikWrapPi(-h.straightTurn) >= 0.0 ? 1.0 : -1.0;  // the input's deviation, 0 - straightTurn
  return ikWrapPi(h.straightTurn + inputSide * bend);
}

// Writes the channels of `joint` so that its rotation relative to its parent is `local`.
void ikWriteLocal(const Skeleton& skeleton, int joint, const RotationLayout& layout, const Eigen::Matrix3d& local,
                  const std::vector<double>& before, double* frame) {
  quaternionToEuler(layout, channelQuaternionOfLocal(skeleton, joint, local), before.data(), frame);
}

bool ikChainFits(const Skeleton& skeleton, const TwoBoneChain& c) {
  const int n = skeleton.jointCount();
  if (c.upper < 1 || c.middle < 0 || c.end < 0 || c.upper >= n || c.middle >= n || c.end >= n) return false;
  return skeleton.joints[static_cast<size_t>(c.middle)].parent == c.upper &&
         skeleton.joints[static_cast<size_t>(c.end)].parent == c.middle && c.upperLayout.count > 0 &&
         c.middleLayout.count > 0;
}

}  // namespace

Eigen::Quaterniond channelQuaternionOfLocal(const Skeleton& skeleton, int joint, const Eigen::Matrix3d& local) {
  const Joint& j = skeleton.joints[static_cast<size_t>(joint)];
  const Eigen::Matrix3d m = j.axis.transpose() * j.rest.transpose() * local * j.axis;
  return Eigen::Quaterniond(m).normalized();
}

Result<TwoBoneChain> twoBoneChain(const Skeleton& skeleton, int end) {
  if (end < 0 || end >= skeleton.jointCount())
    return makeError("two-bone IK: joint " + std::to_string(end) + " is not in the skeleton '" + skeleton.name + "'");
  const std::string& name = skeleton.joints[static_cast<size_t>(end)].name;
  TwoBoneChain c;
  c.end = end;
  c.middle = skeleton.joints[static_cast<size_t>(end)].parent;
  c.upper = c.middle < 0 ? -1 : skeleton.joints[static_cast<size_t>(c.middle)].parent;
  if (c.upper < 0) return makeError("two-bone IK: the joint '" + name + "' has fewer than two ancestors");
  if (c.upper == 0)
    return makeError("two-bone IK: the chain of '" + name + "' would turn the root, which moves the whole body");
  auto upperLayout = rotationLayout(skeleton, c.upper);
  if (!upperLayout.ok()) return upperLayout.error();
  auto middleLayout = rotationLayout(skeleton, c.middle);
  if (!middleLayout.ok()) return middleLayout.error();
  c.upperLayout = *upperLayout;
  c.middleLayout = *middleLayout;
  for (const auto& [joint, layout] : {std::pair{c.upper, c.upperLayout}, std::pair{c.middle, c.middleLayout}})
    if (layout.count == 0)
      return makeError("two-bone IK: the joint '" + skeleton.joints[static_cast<size_t>(joint)].name +
                       "' of the chain of '" + name + "' has no rotation channel");
  return c;
}

double twoBoneFullReach(const Skeleton& skeleton, const TwoBoneChain& chain, const double* frame) {
  return ikHingeOf(skeleton, chain, computePose(skeleton, frame)).fullReach();
}

Result<TwoBoneIkResult> solveTwoBoneIk(const Skeleton& skeleton, const TwoBoneChain& chain,
                                       const Eigen::Vector3d& target, double* frame, const TwoBoneIkOptions& options) {
  if (!ikChainFits(skeleton, chain) || frame == nullptr)
    return makeError("two-bone IK: the chain does not fit the skeleton '" + skeleton.name +
                     "' (make it with twoBoneChain)");
  if (!target.allFinite()) return makeError("two-bone IK: the target is not finite");
  if (!(options.maxExtension > 0.0 && options.maxExtension <= 1.0))
    return makeError("two-bone IK: maxExtension must be in (0, 1], not " + std::to_string(options.maxExtension));
  const size_t upper = static_cast<size_t>(chain.upper), end = static_cast<size_t>(chain.end);
  const std::vector<double> before(frame, frame + skeleton.dofCount());  // the continuity reference of the angles
  Pose pose = computePose(skeleton, frame);
  const Eigen::Vector3d a = pose.origin[upper];
  const IkHinge hinge = ikHingeOf(skeleton, chain, pose);
  TwoBoneIkResult r;
  r.fullReachMetres = hinge.fullReach();
  const double wanted = (target - a).norm();
  // Never straighter than maxExtension, even when the hinge's smallest reach is beyond it.
  r.reachMetres = std::min(std::max(wanted, hinge.smallestReach()), options.maxExtension * r.fullReachMetres);
  r.clamped = r.reachMetres != wanted;

  // Knee: a turn about its hinge, applied to its rotation relative to the upper joint.
  const Eigen::Matrix3d turn = Eigen::AngleAxisd(ikKneeTurn(hinge, r.reachMetres), hinge.axis).toRotationMatrix();
  const Eigen::Matrix3d& upperWorld = pose.rotation[upper];
  ikWriteLocal(skeleton, chain.middle, chain.middleLayout,
               upperWorld.transpose() * turn * pose.rotation[static_cast<size_t>(chain.middle)], before, frame);

  // Hip: the shortest rotation that carries the new c onto the ray from a through the target.
  computePose(skeleton, frame, pose);
  const Eigen::Vector3d reached = pose.origin[end] - a;
  const Eigen::Vector3d goal = wanted > kIkTinyMetres ? Eigen::Vector3d(target - a) : reached;
  if (reached.norm() > kIkTinyMetres && goal.norm() > kIkTinyMetres) {
    const Eigen::Matrix3d swing = Eigen::Quaterniond::FromTwoVectors(reached, goal).toRotationMatrix();
    const Eigen::Matrix3d& parentWorld = pose.rotation[static_cast<size_t>(skeleton.joints[upper].parent)];
    ikWriteLocal(skeleton, chain.upper, chain.upperLayout, parentWorld.transpose() * swing * pose.rotation[upper],
                 before, frame);
    computePose(skeleton, frame, pose);
  }
  r.residualMetres = (pose.origin[end] - target).norm();
  return r;
}

}  // namespace mm
