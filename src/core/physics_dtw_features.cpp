// The physics features of the DTW feature set (com_pos, com_vel, com_acc, angmom), from physics_features.h.
#include <Eigen/Core>

#include "core/center_of_mass.h"
#include "core/feature_set.h"
#include "core/kinematic_features.h"
#include "core/physics_features.h"

namespace mm {

namespace {

enum class PhysicsQuantity { kPosition, kVelocity, kAcceleration, kSegmentMomentum };

Result<RowMatrix> physicsFeature(const Skeleton& skeleton, const Motion& motion, PhysicsQuantity what) {
  PhysicsOptions opt;
  opt.segmentMomenta = what == PhysicsQuantity::kSegmentMomentum;
  opt.angularMomentum = what == PhysicsQuantity::kSegmentMomentum;
  Result<PhysicsFeatures> f = computePhysicsFeatures(skeleton, motion, opt);
  if (!f) return f.error();
  switch (what) {
    case PhysicsQuantity::kVelocity: return RowMatrix(f->localComVelocity);
    case PhysicsQuantity::kAcceleration: return RowMatrix(f->localComAcceleration);
    case PhysicsQuantity::kSegmentMomentum: return RowMatrix(f->segmentAngularMomentum);
    case PhysicsQuantity::kPosition: break;
  }
  // CoM relative to the root's floor point, in the heading frame.
  const RowMatrix root = worldPositions(skeleton, motion, {0});
  Eigen::MatrixXd rel = f->com;
  rel.col(0) -= root.col(0);
  rel.col(2) -= root.col(2);
  return RowMatrix(toHeadingFrame(rel, f->heading));
}

}  // namespace

void registerPhysicsFeatures(FeatureExtractor& ex) {
  const std::pair<const char*, PhysicsQuantity> kFeatures[] = {{"com_pos", PhysicsQuantity::kPosition},
                                                               {"com_vel", PhysicsQuantity::kVelocity},
                                                               {"com_acc", PhysicsQuantity::kAcceleration},
                                                               {"angmom", PhysicsQuantity::kSegmentMomentum}};
  for (const auto& [name, what] : kFeatures)
    ex.registerFeature(name, [what = what](const Skeleton& s, const Motion& m) { return physicsFeature(s, m, what); });
}

}  // namespace mm
