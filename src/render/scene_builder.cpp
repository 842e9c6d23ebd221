#include "render/scene_builder.h"

#include <algorithm>
#include <cmath>

namespace mm::render {
namespace {

glm::vec3 toGlm(const Eigen::Vector3d& v) {
  return glm::vec3(static_cast<float>(v.x()), static_cast<float>(v.y()), static_cast<float>(v.z()));
}

constexpr float kMinBoneMetres = 1e-4f;

}  // namespace

void figureFromPose(const Skeleton& skeleton, const Pose& pose, Figure& figure) {
  const int n = skeleton.jointCount();
  figure.points.clear();
  figure.segments.clear();
  figure.headPoint = -1;
  for (int j = 0; j < n; ++j) figure.points.push_back(toGlm(pose.origin[static_cast<size_t>(j)]));
  for (int j = 0; j < n; ++j) {
    const Joint& joint = skeleton.joints[static_cast<size_t>(j)];
    const glm::vec3 o = figure.points[static_cast<size_t>(j)];
    if (joint.parent >= 0 && glm::distance(o, figure.points[static_cast<size_t>(joint.parent)]) > kMinBoneMetres)
      figure.segments.push_back({j, joint.parent});
    bool hasChild = false;
    for (int k = j + 1; k < n && !hasChild; ++k) hasChild = skeleton.joints[static_cast<size_t>(k)].parent == j;
    const glm::vec3 tip = toGlm(pose.tip[static_cast<size_t>(j)]);
    if (!hasChild && glm::distance(o, tip) > kMinBoneMetres) {
      figure.points.push_back(tip);
      const int t = static_cast<int>(figure.points.size()) - 1;
      figure.segments.push_back({j, t});
      if (iequals(joint.name, "head")) {
        figure.points.push_back(0.5f * (o + tip));
        figure.headPoint = t + 1;
      }
    }
  }
}

void sizeFigure(Figure& figure, double heightMetres) {
  const float h = static_cast<float>(std::clamp(heightMetres, 0.3, 3.0));
  figure.boneRadius = 0.0125f * h;
  figure.jointRadius = 0.0175f * h;
  figure.headRadius = 0.046f * h;
}

Figure figureAtFrame(const Skeleton& skeleton, const Motion& motion, int frame, glm::vec3 colour) {
  Figure figure;
  figure.colour = colour;
  sizeFigure(figure, restHeight(skeleton));
  frame = std::clamp(frame, 0, std::max(0, motion.frameCount() - 1));
  const Pose pose = computePose(skeleton, motion.values.row(frame).data());
  figureFromPose(skeleton, pose, figure);
  return figure;
}

void addOnionSkin(Scene& scene, const Skeleton& skeleton, const Motion& motion, int frame, int count, int step,
                  glm::vec3 colour, glm::vec3 offset) {
  if (count <= 0 || step <= 0) return;
  const double height = restHeight(skeleton);
  Pose pose;
  for (int k = count; k >= 1; --k) {  // farthest first, so nearer ghosts blend over them
    for (int sign : {-1, 1}) {
      const int f = frame + sign * k * step;
      if (f < 0 || f >= motion.frameCount()) continue;
      Figure ghost;
      const glm::vec3 tint = sign < 0 ? glm::vec3(0.75f, 0.85f, 1.0f) : glm::vec3(1.0f, 0.92f, 0.8f);
      ghost.colour = glm::mix(colour, colour * tint, 0.5f);
      ghost.opacity = 0.55f * (1.0f - static_cast<float>(k - 1) / static_cast<float>(count + 1));
      ghost.offset = offset;
      ghost.castsShadow = false;
      sizeFigure(ghost, height);
      ghost.boneRadius *= 0.8f;
      ghost.jointRadius *= 0.8f;
      ghost.headRadius *= 0.9f;
      computePose(skeleton, motion.values.row(f).data(), pose);
      figureFromPose(skeleton, pose, ghost);
      scene.figures.push_back(std::move(ghost));
    }
  }
}

Trail jointTrail(const Skeleton& skeleton, const Motion& motion, int joint, int first, int last, int step,
                 glm::vec3 colour) {
  Trail trail;
  trail.colour = colour;
  if (joint < 0 || joint >= skeleton.jointCount() || step <= 0) return trail;
  first = std::max(first, 0);
  last = std::min(last, motion.frameCount() - 1);
  Pose pose;
  for (int f = first; f <= last; f += step) {
    computePose(skeleton, motion.values.row(f).data(), pose);
    trail.points.push_back(toGlm(pose.origin[static_cast<size_t>(joint)]));
  }
  return trail;
}

bool sceneBounds(const Scene& scene, glm::vec3& lo, glm::vec3& hi) {
  lo = glm::vec3(1e30f);
  hi = glm::vec3(-1e30f);
  bool any = false;
  auto add = [&](const glm::vec3& p, float r) {
    lo = glm::min(lo, p - glm::vec3(r));
    hi = glm::max(hi, p + glm::vec3(r));
    any = true;
  };
  for (const Figure& f : scene.figures) {
    const float r = std::max(f.jointRadius, f.headPoint >= 0 ? f.headRadius : 0.0f);
    for (const glm::vec3& p : f.points) add(p + f.offset, r);
  }
  for (const Trail& t : scene.trails)
    for (const glm::vec3& p : t.points) add(p, t.radius);
  for (const Marker& m : scene.markers) add(m.position, m.radius);
  if (any && scene.style.drawFloor) {
    lo.y = std::min(lo.y, scene.style.floorHeight);
  }
  return any;
}

void frameScene(Scene& scene, float aspect, float margin) {
  std::vector<glm::vec3> points;
  float radius = 0.0f;
  for (const Figure& f : scene.figures) {
    radius = std::max(radius, std::max(f.jointRadius, f.headPoint >= 0 ? f.headRadius : 0.0f));
    float lowest = 1e30f;
    for (const glm::vec3& p : f.points) {
      points.push_back(p + f.offset);
      lowest = std::min(lowest, p.y + f.offset.y);
    }
    // Keep the floor just under the feet in view, for the contact shadow.
    if (scene.style.drawFloor && !f.points.empty() && lowest > scene.style.floorHeight)
      for (const glm::vec3& p : f.points)
        if (p.y + f.offset.y - lowest < 0.05f)
          points.push_back(glm::vec3(p.x + f.offset.x, scene.style.floorHeight, p.z + f.offset.z));
  }
  for (const Trail& t : scene.trails) points.insert(points.end(), t.points.begin(), t.points.end());
  for (const Marker& m : scene.markers) points.push_back(m.position);
  framePoints(scene.camera, points, radius, aspect, margin);
}

}  // namespace mm::render
