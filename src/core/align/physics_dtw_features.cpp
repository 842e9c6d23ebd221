// The physics features of the DTW feature set (com_pos, com_vel, com_acc, angmom), from physics_features.h.
#include <Eigen/Core>

#include "core/align/feature_set.h"
#include "core/align/kinematic_features.h"
#include "core/physics/center_of_mass.h"
#include "core/physics/physics_features.h"

namespace mm {

namespace {

enum class PhysicsQuantity { kPosition, kVelocity, kAcceleration, kSegmentMomentum };

Result<RowMatrix> physicsFeature(const Skeleton& skeleton, const Motion& motion, const std::vector<Pose>& poses,
                                 PhysicsQuantity what) {
  PhysicsOptions opt;
  opt.segmentMomenta = what == PhysicsQuantity::kSegmentMomentum;
  opt.angularMomentum = what == PhysicsQuantity::kSegmentMomentum;
  Result<BodyModel> body = buildBodyModel(skeleton, opt.body);
  if (!body) return body.error();
  Result<PhysicsFeatures> f = computePhysicsFeatures(*body, skeleton, motion, poses, opt);
  if (!f) return f.error();
  switch (what) {
    case PhysicsQuantity::kVelocity:
      return RowMatrix(f->localComVelocity);
    case PhysicsQuantity::kAcceleration:
      return RowMatrix(f->localComAcceleration);
    case PhysicsQuantity::kSegmentMomentum:
      return RowMatrix(f->segmentAngularMomentum);
    case PhysicsQuantity::kPosition:
      break;
  }
  // CoM relative to the root's floor point, in the heading frame.
  Eigen::MatrixXd rel = f->com;
  for (Eigen::Index r = 0; r < rel.rows(); ++r) {
    const Eigen::Vector3d& root = poses[static_cast<std::size_t>(r)].origin[0];
    rel(r, 0) -= root.x();
    rel(r, 2) -= root.z();
  }
  return RowMatrix(toHeadingFrame(rel, f->heading));
}

}  // namespace

void registerPhysicsFeatures(FeatureExtractor& ex) {
  const std::pair<const char*, PhysicsQuantity> kFeatures[] = {{"com_pos", PhysicsQuantity::kPosition},
                                                               {"com_vel", PhysicsQuantity::kVelocity},
                                                               {"com_acc", PhysicsQuantity::kAcceleration},
                                                               {"angmom", PhysicsQuantity::kSegmentMomentum}};
  for (const auto& [name, what] : kFeatures)
    ex.registerPoseFeature(name, [what = what](const Skeleton& s, const Motion& m, const std::vector<Pose>& poses) {
      return physicsFeature(s, m, poses, what);
    });
}

}  // namespace mm
