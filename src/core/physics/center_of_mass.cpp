#include "core/physics/center_of_mass.h"

#include <cmath>
#include <numbers>
#include <vector>

#include "core/motion/kinematics.h"
#include "core/motion/rotations.h"
#include "core/physics/detail/body_batch.h"

namespace mm {

namespace {
constexpr double kVerticalForward = 1e-6;  // |forward on the floor| below which the heading is kept
constexpr double kFullTurn = 2.0 * std::numbers::pi;

double unwrapTo(double h, double previous) { return h + kFullTurn * std::round((previous - h) / kFullTurn); }
}  // namespace

Eigen::Matrix3d BodyTrajectories::rotation(int frame, int segment) const {
  Eigen::Matrix3d r;
  for (int i = 0; i < 3; ++i)
    for (int c = 0; c < 3; ++c) r(i, c) = rotations(frame, 9 * segment + 3 * i + c);
  return r;
}

BodyTrajectories bodyTrajectories(const BodyModel& body, const Skeleton& skeleton, const Motion& motion) {
  std::unique_ptr<detail::BodyBatchPlan> local;
  const detail::BodyBatchPlan& plan = detail::planFor(body, skeleton, local);
  if (!plan.batched || motion.values.cols() != skeleton.dofCount())
    return bodyTrajectories(body, poseTrack(skeleton, motion), motion.fps);
  const int frames = motion.frameCount();
  BodyTrajectories t;
  t.fps = motion.fps;
  t.segmentCenters.resize(frames, 3 * body.segmentCount());
  t.rotations.resize(frames, 9 * body.segmentCount());
  t.heading.resize(frames);
  std::vector<double> forward(static_cast<size_t>(frames));
  std::vector<double> scratch(plan.joints.size() * detail::kJointScratch * 8);
  const detail::BodyColumns out{t.segmentCenters.data(), t.rotations.data(), t.heading.data(), forward.data(), frames};
  detail::bodyFrames(plan, motion.values.data(), motion.values.cols(), 0, frames, out, scratch.data());
  double previous = 0.0;
  for (int f = 0; f < frames; ++f) {
    if (!(forward[static_cast<size_t>(f)] < kVerticalForward * kVerticalForward))
      previous = unwrapTo(t.heading[f], previous);
    t.heading[f] = previous;
  }
  return t;
}

BodyTrajectories bodyTrajectories(const BodyModel& body, const std::vector<Pose>& poses, double fps) {
  const int frames = static_cast<int>(poses.size());
  const int segs = body.segmentCount();
  BodyTrajectories t;
  t.fps = fps;
  t.segmentCenters.resize(frames, 3 * segs);
  t.rotations.resize(frames, 9 * segs);
  t.heading.resize(frames);
  double previous = 0.0;
  for (int f = 0; f < frames; ++f) {
    const Pose& pose = poses[static_cast<size_t>(f)];
    for (int s = 0; s < segs; ++s) {
      t.segmentCenters.block<1, 3>(f, 3 * s) = body.segmentCenter(s, pose).transpose();
      const int j = body.segments[static_cast<size_t>(s)].rotationJoint;
      const Eigen::Matrix3d& r = pose.rotation[static_cast<size_t>(j)];
      for (int i = 0; i < 3; ++i)
        for (int c = 0; c < 3; ++c) t.rotations(f, 9 * s + 3 * i + c) = r(i, c);
    }
    previous = headingOf(pose.rotation[0], previous);
    t.heading[f] = previous;
  }
  return t;
}

Eigen::MatrixXd centerOfMass(const BodyModel& body, const BodyTrajectories& trajectories) {
  const int frames = trajectories.frameCount();
  Eigen::MatrixXd com = Eigen::MatrixXd::Zero(frames, 3);
  for (int s = 0; s < body.segmentCount(); ++s)
    com += body.segments[static_cast<size_t>(s)].mass * trajectories.segmentCenters.middleCols(3 * s, 3);
  return com / body.totalMass;
}

double headingOf(const Eigen::Matrix3d& rootRotation, double previous) {
  const Eigen::Vector3d f = rootRotation * Eigen::Vector3d::UnitZ();
  if (std::hypot(f.x(), f.z()) < kVerticalForward) return previous;
  return unwrapTo(std::atan2(f.x(), f.z()), previous);  // the representative nearest to the previous heading
}

HeadingTurn headingTurn(const Eigen::VectorXd& heading) {
  HeadingTurn t{Eigen::ArrayXd(heading.size()), Eigen::ArrayXd(heading.size())};
  for (Eigen::Index f = 0; f < heading.size(); ++f) sinCos(heading[f], t.sin[f], t.cos[f]);
  return t;
}

Eigen::MatrixXd toHeadingFrame(const Eigen::MatrixXd& vectors, const HeadingTurn& turn) {
  Eigen::MatrixXd out(vectors.rows(), vectors.cols());
  // Ry(-h): x' = cos h x - sin h z, z' = sin h x + cos h z.
  for (Eigen::Index k = 0; k + 2 < vectors.cols(); k += 3) {
    const auto x = vectors.col(k).array(), z = vectors.col(k + 2).array();
    out.col(k).array() = turn.cos * x - turn.sin * z;
    out.col(k + 1) = vectors.col(k + 1);
    out.col(k + 2).array() = turn.sin * x + turn.cos * z;
  }
  return out;
}

Eigen::MatrixXd toHeadingFrame(const Eigen::MatrixXd& vectors, const Eigen::VectorXd& heading) {
  return toHeadingFrame(vectors, headingTurn(heading));
}

}  // namespace mm
