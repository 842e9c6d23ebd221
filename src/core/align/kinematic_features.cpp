#include "core/align/kinematic_features.h"

#include <Eigen/Geometry>
#include <cmath>

#include "core/align/feature_set.h"
#include "core/motion/kinematics.h"
#include "core/physics/center_of_mass.h"
#include "core/physics/derivative.h"

namespace mm {

namespace {

Eigen::Matrix3d yawRotation(double yaw) { return Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitY()).toRotationMatrix(); }

}  // namespace

std::vector<double> headingYaw(const Skeleton& skeleton, const Motion& motion) {
  std::vector<double> yaw(static_cast<std::size_t>(motion.frameCount()));
  Pose pose;
  double previous = 0.0;
  for (int f = 0; f < motion.frameCount(); ++f) {
    computePose(skeleton, motion.values.row(f).data(), pose);
    previous = headingOf(pose.rotation[0], previous);
    yaw[static_cast<std::size_t>(f)] = previous;
  }
  return yaw;
}

Result<int> findAnyJoint(const Skeleton& skeleton, const std::vector<std::string>& names) {
  for (const std::string& n : names)
    if (const int j = skeleton.findJoint(n); j >= 0) return j;
  std::string list;
  for (const std::string& n : names) list += (list.empty() ? "" : ", ") + n;
  return makeError("skeleton '" + skeleton.name + "' has none of the joints " + list);
}

RowMatrix worldPositions(const Skeleton& skeleton, const Motion& motion, const std::vector<int>& joints) {
  RowMatrix out(motion.frameCount(), 3 * static_cast<int>(joints.size()));
  Pose pose;
  for (int f = 0; f < motion.frameCount(); ++f) {
    computePose(skeleton, motion.values.row(f).data(), pose);
    for (std::size_t k = 0; k < joints.size(); ++k)
      out.block<1, 3>(f, 3 * static_cast<int>(k)) = pose.origin[static_cast<std::size_t>(joints[k])].transpose();
  }
  return out;
}

RowMatrix toHeadingFrame(const RowMatrix& world, const std::vector<double>& yaw, const RowMatrix* floor) {
  RowMatrix out(world.rows(), world.cols());
  for (Eigen::Index t = 0; t < world.rows(); ++t) {
    const Eigen::Matrix3d inv = yawRotation(-yaw[static_cast<std::size_t>(t)]);
    for (Eigen::Index k = 0; k + 2 < world.cols(); k += 3) {
      Eigen::Vector3d v = world.block<1, 3>(t, k).transpose();
      if (floor) v -= Eigen::Vector3d((*floor)(t, 0), 0.0, (*floor)(t, 2));
      out.block<1, 3>(t, k) = (inv * v).transpose();
    }
  }
  return out;
}

Result<RowMatrix> limbFeature(const Skeleton& skeleton, const Motion& motion, bool hands, int order) {
  return limbFeature(skeleton, motion, poseTrack(skeleton, motion), hands, order);
}

Result<RowMatrix> limbFeature(const Skeleton& skeleton, const Motion& motion, const std::vector<Pose>& poses,
                              bool hands, int order) {
  const std::vector<std::string> left = hands ? std::vector<std::string>{"lhand", "LeftHand", "lwrist"}
                                              : std::vector<std::string>{"lfoot", "LeftFoot", "LeftAnkle"};
  const std::vector<std::string> right = hands ? std::vector<std::string>{"rhand", "RightHand", "rwrist"}
                                               : std::vector<std::string>{"rfoot", "RightFoot", "RightAnkle"};
  Result<int> l = findAnyJoint(skeleton, left);
  if (!l) return l.error();
  Result<int> r = findAnyJoint(skeleton, right);
  if (!r) return r.error();
  if (motion.frameCount() == 0) return RowMatrix(0, 6);
  // The two joints, the root and the heading (as worldPositions and headingYaw give them) from the poses.
  const int frames = motion.frameCount();
  if (poses.size() != static_cast<std::size_t>(frames))
    return makeError("limb feature: " + std::to_string(poses.size()) + " poses for " + std::to_string(frames) +
                     " frames");
  RowMatrix world(frames, 6), root(frames, 3);
  std::vector<double> yaw(static_cast<std::size_t>(frames));
  double previous = 0.0;
  for (int f = 0; f < frames; ++f) {
    const Pose& pose = poses[static_cast<std::size_t>(f)];
    world.block<1, 3>(f, 0) = pose.origin[static_cast<std::size_t>(*l)].transpose();
    world.block<1, 3>(f, 3) = pose.origin[static_cast<std::size_t>(*r)].transpose();
    root.row(f) = pose.origin[0].transpose();
    previous = headingOf(pose.rotation[0], previous);
    yaw[static_cast<std::size_t>(f)] = previous;
  }
  if (order == 0) return toHeadingFrame(world, yaw, &root);
  return toHeadingFrame(RowMatrix(savitzkyGolay(world, motion.fps, order)), yaw, nullptr);
}

Result<RowMatrix> rotationFeature(const Skeleton& skeleton, const Motion& motion) {
  std::vector<int> joints;
  for (int j = 0; j < skeleton.jointCount(); ++j)
    for (Channel c : skeleton.joints[static_cast<std::size_t>(j)].channels)
      if (isRotation(c)) {
        joints.push_back(j);
        break;
      }
  if (joints.empty()) return makeError("skeleton '" + skeleton.name + "' has no rotation channels");
  RowMatrix out(motion.frameCount(), 3 * static_cast<int>(joints.size()));
  for (int f = 0; f < motion.frameCount(); ++f) {
    const double* frame = motion.values.row(f).data();
    for (std::size_t k = 0; k < joints.size(); ++k) {
      const int j = joints[k];
      Eigen::Matrix3d r = localRotation(skeleton, j, frame);
      if (j == 0) r = yawRotation(-headingOf(r, 0.0)) * r;
      const Eigen::AngleAxisd aa(r);
      out.block<1, 3>(f, 3 * static_cast<int>(k)) = (aa.axis() * aa.angle()).transpose();
    }
  }
  return out;
}

void registerKinematicFeatures(FeatureExtractor& ex) {
  const char* kOrders[3] = {"pos", "vel", "acc"};
  for (int order = 0; order < 3; ++order) {
    ex.registerPoseFeature(std::string("hands_") + kOrders[order],
                           [order](const Skeleton& s, const Motion& m, const std::vector<Pose>& poses) {
                             return limbFeature(s, m, poses, true, order);
                           });
    ex.registerPoseFeature(std::string("feet_") + kOrders[order],
                           [order](const Skeleton& s, const Motion& m, const std::vector<Pose>& poses) {
                             return limbFeature(s, m, poses, false, order);
                           });
  }
  ex.registerFeature("rotations", rotationFeature);
}

}  // namespace mm
