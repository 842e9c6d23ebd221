#include "core/physics/foot_plant.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <string_view>
#include <vector>

#include "core/motion/kinematics.h"
#include "core/motion/rotations.h"
#include "core/motion/two_bone_ik.h"
#include "core/physics/detail/foot_plant_spans.h"

namespace mm {

namespace {

constexpr double kPlantCmPerMetre = 100.0;
constexpr double kPlantTinyMetres = 1e-12;  // shorter vectors have no usable direction

// One side's leg: its foot points (rows of the mask, -1 when absent), joints and reach.
struct PlantLeg {
  int anklePoint = -1;
  int ballPoint = -1;
  int ankle = -1;  // the chain's end joint
  int ball = -1;   // -1 without a ball point
  TwoBoneChain chain;
  RotationLayout footLayout;     // the ankle joint's rotation channels (the foot turns to aim the ball)
  double allowedReach = 0.0;     // metres, hip to ankle
  double ikExtension = 1.0;      // allowedReach / the chain's full reach
  std::vector<double> ballHold;  // per frame, detail::plantBallHold (empty without a ball point)
};

Error plantError(const Error& e) { return makeError(e.file, e.line, e.column, "foot plant: " + e.message); }

// Joint `joint`'s origin at frame f of jointOrigins' output.
Eigen::Vector3d plantAt(const Eigen::MatrixXd& origins, int f, int joint) {
  return origins.row(f).segment<3>(3 * joint).transpose();
}

bool plantIsBelow(const Skeleton& skeleton, int joint, int ancestor) {
  for (int j = joint; j >= 0; j = skeleton.joints[static_cast<size_t>(j)].parent)
    if (j == ancestor) return true;
  return false;
}

// The legs that have foot points, with their reach over the input (origins: jointOrigins of the input).
Result<std::vector<PlantLeg>> plantLegs(const Skeleton& skeleton, const Motion& motion, const FootSkating& measured,
                                        const Eigen::MatrixXd& origins, double maxExtension) {
  PlantLeg sides[2];
  for (size_t p = 0; p < measured.points.size(); ++p) {
    const std::string_view name = measured.points[p].point;
    PlantLeg& leg = sides[name.starts_with("left") ? 0 : 1];
    const int joint = skeleton.findJoint(measured.points[p].joint);
    if (name.ends_with("ball")) {
      leg.ballPoint = static_cast<int>(p);
      leg.ball = joint;
    } else {
      leg.anklePoint = static_cast<int>(p);
      leg.ankle = joint;
    }
  }
  std::vector<PlantLeg> legs;
  for (PlantLeg& leg : sides) {
    if (leg.anklePoint < 0 && leg.ballPoint < 0) continue;
    if (leg.ankle < 0) leg.ankle = skeleton.joints[static_cast<size_t>(leg.ball)].parent;
    if (leg.ball >= 0 && (leg.ball == leg.ankle || !plantIsBelow(skeleton, leg.ball, leg.ankle)))
      return makeError("foot plant: the ball joint '" + skeleton.joints[static_cast<size_t>(leg.ball)].name +
                       "' is not below its ankle joint");
    auto chain = twoBoneChain(skeleton, leg.ankle);
    if (!chain.ok()) return plantError(chain.error());
    leg.chain = *chain;
    auto foot = rotationLayout(skeleton, leg.ankle);
    if (!foot.ok()) return plantError(foot.error());
    leg.footLayout = *foot;
    const double full = twoBoneFullReach(skeleton, leg.chain, motion.values.row(0).data());
    if (!(full > kPlantTinyMetres))
      return makeError("foot plant: the leg of '" + skeleton.joints[static_cast<size_t>(leg.ankle)].name +
                       "' has no length");
    double reached = 0.0;
    for (int f = 0; f < motion.frameCount(); ++f)
      reached = std::max(reached, (plantAt(origins, f, leg.ankle) - plantAt(origins, f, leg.chain.upper)).norm());
    leg.allowedReach = std::min(reached, maxExtension * full);
    leg.ikExtension = std::clamp(leg.allowedReach / full, kPlantTinyMetres, 1.0);
    legs.push_back(leg);
  }
  return legs;
}

// The spans and their frames (detail/foot_plant_spans.h), shared by every leg.
struct PlantTiming {
  std::vector<FootPin> pins;
  std::vector<std::vector<detail::PlantFrame>> frames;  // per point and frame
};

// What one leg is asked at one frame: its points' weights and corrections (zero for a point it does not have).
struct PlantAsk {
  double ankleWeight = 0.0, ballWeight = 0.0;
  bool ankleInside = false, ballInside = false;
  double ballHold = 0.0;  // the ball's hold on the ankle target: plantBallHold times the ball's weight
  Eigen::Vector3d ankleCorrection = Eigen::Vector3d::Zero(), ballCorrection = Eigen::Vector3d::Zero();
  bool any() const { return ankleWeight > 0.0 || ballWeight > 0.0; }
};

PlantAsk plantAsk(const PlantLeg& leg, const PlantTiming& timing, const Eigen::MatrixXd& origins,
                  const std::vector<double>& lowering, int f) {
  PlantAsk ask;
  if (leg.anklePoint >= 0) {
    const detail::PlantFrame& at = timing.frames[static_cast<size_t>(leg.anklePoint)][static_cast<size_t>(f)];
    ask.ankleWeight = at.weight;
    ask.ankleInside = at.inside >= 0;
    if (at.weight > 0.0)
      ask.ankleCorrection = detail::plantCorrection(at, timing.pins, origins, leg.ankle, lowering, f);
  }
  if (leg.ballPoint >= 0) {
    const detail::PlantFrame& at = timing.frames[static_cast<size_t>(leg.ballPoint)][static_cast<size_t>(f)];
    ask.ballWeight = at.weight;
    ask.ballInside = at.inside >= 0;
    if (at.weight > 0.0) ask.ballCorrection = detail::plantCorrection(at, timing.pins, origins, leg.ball, lowering, f);
    ask.ballHold = leg.ballHold[static_cast<size_t>(f)] * at.weight;
  }
  return ask;
}

// The ankle's target at one frame from its position and the ball's (root lowered, leg not yet solved): its wish,
// its own correction plus the ball's where its weight leaves room, moved by the ball's hold onto the sphere of the
// foot's length about the ball's target (towards the wish), so the foot can turn about a pinned ball (foot_plant.h).
Eigen::Vector3d plantAnkleTarget(const PlantAsk& ask, const Eigen::Vector3d& ankle, const Eigen::Vector3d& ball) {
  const Eigen::Vector3d wish = ankle + ask.ankleCorrection + (1.0 - ask.ankleWeight) * ask.ballCorrection;
  if (!(ask.ballHold > 0.0)) return wish;
  const Eigen::Vector3d ballTarget = ball + ask.ballCorrection, away = wish - ballTarget;
  if (away.norm() < kPlantTinyMetres) return wish;
  const Eigen::Vector3d held = ballTarget + (ball - ankle).norm() * away.normalized();
  return wish + ask.ballHold * (held - wish);
}

// The lowering of the hip that brings r (hip to target) within `reach`: the vertical part only, so a target farther
// away horizontally gets the hip down to its height at most.
double plantLoweringFor(const Eigen::Vector3d& r, double reach) {
  const double horizontal = r.x() * r.x() + r.z() * r.z();
  const double vertical = horizontal < reach * reach ? std::sqrt(reach * reach - horizontal) : 0.0;
  return std::max(0.0, -r.y() - vertical);
}

// The lowering one leg needs at frame f of the input (origins). Only where a point is inside a span is the ankle's
// target fixed in the world (on its pin, or held by the ball's), so that lowering the root brings the hip nearer
// to it; fading corrections move with the root.
double plantLegLowering(const PlantLeg& leg, const PlantTiming& timing, const Eigen::MatrixXd& origins, int f) {
  const PlantAsk ask = plantAsk(leg, timing, origins, {}, f);
  if (!ask.ankleInside && !ask.ballInside) return 0.0;
  const Eigen::Vector3d ankle = plantAt(origins, f, leg.ankle);
  const Eigen::Vector3d ball = leg.ball < 0 ? ankle : plantAt(origins, f, leg.ball);
  return plantLoweringFor(plantAnkleTarget(ask, ankle, ball) - plantAt(origins, f, leg.chain.upper), leg.allowedReach);
}

// Moves the root down by `lowering` metres (world) through its translation channels: t += C^T (0, -lowering, 0).
bool plantLowerRoot(const Skeleton& skeleton, double lowering, double* frame) {
  const Joint& root = skeleton.joints[0];
  int column[3] = {-1, -1, -1};
  for (size_t k = 0; k < root.channels.size(); ++k)
    if (isTranslation(root.channels[k])) column[channelAxis(root.channels[k])] = root.firstDof + static_cast<int>(k);
  if (column[0] < 0 || column[1] < 0 || column[2] < 0) return false;
  const Eigen::Vector3d step = root.axis.transpose() * Eigen::Vector3d(0.0, -lowering, 0.0);
  for (int a = 0; a < 3; ++a) frame[column[a]] += step[a];
  return true;
}

// The root: the lowering each frame needs, made smooth and applied to result.motion before the legs are solved.
// Returns the lowering per frame (all 0 for a root without translation channels, which stays).
std::vector<double> plantLowerClip(const Skeleton& skeleton, const std::vector<PlantLeg>& legs,
                                   const PlantTiming& timing, const Eigen::MatrixXd& origins, FootPlantResult& result) {
  const int n = result.motion.frameCount();
  std::vector<double> required(static_cast<size_t>(n), 0.0);
  for (int f = 0; f < n; ++f)
    for (const PlantLeg& leg : legs)
      required[static_cast<size_t>(f)] =
          std::max(required[static_cast<size_t>(f)], plantLegLowering(leg, timing, origins, f));
  std::vector<double> lowering = detail::smoothPlantLowering(required, std::max(1, result.fadeFrames));
  for (int f = 0; f < n; ++f) {
    if (!plantLowerRoot(skeleton, lowering[static_cast<size_t>(f)], result.motion.values.row(f).data())) {
      lowering.assign(lowering.size(), 0.0);
      break;
    }
    result.maxRootLoweringCm = std::max(result.maxRootLoweringCm, kPlantCmPerMetre * lowering[static_cast<size_t>(f)]);
  }
  return lowering;
}

// One leg at one frame of the output (root already lowered): the ankle target solved by the leg, then the foot
// turned towards the ball's target.
Status plantLegFrame(const Skeleton& skeleton, const PlantLeg& leg, const PlantAsk& ask, double* frame, Pose& pose) {
  if (!ask.any()) return okStatus();
  computePose(skeleton, frame, pose);
  const Eigen::Vector3d ankle = pose.origin[static_cast<size_t>(leg.ankle)];
  const Eigen::Matrix3d footWorld = pose.rotation[static_cast<size_t>(leg.ankle)];
  const Eigen::Vector3d ball = leg.ball < 0 ? ankle : pose.origin[static_cast<size_t>(leg.ball)];
  const Eigen::Vector3d target = plantAnkleTarget(ask, ankle, ball);
  auto ik = solveTwoBoneIk(skeleton, leg.chain, target, frame, {leg.ikExtension});
  if (!ik.ok()) return plantError(ik.error());
  if (leg.ball < 0 || !(ask.ballWeight > 0.0) || leg.footLayout.count == 0) return okStatus();

  // The foot: its input world rotation turned so the ball points at its target from the new ankle, reached from
  // the rotation it inherits from the new leg by the ball's weight.
  const std::vector<double> before(frame, frame + skeleton.dofCount());
  computePose(skeleton, frame, pose);
  const Eigen::Vector3d from = ball - ankle,
                        to = ball + ask.ballCorrection - pose.origin[static_cast<size_t>(leg.ankle)];
  const Eigen::Quaterniond aim = from.norm() > kPlantTinyMetres && to.norm() > kPlantTinyMetres
                                     ? Eigen::Quaterniond::FromTwoVectors(from, to)
                                     : Eigen::Quaterniond::Identity();
  const Eigen::Quaterniond inherited(pose.rotation[static_cast<size_t>(leg.ankle)]);
  const Eigen::Quaterniond turned = slerpShortest(inherited, aim * Eigen::Quaterniond(footWorld), ask.ballWeight);
  const Eigen::Matrix3d local =
      pose.rotation[static_cast<size_t>(leg.chain.middle)].transpose() * turned.toRotationMatrix();
  quaternionToEuler(leg.footLayout, channelQuaternionOfLocal(skeleton, leg.ankle, local), before.data(), frame);
  return okStatus();
}

}  // namespace

Result<FootPlantResult> plantFeet(const Skeleton& skeleton, const Motion& motion, const ContactMask& contacts,
                                  const std::vector<double>& pinHeights, const FootPlantOptions& options) {
  if (!(options.fadeSeconds >= 0.0) || !std::isfinite(options.fadeSeconds) || !(options.bridgeSeconds >= 0.0) ||
      !std::isfinite(options.bridgeSeconds))
    return makeError("foot plant: fadeSeconds and bridgeSeconds must be finite numbers >= 0");
  if (!(options.maxExtension > 0.0 && options.maxExtension <= 1.0))
    return makeError("foot plant: maxExtension must be in (0, 1]");
  auto measured = measureFootSlideAt(skeleton, motion, contacts);
  if (!measured.ok()) return plantError(measured.error());
  const size_t points = measured->points.size();
  if (!pinHeights.empty() && pinHeights.size() != points)
    return makeError("foot plant: " + std::to_string(pinHeights.size()) + " pin heights given for " +
                     std::to_string(points) + " foot points");
  std::vector<double> heights(points);
  std::vector<int> joints(points);
  FootPlantResult result;
  for (size_t p = 0; p < points; ++p) {
    heights[p] = pinHeights.empty() ? measured->points[p].floorMetres : pinHeights[p];
    if (!std::isfinite(heights[p]))
      return makeError("foot plant: the pin height of point " + std::to_string(p) + " is not finite");
    joints[p] = skeleton.findJoint(measured->points[p].joint);
    result.points.push_back(measured->points[p].point);
  }
  const Eigen::MatrixXd origins = jointOrigins(skeleton, motion);
  auto legs = plantLegs(skeleton, motion, *measured, origins, options.maxExtension);
  if (!legs.ok()) return legs.error();
  const int n = motion.frameCount();
  result.motion = motion;
  result.fadeFrames = static_cast<int>(std::lround(options.fadeSeconds * motion.fps));
  result.bridgeFrames = static_cast<int>(std::lround(options.bridgeSeconds * motion.fps));
  PlantTiming timing;
  timing.pins = detail::findPlantSpans(contacts, origins, joints, heights, result.bridgeFrames);
  for (const PlantLeg& leg : *legs)
    if (leg.anklePoint >= 0 && leg.ballPoint >= 0)
      detail::plantFitBallPins(leg.anklePoint, leg.ballPoint,
                               (plantAt(origins, 0, leg.ball) - plantAt(origins, 0, leg.ankle)).norm(), timing.pins);
  result.pins = timing.pins;
  result.spans = static_cast<int>(timing.pins.size());
  if (result.spans == 0) return result;
  timing.frames = detail::plantFrames(timing.pins, static_cast<int>(points), n, result.fadeFrames);
  for (PlantLeg& leg : *legs)
    if (leg.ballPoint >= 0)
      leg.ballHold = detail::plantBallHold(
          leg.anklePoint < 0 ? std::vector<detail::PlantFrame>{} : timing.frames[static_cast<size_t>(leg.anklePoint)],
          timing.frames[static_cast<size_t>(leg.ballPoint)]);

  const std::vector<double> lowering = plantLowerClip(skeleton, *legs, timing, origins, result);
  Pose pose;
  for (int f = 0; f < n; ++f)
    for (const PlantLeg& leg : *legs) {
      const PlantAsk ask = plantAsk(leg, timing, origins, lowering, f);
      if (Status s = plantLegFrame(skeleton, leg, ask, result.motion.values.row(f).data(), pose); !s.ok())
        return s.error();
    }

  const Eigen::MatrixXd planted = jointOrigins(skeleton, result.motion);
  for (const FootPin& pin : result.pins)
    for (int f = pin.firstFrame; f <= pin.lastFrame; ++f) {
      if (!contacts[static_cast<size_t>(pin.point)][static_cast<size_t>(f)]) continue;  // a bridged gap
      const double d = (plantAt(planted, f, joints[static_cast<size_t>(pin.point)]) - pin.position).norm();
      result.maxResidualCm = std::max(result.maxResidualCm, kPlantCmPerMetre * d);
    }
  return result;
}

}  // namespace mm
