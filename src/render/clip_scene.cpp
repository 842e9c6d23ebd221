#include "render/clip_scene.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <string>

#include "core/motion/kinematics.h"
#include "core/physics/physics_features.h"
#include "render/scene_builder.h"

namespace mm::render {
namespace {

glm::vec3 glmOf(const Eigen::Vector3d& v) {
  return glm::vec3(static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z()));
}

bool isFootJoint(const std::string& name) {
  std::string lower(name);
  std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char c) { return std::tolower(c); });
  return lower.find("foot") != std::string::npos || lower.find("toe") != std::string::npos;
}

const glm::vec3 kTrailColours[] = {kBlue, kGreen, {0.55f, 0.35f, 0.75f}, {0.15f, 0.6f, 0.65f}};
const glm::vec3 kCoMTrailColour{0.95f, 0.45f, 0.1f};

}  // namespace

void addClipFrame(Scene& scene, const Skeleton& skeleton, const Motion& motion, int frame,
                  const ClipSceneOptions& options) {
  if (motion.frameCount() == 0) return;
  frame = std::clamp(frame, 0, motion.frameCount() - 1);
  addOnionSkin(scene, skeleton, motion, frame, options.onion, options.onionStep, options.colour, options.offset);
  Figure figure = figureAtFrame(skeleton, motion, frame, options.colour);
  figure.offset = options.offset;
  scene.figures.push_back(std::move(figure));
  for (size_t i = 0; i < options.trailJoints.size(); ++i) {
    Trail t = jointTrail(skeleton, motion, options.trailJoints[i], frame - options.trailFrames,
                         frame + options.trailFrames, 2, kTrailColours[i % 4]);
    for (glm::vec3& p : t.points) p += options.offset;
    scene.trails.push_back(std::move(t));
  }
  if (options.comTrail != nullptr) {
    Trail t = comTrail(*options.comTrail, frame - options.trailFrames, frame + options.trailFrames, 2, kCoMTrailColour);
    for (glm::vec3& p : t.points) p += options.offset;
    scene.trails.push_back(std::move(t));
  }
  if (options.contacts) addFootContacts(scene, skeleton, motion, frame, options.offset);
  if (options.flight != nullptr) addFlightMarker(scene, *options.flight, frame, options.offset);
}

Trail comTrail(const FlightTrack& track, int first, int last, int step, glm::vec3 colour) {
  Trail trail;
  trail.colour = colour;
  if (track.com.empty() || step <= 0) return trail;
  first = std::max(first, 0);
  last = std::min(last, static_cast<int>(track.com.size()) - 1);
  for (int f = first; f <= last; f += step) trail.points.push_back(track.com[static_cast<size_t>(f)]);
  return trail;
}

Result<FlightTrack> flightTrack(const Skeleton& skeleton, const Motion& motion) {
  PhysicsOptions options;
  options.segmentMomenta = false;
  auto features = computePhysicsFeatures(skeleton, motion, options);
  if (!features) return features.error();
  FlightTrack track;
  track.flags = flightFlags(features->flight, motion.frameCount());
  track.phases = static_cast<int>(features->flight.size());
  track.com.reserve(static_cast<size_t>(features->com.rows()));
  for (Eigen::Index f = 0; f < features->com.rows(); ++f) track.com.push_back(glmOf(features->com.row(f).transpose()));
  return track;
}

void addFlightMarker(Scene& scene, const FlightTrack& track, int frame, glm::vec3 offset) {
  if (!track.inFlight(frame) || frame >= static_cast<int>(track.com.size())) return;
  const glm::vec3 c = track.com[static_cast<size_t>(frame)] + offset;
  Marker ring;
  ring.position = glm::vec3(c.x, scene.style.floorHeight + 0.002f, c.z);
  ring.colour = kViolet;
  ring.radius = 0.26f;
  ring.innerRadius = 0.19f;
  ring.opacity = 0.9f;
  scene.markers.push_back(ring);
}

void addFootContacts(Scene& scene, const Skeleton& skeleton, const Motion& motion, int frame, glm::vec3 offset,
                     double heightMetres, double speed) {
  const int n = motion.frameCount();
  if (n == 0) return;
  const int f0 = std::max(frame - 1, 0), f1 = std::min(frame + 1, n - 1);
  const Pose a = computePose(skeleton, motion.values.row(f0).data());
  const Pose b = computePose(skeleton, motion.values.row(f1).data());
  const Pose p = computePose(skeleton, motion.values.row(frame).data());
  const double dt = f1 > f0 ? (f1 - f0) / motion.fps : 1.0;
  const float floorY = scene.style.floorHeight;
  for (int j = 0; j < skeleton.jointCount(); ++j) {
    if (!isFootJoint(skeleton.joints[static_cast<size_t>(j)].name)) continue;
    const auto idx = static_cast<size_t>(j);
    const Eigen::Vector3d v = (b.tip[idx] - a.tip[idx]) / dt;
    const double horizontal = std::hypot(v.x(), v.z());
    const glm::vec3 tip = glmOf(p.tip[idx]) + offset;
    if (tip.y - floorY < heightMetres && horizontal < speed) {
      Marker m;
      m.position = glm::vec3(tip.x, floorY + 0.001f, tip.z);
      scene.markers.push_back(m);
    }
  }
}

void frameClip(Scene& scene, const Skeleton& skeleton, const Motion& motion, int first, int last, float aspect) {
  Scene probe;
  probe.camera = scene.camera;
  probe.style = scene.style;
  probe.trails = scene.trails;
  probe.markers = scene.markers;
  for (const Figure& f : scene.figures) probe.figures.push_back(f);
  if (motion.frameCount() > 0) {
    first = std::clamp(first, 0, motion.frameCount() - 1);
    last = std::clamp(last, first, motion.frameCount() - 1);
    const int step = std::max(1, (last - first) / 12);
    for (int f = first; f <= last; f += step) probe.figures.push_back(figureAtFrame(skeleton, motion, f, kGrey));
    probe.figures.push_back(figureAtFrame(skeleton, motion, last, kGrey));
  }
  frameScene(probe, aspect);
  scene.camera = probe.camera;
}

float frontYawDegrees(const Skeleton& skeleton, const Motion& motion, int frame) {
  if (motion.frameCount() == 0) return 0.0f;
  static const char* const kPairs[][2] = {
      {"lfemur", "rfemur"}, {"LeftUpLeg", "RightUpLeg"}, {"LeftHip", "RightHip"}, {"lhipjoint", "rhipjoint"}};
  for (const auto& pair : kPairs) {
    const int l = skeleton.findJoint(pair[0]), r = skeleton.findJoint(pair[1]);
    if (l < 0 || r < 0) continue;
    frame = std::clamp(frame, 0, motion.frameCount() - 1);
    const Pose p = computePose(skeleton, motion.values.row(frame).data());
    const Eigen::Vector3d left = p.origin[static_cast<size_t>(l)] - p.origin[static_cast<size_t>(r)];
    const Eigen::Vector3d facing = left.cross(Eigen::Vector3d::UnitY());  // left x up = forward (Y up)
    if (std::hypot(facing.x(), facing.z()) < 1e-6) return 0.0f;
    return static_cast<float>(std::atan2(facing.x(), facing.z()) * 180.0 / 3.14159265358979323846);
  }
  return 0.0f;
}

glm::vec3 rootPosition(const Skeleton& skeleton, const Motion& motion, int frame) {
  if (motion.frameCount() == 0) return glm::vec3(0.0f);
  frame = std::clamp(frame, 0, motion.frameCount() - 1);
  return glmOf(computePose(skeleton, motion.values.row(frame).data()).origin[0]);
}

}  // namespace mm::render
