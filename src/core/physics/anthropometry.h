// Segment masses, centres of mass and inertia of the human body (de Leva 1996), mapped onto the 31-joint ASF
// skeleton shared by CMU and HDM05.
//
// A body segment is a line between two world points of the pose (joint origins and tips, or the midpoint of
// two of them): the CoM lies at `comFraction` of the way from `origin` to `end` (de Leva measures it from the
// origin landmark). The segment turns with one joint (`rotationJoint`): its principal axes of inertia are fixed
// in that joint's frame, taken at the rest pose as
//   longitudinal = unit(end - origin),
//   transverse   = the body's left-right axis (ASF rest X) made orthogonal to the longitudinal axis,
//   sagittal     = transverse x longitudinal (front-back axis),
// with moments m (r * length)^2, r = de Leva's radius of gyration as a fraction of the rest segment length.
// De Leva's "sagittal" column is the radius about the front-back axis (normal to the frontal plane), "transverse"
// about the left-right axis; see the comment in anthropometry.cpp for the table and the mapping.
#pragma once

#include <Eigen/Core>
#include <memory>
#include <string>
#include <vector>

#include "core/base/error.h"
#include "core/motion/kinematics.h"
#include "core/motion/skeleton.h"

namespace mm {

enum class Sex { kMale, kFemale };

// A world point of the pose: a joint's origin or tip, or the midpoint of two such points (b >= 0).
struct PosePoint {
  int a = -1;
  bool aTip = false;
  int b = -1;  // -1: just point a
  bool bTip = false;

  Eigen::Vector3d at(const Pose& pose) const;
};

struct BodySegment {
  std::string name;  // "head", "upper_trunk", "left_thigh", ...
  PosePoint origin;  // de Leva's origin landmark
  PosePoint end;     // de Leva's end landmark
  int rotationJoint = 0;
  double mass = 0.0;                                   // kg
  double comFraction = 0.0;                            // CoM at origin + comFraction * (end - origin)
  double restLength = 0.0;                             // |end - origin| in the rest pose, metres
  Eigen::Vector3d inertia = Eigen::Vector3d::Zero();   // principal moments about the CoM: sagittal, transverse,
                                                       // longitudinal axis, kg m^2
  Eigen::Matrix3d axes = Eigen::Matrix3d::Identity();  // columns: those axes in the rotation joint's frame
};

struct BodyOptions {
  double massKg = 75.0;
  Sex sex = Sex::kMale;
};

namespace detail {
struct BodyBatchPlan;
}

struct BodyModel {
  std::vector<BodySegment> segments;
  double totalMass = 0.0;  // sum of the segment masses (= BodyOptions::massKg)
  // The batched kinematics plan of the skeleton the model was built from (body_batch.h), made once by
  // buildBodyModel; used while the skeleton and segments given with the model still match it.
  std::shared_ptr<const detail::BodyBatchPlan> batchPlan;

  int segmentCount() const { return static_cast<int>(segments.size()); }
  // Segment CoM in the given pose.
  Eigen::Vector3d segmentCenter(int s, const Pose& pose) const;
  // Principal axes of segment s in world coordinates (columns), in the given pose.
  Eigen::Matrix3d segmentAxes(int s, const Pose& pose) const;
};

// Builds the 16-segment model for an ASF skeleton with the CMU/HDM05 bone names. An Error names the missing
// bones when the skeleton does not have them (e.g. a BVH with other joint names), or a non-positive mass.
Result<BodyModel> buildBodyModel(const Skeleton& skeleton, const BodyOptions& options = {});

}  // namespace mm
