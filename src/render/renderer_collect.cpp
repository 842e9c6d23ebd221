// Renderer::collect: the scene turned into instance arrays and contact-shadow blobs (CPU only, no GL).
#include <algorithm>

#include "render/renderer.h"

namespace mm::render {
namespace {

constexpr float kMarkerThickness = 0.004f;

Instance sphereAt(const glm::vec3& centre, float radius, const glm::vec3& colour, float opacity) {
  return {glm::vec4(centre, radius), glm::vec4(centre, 0.0f), glm::vec4(colour, opacity)};
}

Instance cylinderBetween(const glm::vec3& a, const glm::vec3& b, float radius, const glm::vec3& colour,
                         float opacity) {
  return {glm::vec4(a, radius), glm::vec4(b, 0.0f), glm::vec4(colour, opacity)};
}

}  // namespace

void Renderer::collect(const Scene& scene) {
  for (Batch* b : {&opaqueSpheres_, &opaqueCylinders_, &ghostSpheres_, &ghostCylinders_}) b->items.clear();
  blobs_.clear();
  const float floorY = scene.style.floorHeight;
  for (const Marker& m : scene.markers) {
    Batch& batch = m.opacity < 1.0f ? ghostCylinders_ : opaqueCylinders_;
    batch.items.push_back(cylinderBetween(m.position, m.position + glm::vec3(0, kMarkerThickness, 0), m.radius,
                                          m.colour, m.opacity));
  }
  for (const Trail& t : scene.trails) {
    Batch& spheres = t.opacity < 1.0f ? ghostSpheres_ : opaqueSpheres_;
    Batch& cylinders = t.opacity < 1.0f ? ghostCylinders_ : opaqueCylinders_;
    for (size_t i = 0; i < t.points.size(); ++i) {
      spheres.items.push_back(sphereAt(t.points[i], t.radius, t.colour, t.opacity));
      if (i > 0)
        cylinders.items.push_back(cylinderBetween(t.points[i - 1], t.points[i], t.radius, t.colour, t.opacity));
    }
  }
  for (const Figure& f : scene.figures) {
    const bool ghost = f.opacity < 1.0f;
    Batch& spheres = ghost ? ghostSpheres_ : opaqueSpheres_;
    Batch& cylinders = ghost ? ghostCylinders_ : opaqueCylinders_;
    const glm::vec3 jointColour = glm::mix(f.colour, glm::vec3(1.0f), 0.18f);
    for (size_t i = 0; i < f.points.size(); ++i) {
      const bool head = static_cast<int>(i) == f.headPoint;
      spheres.items.push_back(sphereAt(f.points[i] + f.offset, head ? f.headRadius : f.jointRadius,
                                       head ? f.colour : jointColour, f.opacity));
    }
    for (const auto& s : f.segments) {
      const glm::vec3 a = f.points[static_cast<size_t>(s[0])] + f.offset;
      const glm::vec3 b = f.points[static_cast<size_t>(s[1])] + f.offset;
      cylinders.items.push_back(cylinderBetween(a, b, f.boneRadius, f.colour, f.opacity));
    }
    if (!f.castsShadow || scene.style.shadowStrength <= 0.0f || !scene.style.drawFloor) continue;
    // Soft contact shadow: a blob under every joint and bone middle, wider and fainter with height.
    auto blob = [&](const glm::vec3& p, float weight) {
      const float h = std::max(p.y - floorY, 0.0f);
      const float fall = std::clamp(1.0f - h / 2.2f, 0.0f, 1.0f);
      if (fall <= 0.0f) return;
      blobs_.push_back(glm::vec4(p.x, p.z, 3.5f * f.jointRadius + 0.32f * h,
                                 scene.style.shadowStrength * weight * fall));
    };
    for (const glm::vec3& p : f.points) blob(p + f.offset, 1.0f);
    for (const auto& s : f.segments)
      blob(0.5f * (f.points[static_cast<size_t>(s[0])] + f.points[static_cast<size_t>(s[1])]) + f.offset, 0.9f);
  }
  // The floor area the shadow texture covers: the blobs' bounds, square, with a margin.
  if (!blobs_.empty()) {
    glm::vec2 lo(1e30f), hi(-1e30f);
    for (const glm::vec4& b : blobs_) {
      lo = glm::min(lo, glm::vec2(b.x, b.y) - b.z);
      hi = glm::max(hi, glm::vec2(b.x, b.y) + b.z);
    }
    const glm::vec2 centre = 0.5f * (lo + hi);
    const float half = 0.5f * std::max(hi.x - lo.x, hi.y - lo.y) * 1.05f + 0.01f;
    shadowRect_ = glm::vec4(centre - half, 1.0f / (2.0f * half), 1.0f / (2.0f * half));
  }
  stats_.opaqueInstances = static_cast<int>(opaqueSpheres_.items.size() + opaqueCylinders_.items.size());
  stats_.translucentInstances = static_cast<int>(ghostSpheres_.items.size() + ghostCylinders_.items.size());
  stats_.shadowBlobs = static_cast<int>(blobs_.size());
}

}  // namespace mm::render
