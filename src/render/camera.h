// An orbit camera around a target point, Y up: yaw about +Y, pitch above the horizon, distance from the target.
// Orbit, zoom, pan and follow operate on these four numbers; view/projection matrices come from GLM.
#pragma once

#include <glm/glm.hpp>
#include <vector>

namespace mm::render {

struct Camera {
  float yawDegrees = 30.0f;    // 0 looks along -Z (eye on +Z); positive turns the eye towards +X
  float pitchDegrees = 15.0f;  // eye height angle above the target's horizon, in (-89, 89)
  float distance = 4.0f;       // metres from the target
  glm::vec3 target{0.0f, 0.9f, 0.0f};
  float fovYDegrees = 35.0f;
  float nearPlane = 0.05f;
  float farPlane = 200.0f;

  glm::vec3 eye() const;
  glm::vec3 forward() const;  // unit, from the eye to the target
  glm::vec3 right() const;    // unit, screen right
  glm::vec3 up() const;       // unit, screen up
  glm::mat4 view() const;
  glm::mat4 projection(float aspect) const;

  // Mouse-style controls: angles in degrees, zoom as a factor (< 1 comes closer), pan in metres on screen axes.
  void orbit(float dYaw, float dPitch);
  void zoom(float factor);
  void pan(float dRight, float dUp);
  // Keeps the view and moves the target to `point` (following the root); `height` keeps the target's height.
  void follow(const glm::vec3& point, bool keepHeight = true);
};

// Sets target and distance so that the box [lo, hi] fills the view at the camera's yaw and pitch, with
// `margin` (1.1 = 10 % border) around it. `aspect` = width / height.
void frameBox(Camera& camera, const glm::vec3& lo, const glm::vec3& hi, float aspect, float margin = 1.12f);
// Tighter: centres the target on the points' bounding box and pulls back until every point (grown by
// `radius`) is inside the view.
void framePoints(Camera& camera, const std::vector<glm::vec3>& points, float radius, float aspect,
                 float margin = 1.08f);

}  // namespace mm::render
