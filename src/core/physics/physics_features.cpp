#include "core/physics/physics_features.h"

#include <cmath>
#include <string>

#include "core/physics/angular_momentum.h"
#include "core/physics/center_of_mass.h"

namespace mm {

namespace {
Status checkMotion(const Skeleton& skeleton, const Motion& motion) {
  if (!(motion.fps > 0.0) || !std::isfinite(motion.fps))
    return makeError("motion '" + motion.name + "': frame rate must be positive, got " + std::to_string(motion.fps));
  if (motion.values.cols() != skeleton.dofCount())
    return makeError("motion '" + motion.name + "' has " + std::to_string(motion.values.cols()) +
                     " values a frame, skeleton '" + skeleton.name + "' expects " +
                     std::to_string(skeleton.dofCount()));
  return okStatus();
}
}  // namespace

namespace {
PhysicsFeatures featuresOf(const BodyModel& body, const BodyTrajectories& t, const Motion& motion,
                           const PhysicsOptions& options) {
  PhysicsFeatures out;
  out.fps = motion.fps;
  out.com = centerOfMass(body, t);
  out.comVelocity = savitzkyGolay(out.com, motion.fps, 1, options.filter);
  out.comAcceleration = savitzkyGolay(out.com, motion.fps, 2, options.filter);
  out.heading = t.heading;
  const HeadingTurn turn = headingTurn(t.heading);
  out.localComVelocity = toHeadingFrame(out.comVelocity, turn);
  out.localComAcceleration = toHeadingFrame(out.comAcceleration, turn);
  if (options.angularMomentum) {
    const AngularMomentum l = angularMomentum(body, t, out.com, options.filter);
    out.angularMomentum = l.body;
    out.localAngularMomentum = toHeadingFrame(l.body, turn);
    if (options.segmentMomenta) out.segmentAngularMomentum = toHeadingFrame(l.segments, turn);
  }
  out.flight = detectFlight(out.comAcceleration, motion.fps, options.flight);
  return out;
}
}  // namespace

Result<PhysicsFeatures> computePhysicsFeatures(const BodyModel& body, const Skeleton& skeleton, const Motion& motion,
                                               const PhysicsOptions& options) {
  if (Status s = checkMotion(skeleton, motion); !s) return s.error();
  return featuresOf(body, bodyTrajectories(body, skeleton, motion), motion, options);
}

Result<PhysicsFeatures> computePhysicsFeatures(const BodyModel& body, const Skeleton& skeleton, const Motion& motion,
                                               const std::vector<Pose>& poses, const PhysicsOptions& options) {
  if (Status s = checkMotion(skeleton, motion); !s) return s.error();
  if (poses.size() != static_cast<size_t>(motion.frameCount()))
    return makeError("motion '" + motion.name + "': " + std::to_string(poses.size()) + " poses for " +
                     std::to_string(motion.frameCount()) + " frames");
  return featuresOf(body, bodyTrajectories(body, poses, motion.fps), motion, options);
}

Result<PhysicsFeatures> computePhysicsFeatures(const Skeleton& skeleton, const Motion& motion,
                                               const PhysicsOptions& options) {
  Result<BodyModel> body = buildBodyModel(skeleton, options.body);
  if (!body) return body.error();
  return computePhysicsFeatures(*body, skeleton, motion, options);
}

Result<Eigen::MatrixXd> comAccelerationFeature(const Skeleton& skeleton, const Motion& motion,
                                               const PhysicsOptions& options) {
  PhysicsOptions o = options;
  o.segmentMomenta = false;
  o.angularMomentum = false;
  Result<PhysicsFeatures> f = computePhysicsFeatures(skeleton, motion, o);
  if (!f) return f.error();
  return std::move(f->localComAcceleration);
}

Result<Eigen::MatrixXd> angularMomentumFeature(const Skeleton& skeleton, const Motion& motion,
                                               const PhysicsOptions& options) {
  PhysicsOptions o = options;
  o.segmentMomenta = false;
  Result<PhysicsFeatures> f = computePhysicsFeatures(skeleton, motion, o);
  if (!f) return f.error();
  return std::move(f->localAngularMomentum);
}

}  // namespace mm
