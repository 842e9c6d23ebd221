// What the renderer draws: skeleton figures (points + bone segments), trails, ground markers, a camera and a
// style. Plain data in world metres (Y up), filled by the caller (see scene_builder.h for skeletons and motions).
#pragma once

#include <array>
#include <glm/glm.hpp>
#include <vector>

#include "render/camera.h"

namespace mm::render {

// Paper Figures 7-9: originals red and orange, the synthesized motion yellow.
inline constexpr glm::vec3 kRed{0.86f, 0.20f, 0.17f};
inline constexpr glm::vec3 kOrange{0.96f, 0.55f, 0.12f};
inline constexpr glm::vec3 kYellow{0.98f, 0.84f, 0.18f};
inline constexpr glm::vec3 kBlue{0.22f, 0.47f, 0.82f};
inline constexpr glm::vec3 kGreen{0.25f, 0.68f, 0.35f};
inline constexpr glm::vec3 kGrey{0.55f, 0.57f, 0.60f};
inline constexpr glm::vec3 kViolet{0.62f, 0.24f, 0.86f};  // flight phases

// One skeleton in one pose: joints drawn as spheres, bones (index pairs into points) as cylinders.
struct Figure {
  std::vector<glm::vec3> points;
  std::vector<std::array<int, 2>> segments;
  glm::vec3 colour = kRed;
  float opacity = 1.0f;       // < 1: a ghost (onion skin), drawn blended, back to front, after the opaque
  glm::vec3 offset{0.0f};     // added to every point (side-by-side comparisons)
  float boneRadius = 0.022f;  // metres
  float jointRadius = 0.030f;
  int headPoint = -1;  // drawn as a larger sphere when >= 0
  float headRadius = 0.095f;
  bool castsShadow = true;
};

// A polyline (centre of mass, a hand, a foot over time).
struct Trail {
  std::vector<glm::vec3> points;
  glm::vec3 colour = kBlue;
  float radius = 0.008f;
  float opacity = 1.0f;
};

// A flat disc or ring (foot contact, flight phase), lying on the plane y = position.y.
struct Marker {
  glm::vec3 position{0.0f};
  glm::vec3 colour = kGreen;
  float radius = 0.07f;
  float innerRadius = 0.0f;  // > 0: a ring from innerRadius to radius
  float opacity = 0.85f;
};

struct Style {
  glm::vec3 skyTop{0.80f, 0.86f, 0.93f};
  glm::vec3 skyHorizon{0.97f, 0.97f, 0.98f};
  glm::vec3 floorLight{0.93f, 0.93f, 0.92f};
  glm::vec3 floorDark{0.82f, 0.83f, 0.84f};
  float tileMetres = 0.5f;
  float floorHeight = 0.0f;
  float shadowStrength = 0.7f;  // 0 = no contact shadows
  bool drawFloor = true;
};

struct Scene {
  std::vector<Figure> figures;
  std::vector<Trail> trails;
  std::vector<Marker> markers;
  Camera camera;
  Style style;
};

}  // namespace mm::render
