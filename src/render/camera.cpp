#include "render/camera.h"

#include <algorithm>
#include <cmath>
#include <glm/gtc/matrix_transform.hpp>

namespace mm::render {

glm::vec3 Camera::forward() const {
  const float yaw = glm::radians(yawDegrees), pitch = glm::radians(pitchDegrees);
  return -glm::vec3(std::cos(pitch) * std::sin(yaw), std::sin(pitch), std::cos(pitch) * std::cos(yaw));
}

glm::vec3 Camera::eye() const { return target - forward() * distance; }

glm::vec3 Camera::right() const { return glm::normalize(glm::cross(forward(), glm::vec3(0, 1, 0))); }

glm::vec3 Camera::up() const { return glm::cross(right(), forward()); }

glm::mat4 Camera::view() const { return glm::lookAt(eye(), target, glm::vec3(0, 1, 0)); }

glm::mat4 Camera::projection(float aspect) const {
  return glm::perspective(glm::radians(fovYDegrees), aspect, nearPlane, farPlane);
}

void Camera::orbit(float dYaw, float dPitch) {
  yawDegrees = std::fmod(yawDegrees + dYaw, 360.0f);
  pitchDegrees = std::clamp(pitchDegrees + dPitch, -89.0f, 89.0f);
}

void Camera::zoom(float factor) { distance = std::clamp(distance * factor, 0.1f, farPlane * 0.5f); }

void Camera::pan(float dRight, float dUp) { target += right() * dRight + up() * dUp; }

void Camera::follow(const glm::vec3& point, bool keepHeight) {
  target = keepHeight ? glm::vec3(point.x, target.y, point.z) : point;
}

void frameBox(Camera& camera, const glm::vec3& lo, const glm::vec3& hi, float aspect, float margin) {
  std::vector<glm::vec3> corners;
  for (int corner = 0; corner < 8; ++corner)
    corners.emplace_back(corner & 1 ? hi.x : lo.x, corner & 2 ? hi.y : lo.y, corner & 4 ? hi.z : lo.z);
  framePoints(camera, corners, 0.0f, aspect, margin);
}

void framePoints(Camera& camera, const std::vector<glm::vec3>& points, float radius, float aspect, float margin) {
  if (points.empty()) return;
  glm::vec3 lo = points.front(), hi = points.front();
  for (const glm::vec3& p : points) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  camera.target = 0.5f * (lo + hi);
  const glm::vec3 f = camera.forward(), r = camera.right(), u = camera.up();
  const float tanY = std::tan(glm::radians(camera.fovYDegrees) * 0.5f);
  const float tanX = tanY * aspect;
  float distance = 0.0f;
  for (const glm::vec3& p : points) {
    const glm::vec3 d = p - camera.target;
    // The point is at depth (distance + d.f) from the eye; it fits when its screen offsets stay in the frustum.
    const float depthShift = glm::dot(d, f) - radius;
    distance = std::max(distance, (std::abs(glm::dot(d, r)) + radius) * margin / tanX - depthShift);
    distance = std::max(distance, (std::abs(glm::dot(d, u)) + radius) * margin / tanY - depthShift);
  }
  camera.distance = std::max(distance, camera.nearPlane * 4.0f);
}

}  // namespace mm::render
