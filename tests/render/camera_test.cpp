#include "render/camera.h"

#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>
#include <vector>

namespace mm::render {
namespace {

constexpr float kEps = 1e-4f;

TEST(Camera, EyeSitsAtDistanceFromTarget) {
  Camera c;
  c.yawDegrees = 0;
  c.pitchDegrees = 0;
  c.distance = 3;
  c.target = {1, 1, 1};
  EXPECT_NEAR(glm::distance(c.eye(), c.target), 3.0f, kEps);
  EXPECT_NEAR(c.eye().z, 4.0f, kEps);  // yaw 0: the eye on +Z looking along -Z
  EXPECT_NEAR(glm::dot(c.right(), glm::vec3(1, 0, 0)), 1.0f, kEps);
  EXPECT_NEAR(glm::dot(c.up(), glm::vec3(0, 1, 0)), 1.0f, kEps);
}

TEST(Camera, OrbitZoomPanFollow) {
  Camera c;
  c.pitchDegrees = 80;
  c.orbit(10, 30);
  EXPECT_LE(c.pitchDegrees, 89.0f);  // clamped short of the pole
  const float d = c.distance;
  c.zoom(0.5f);
  EXPECT_NEAR(c.distance, 0.5f * d, kEps);
  const glm::vec3 t = c.target;
  c.pan(1.0f, 0.0f);
  EXPECT_NEAR(glm::distance(c.target, t + c.right()), 0.0f, kEps);
  c.follow({5, 0, 7});
  EXPECT_NEAR(c.target.x, 5.0f, kEps);
  EXPECT_NEAR(c.target.z, 7.0f, kEps);
  EXPECT_NEAR(c.target.y, t.y, kEps);  // height kept
}

TEST(Camera, FramingKeepsEveryPointOnScreenAndFillsIt) {
  Camera c;
  c.yawDegrees = 35;
  c.pitchDegrees = 15;
  const std::vector<glm::vec3> pts = {{-0.3f, 0, -0.2f}, {0.4f, 1.8f, 0.3f}, {0.1f, 0.9f, 1.0f}, {0, 0, 0.5f}};
  const float aspect = 16.0f / 9.0f;
  framePoints(c, pts, 0.0f, aspect, 1.05f);
  const glm::mat4 vp = c.projection(aspect) * c.view();
  float maxExtent = 0;
  for (const glm::vec3& p : pts) {
    const glm::vec4 clip = vp * glm::vec4(p, 1);
    const glm::vec2 ndc = glm::vec2(clip) / clip.w;
    EXPECT_LE(std::abs(ndc.x), 1.0f);
    EXPECT_LE(std::abs(ndc.y), 1.0f);
    maxExtent = std::max({maxExtent, std::abs(ndc.x), std::abs(ndc.y)});
  }
  EXPECT_GT(maxExtent, 0.9f);  // tight: some point reaches the border margin
}

}  // namespace
}  // namespace mm::render
