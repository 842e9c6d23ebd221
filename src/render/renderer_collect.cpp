// Renderer::collect: the scene turned into instance arrays and contact-shadow blobs (CPU only, no GL), and the
// back-to-front order of the translucent instances.
#include <algorithm>

#include "render/renderer.h"

namespace mm::render {
namespace {

Instance sphereAt(const glm::vec3& centre, float radius, const glm::vec3& colour, float opacity) {
  return {glm::vec4(centre, radius), glm::vec4(centre, 0.0f), glm::vec4(colour, opacity)};
}

Instance capsuleBetween(const glm::vec3& a, const glm::vec3& b, float radius, const glm::vec3& colour, float opacity) {
  return {glm::vec4(a, radius), glm::vec4(b, 0.0f), glm::vec4(colour, opacity)};
}

}  // namespace

void Renderer::collect(const Scene& scene) {
  for (Batch* b : {&opaque_, &ghosts_, &decals_}) b->items.clear();
  unsorted_.clear();
  blobs_.clear();
  const float floorY = scene.style.floorHeight;
  for (const Marker& m : scene.markers)
    decals_.items.push_back({glm::vec4(m.position, m.radius), glm::vec4(std::max(m.innerRadius, 0.0f), 0, 0, 0),
                             glm::vec4(m.colour, m.opacity)});
  for (const Trail& t : scene.trails) {
    std::vector<Instance>& out = t.opacity < 1.0f ? unsorted_ : opaque_.items;
    if (t.points.size() == 1) out.push_back(sphereAt(t.points[0], t.radius, t.colour, t.opacity));
    for (size_t i = 1; i < t.points.size(); ++i)
      out.push_back(capsuleBetween(t.points[i - 1], t.points[i], t.radius, t.colour, t.opacity));
  }
  for (const Figure& f : scene.figures) {
    std::vector<Instance>& out = f.opacity < 1.0f ? unsorted_ : opaque_.items;
    const glm::vec3 jointColour = glm::mix(f.colour, glm::vec3(1.0f), 0.18f);
    for (const auto& s : f.segments) {
      const glm::vec3 a = f.points[static_cast<size_t>(s[0])] + f.offset;
      const glm::vec3 b = f.points[static_cast<size_t>(s[1])] + f.offset;
      out.push_back(capsuleBetween(a, b, f.boneRadius, f.colour, f.opacity));
    }
    for (size_t i = 0; i < f.points.size(); ++i) {
      const bool head = static_cast<int>(i) == f.headPoint;
      out.push_back(sphereAt(f.points[i] + f.offset, head ? f.headRadius : f.jointRadius, head ? f.colour : jointColour,
                             f.opacity));
    }
    if (!f.castsShadow || scene.style.shadowStrength <= 0.0f || !scene.style.drawFloor) continue;
    // Soft contact shadow: a blob under every joint and bone middle, wider and fainter with height.
    auto blob = [&](const glm::vec3& p, float weight) {
      const float h = std::max(p.y - floorY, 0.0f);
      const float fall = std::clamp(1.0f - h / 2.2f, 0.0f, 1.0f);
      if (fall <= 0.0f) return;
      blobs_.push_back(
          glm::vec4(p.x, p.z, 3.5f * f.jointRadius + 0.32f * h, scene.style.shadowStrength * weight * fall));
    };
    for (const glm::vec3& p : f.points) blob(p + f.offset, 1.0f);
    for (const auto& s : f.segments)
      blob(0.5f * (f.points[static_cast<size_t>(s[0])] + f.points[static_cast<size_t>(s[1])]) + f.offset, 0.9f);
  }
  // The floor area the shadow texture covers: the blobs' bounds with a margin (each axis on its own, so a row
  // of figures does not pay for a square).
  if (!blobs_.empty()) {
    glm::vec2 lo(1e30f), hi(-1e30f);
    for (const glm::vec4& b : blobs_) {
      lo = glm::min(lo, glm::vec2(b.x, b.y) - b.z);
      hi = glm::max(hi, glm::vec2(b.x, b.y) + b.z);
    }
    const glm::vec2 size = (hi - lo) * 1.05f + 0.02f, centre = 0.5f * (lo + hi);
    shadowRect_ = glm::vec4(centre - 0.5f * size, 1.0f / size.x, 1.0f / size.y);
  }
  stats_.opaqueInstances = static_cast<int>(opaque_.items.size());
  stats_.translucentInstances = static_cast<int>(unsorted_.size());
  stats_.decals = static_cast<int>(decals_.items.size());
  stats_.shadowBlobs = static_cast<int>(blobs_.size());
}

// Back to front along the view direction by each instance's middle, so overlapping translucent things blend in
// the right order whatever their order in the scene (ties keep the scene order: deterministic images).
void Renderer::sortTranslucent(const Camera& camera) {
  const glm::vec3 eye = camera.eye(), forward = camera.forward();
  depthOrder_.clear();
  for (size_t i = 0; i < unsorted_.size(); ++i) {
    const Instance& in = unsorted_[i];
    const glm::vec3 middle = 0.5f * (glm::vec3(in.start) + glm::vec3(in.end));
    depthOrder_.emplace_back(glm::dot(middle - eye, forward), static_cast<std::uint32_t>(i));
  }
  std::sort(depthOrder_.begin(), depthOrder_.end(),
            [](const auto& a, const auto& b) { return a.first != b.first ? a.first > b.first : a.second < b.second; });
  for (const auto& [depth, index] : depthOrder_) ghosts_.items.push_back(unsorted_[index]);
}

}  // namespace mm::render
