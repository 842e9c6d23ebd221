#include "core/physics/anthropometry.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string_view>

#include "core/physics/detail/body_batch.h"

namespace mm {

namespace {

// De Leva P. (1996), "Adjustments to Zatsiorsky-Seluyanov's segment inertia parameters", J. Biomech.
// 29(9):1223-1230, Table 4. Per segment: mass (% of body mass), CoM (% of the segment length from the origin
// landmark), radii of gyration (% of the segment length) about the sagittal, transverse and longitudinal axes.
// Male and female columns. Rows chosen for the landmarks an ASF skeleton has:
//   head:        vertex -> cervicale (C7) row (the vertex -> mid-gonion row of the table has the same mass;
//                ASF has no gonion, but its neck base is at C7 height).
//   upper trunk: suprasternale -> xiphoid; middle trunk: xiphoid -> omphalion; lower trunk: omphalion -> mid hip.
//   upper arm:   shoulder -> elbow joint centre; forearm: elbow -> wrist joint centre;
//   hand:        wrist joint centre -> 3rd metacarpale;  thigh: hip -> knee joint centre;
//   shank:       knee -> ankle joint centre row (male CoM 43.95 %);  foot: heel -> toe tip.
// The male column sums to 100.00 %, the female to 99.99 %; masses are scaled so that they sum to the body mass.
struct DeLevaRow {
  std::array<double, 2> mass, com, rSag, rTrans, rLong;  // {male, female}
};
constexpr DeLevaRow kHead{{6.94, 6.68}, {50.02, 48.41}, {30.3, 27.1}, {31.5, 29.5}, {26.1, 26.1}};
constexpr DeLevaRow kUpperTrunk{{15.96, 15.45}, {29.99, 20.77}, {71.6, 74.6}, {45.4, 50.2}, {65.9, 71.8}};
constexpr DeLevaRow kMiddleTrunk{{16.33, 14.65}, {45.02, 45.12}, {48.2, 43.3}, {38.3, 35.4}, {46.8, 41.5}};
constexpr DeLevaRow kLowerTrunk{{11.17, 12.47}, {61.15, 49.20}, {61.5, 43.3}, {55.1, 40.2}, {58.7, 44.4}};
constexpr DeLevaRow kUpperArm{{2.71, 2.55}, {57.72, 57.54}, {28.5, 27.8}, {26.9, 26.0}, {15.8, 14.8}};
constexpr DeLevaRow kForearm{{1.62, 1.38}, {45.74, 45.59}, {27.6, 26.1}, {26.5, 25.7}, {12.1, 9.4}};
constexpr DeLevaRow kHand{{0.61, 0.56}, {79.00, 74.74}, {62.8, 53.1}, {51.3, 45.4}, {40.1, 33.5}};
constexpr DeLevaRow kThigh{{14.16, 14.78}, {40.95, 36.12}, {32.9, 36.9}, {32.9, 36.4}, {14.9, 16.2}};
constexpr DeLevaRow kShank{{4.33, 4.81}, {43.95, 43.52}, {25.1, 26.7}, {24.6, 26.3}, {10.2, 9.2}};
constexpr DeLevaRow kFoot{{1.37, 1.29}, {44.15, 40.14}, {25.7, 29.9}, {24.5, 27.9}, {12.4, 13.9}};

// Mapping onto the ASF bones (a bone runs from its joint origin to its tip; children start at the parent's tip):
//   head         lowerneck+upperneck+head: from the head tip (vertex) to the lowerneck origin (C7), turns with head
//   upper trunk  thorax bone, from its tip (suprasternale, where neck and clavicles attach) to its origin
//   middle trunk upperback bone, from its tip to its origin
//   lower trunk  from the lowerback tip (omphalion) to the mid hip (midpoint of the two femur origins), turns
//                with the root (pelvis); the lowerback bone, root and hip joints carry no mass of their own
//   upper arm    humerus; forearm: radius; hand: wrist bone (radius tip -> wrist tip, ~ 3rd metacarpale, 8.5 cm in
//                HDM05, de Leva's hand is 8.6 cm); hand, fingers and thumb bones are part of the hand's mass
//   thigh        femur; shank: tibia
//   foot         from the ankle (foot origin) to the toe tip (toes tip), turns with the foot; ASF has no heel, so
//                the CoM sits ~3 cm nearer the toes than de Leva's (1.4 % of the mass: < 1 mm on the body CoM)
//   massless     root, hip joints, lowerback, clavicles (their mass is in the trunk), fingers, thumbs, toes
struct SegmentSpec {
  std::string_view name;
  const DeLevaRow* row;
  std::string_view origin;  // "bone.tip", "bone.origin" or "midhip"
  std::string_view end;
  std::string_view rotation;
};
constexpr SegmentSpec kSpecs[] = {
    {"head", &kHead, "head.tip", "lowerneck.origin", "head"},
    {"upper_trunk", &kUpperTrunk, "thorax.tip", "thorax.origin", "thorax"},
    {"middle_trunk", &kMiddleTrunk, "upperback.tip", "upperback.origin", "upperback"},
    {"lower_trunk", &kLowerTrunk, "lowerback.tip", "midhip", "root"},
    {"left_upper_arm", &kUpperArm, "lhumerus.origin", "lhumerus.tip", "lhumerus"},
    {"left_forearm", &kForearm, "lradius.origin", "lradius.tip", "lradius"},
    {"left_hand", &kHand, "lwrist.origin", "lwrist.tip", "lwrist"},
    {"right_upper_arm", &kUpperArm, "rhumerus.origin", "rhumerus.tip", "rhumerus"},
    {"right_forearm", &kForearm, "rradius.origin", "rradius.tip", "rradius"},
    {"right_hand", &kHand, "rwrist.origin", "rwrist.tip", "rwrist"},
    {"left_thigh", &kThigh, "lfemur.origin", "lfemur.tip", "lfemur"},
    {"left_shank", &kShank, "ltibia.origin", "ltibia.tip", "ltibia"},
    {"left_foot", &kFoot, "lfoot.origin", "ltoes.tip", "lfoot"},
    {"right_thigh", &kThigh, "rfemur.origin", "rfemur.tip", "rfemur"},
    {"right_shank", &kShank, "rtibia.origin", "rtibia.tip", "rtibia"},
    {"right_foot", &kFoot, "rfoot.origin", "rtoes.tip", "rfoot"},
};

// Resolves "bone.tip" / "bone.origin" / "midhip"; appends unknown bone names to `missing`.
PosePoint resolve(const Skeleton& s, std::string_view ref, std::string& missing) {
  auto need = [&](std::string_view bone) {
    const int j = s.findJoint(bone);
    if (j < 0 && missing.find(std::string(bone)) == std::string::npos)
      missing += (missing.empty() ? "" : ", ") + std::string(bone);
    return j;
  };
  PosePoint p;
  if (ref == "midhip") {
    p.a = need("lfemur");
    p.b = need("rfemur");
    return p;
  }
  const size_t dot = ref.find('.');
  p.a = need(ref.substr(0, dot));
  p.aTip = ref.substr(dot + 1) == "tip";
  return p;
}

Eigen::Vector3d unit(const Eigen::Vector3d& v) { return v / v.norm(); }

}  // namespace

Eigen::Vector3d PosePoint::at(const Pose& pose) const {
  const size_t ia = static_cast<size_t>(a);
  const Eigen::Vector3d pa = aTip ? pose.tip[ia] : pose.origin[ia];
  if (b < 0) return pa;
  const size_t ib = static_cast<size_t>(b);
  const Eigen::Vector3d pb = bTip ? pose.tip[ib] : pose.origin[ib];
  return 0.5 * (pa + pb);
}

Eigen::Vector3d BodyModel::segmentCenter(int s, const Pose& pose) const {
  const BodySegment& seg = segments[static_cast<size_t>(s)];
  const Eigen::Vector3d o = seg.origin.at(pose);
  return o + seg.comFraction * (seg.end.at(pose) - o);
}

Eigen::Matrix3d BodyModel::segmentAxes(int s, const Pose& pose) const {
  const BodySegment& seg = segments[static_cast<size_t>(s)];
  return pose.rotation[static_cast<size_t>(seg.rotationJoint)] * seg.axes;
}

Result<BodyModel> buildBodyModel(const Skeleton& skeleton, const BodyOptions& options) {
  if (!(options.massKg > 0.0) || !std::isfinite(options.massKg))
    return makeError("body mass must be a positive number of kilograms, got " + std::to_string(options.massKg));
  std::string missing;
  BodyModel model;
  for (const SegmentSpec& spec : kSpecs) {
    BodySegment seg;
    seg.name = spec.name;
    seg.origin = resolve(skeleton, spec.origin, missing);
    seg.end = resolve(skeleton, spec.end, missing);
    seg.rotationJoint = resolve(skeleton, std::string(spec.rotation) + ".origin", missing).a;
    model.segments.push_back(seg);
  }
  if (!missing.empty())
    return makeError("skeleton '" + skeleton.name +
                     "' lacks the ASF bones the body model needs (CMU/HDM05 names): " + missing);

  const int sex = options.sex == Sex::kMale ? 0 : 1;
  double percentSum = 0.0;
  for (const SegmentSpec& spec : kSpecs) percentSum += spec.row->mass[static_cast<size_t>(sex)];

  std::vector<double> zeros(static_cast<size_t>(std::max(1, skeleton.dofCount())), 0.0);
  const Pose rest = computePose(skeleton, zeros.data());
  const Eigen::Matrix3d& rootRest = rest.rotation[0];
  const Eigen::Vector3d left = rootRest * Eigen::Vector3d::UnitX();     // ASF: +X is the body's left
  const Eigen::Vector3d forward = rootRest * Eigen::Vector3d::UnitZ();  // ASF: the body faces +Z
  for (size_t k = 0; k < model.segments.size(); ++k) {
    BodySegment& seg = model.segments[k];
    const DeLevaRow& row = *kSpecs[k].row;
    const size_t si = static_cast<size_t>(sex);
    seg.mass = options.massKg * row.mass[si] / percentSum;
    seg.comFraction = row.com[si] / 100.0;
    const Eigen::Vector3d line = seg.end.at(rest) - seg.origin.at(rest);
    seg.restLength = line.norm();
    if (!(seg.restLength > 1e-6))
      return makeError("skeleton '" + skeleton.name + "': body segment '" + seg.name +
                       "' has zero length in the rest pose");
    const Eigen::Vector3d u = unit(line);
    // Sagittal axis = front-back, transverse = left-right. Vertical segments and arms held sideways (T-pose)
    // take the front-back axis from the body's forward direction; segments pointing forward (the foot) take the
    // left-right axis from the body's left.
    Eigen::Vector3d sag, trans;
    if (std::abs(u.dot(forward)) < 0.9) {
      sag = unit(forward - forward.dot(u) * u);
      trans = unit(u.cross(sag));
    } else {
      trans = unit(left - left.dot(u) * u);
      sag = unit(trans.cross(u));
    }
    Eigen::Matrix3d worldAxes;
    worldAxes << sag, trans, u;
    seg.axes = rest.rotation[static_cast<size_t>(seg.rotationJoint)].transpose() * worldAxes;
    const double l = seg.restLength;
    auto moment = [&](double r) { return seg.mass * (r / 100.0 * l) * (r / 100.0 * l); };
    seg.inertia = {moment(row.rSag[si]), moment(row.rTrans[si]), moment(row.rLong[si])};
    model.totalMass += seg.mass;
  }
  model.batchPlan = std::make_shared<const detail::BodyBatchPlan>(model, skeleton);
  return model;
}

}  // namespace mm
