// Draws a Scene into the framebuffer bound by the Context (context.h): backdrop (sky + checkered floor, cached),
// soft contact shadows, ray-cast capsule and sphere impostors (one quad each) for bones, joints and trails,
// floor decals for markers, then translucent things (ghosts, faint trails) sorted back to front. GL resources are
// made once; each frame refills CPU-side instance arrays (no allocation once warm) and uploads them with
// glBufferSubData into buffers that only grow.
#pragma once

#include <glad/gl.h>

#include <cstdint>
#include <glm/glm.hpp>
#include <memory>
#include <vector>

#include "core/base/error.h"
#include "render/scene.h"

namespace mm::render {

// One instanced quad: a capsule from start to end (a sphere when they coincide), or a floor decal
// (see shaders/impostor.vert, shaders/decal.vert).
struct Instance {
  glm::vec4 start;   // xyz, radius
  glm::vec4 end;     // xyz (capsules); decals: x = inner radius
  glm::vec4 colour;  // rgb, opacity
};

struct FrameStats {
  int opaqueInstances = 0;
  int translucentInstances = 0;
  int decals = 0;
  int shadowBlobs = 0;
  int bufferGrowths = 0;    // buffer re-allocations so far (0 after warm-up in a steady scene)
  int backdropRedraws = 0;  // times the sky and floor were shaded (the rest of the frames copy the cache)
};

class Renderer {
 public:
  // Needs a current context (Context::makeCurrent); compiles the embedded shaders.
  static Result<std::unique_ptr<Renderer>> create();
  ~Renderer();
  Renderer(const Renderer&) = delete;
  Renderer& operator=(const Renderer&) = delete;

  // Draws into the bound framebuffer, viewport width x height pixels.
  void draw(const Scene& scene, int width, int height);
  // Clears colour and depth to the sky colour (the "empty frame" baseline of the benchmark).
  void clear(const Style& style);

  const FrameStats& stats() const { return stats_; }
  // The translucent instances of the last frame in drawing order (back to front), for tests.
  const std::vector<Instance>& translucentOrder() const { return ghosts_.items; }

 private:
  struct Batch {
    GLuint vao = 0, buffer = 0;
    size_t capacity = 0;  // instances the buffer holds
    std::vector<Instance> items;
  };

  Renderer() = default;
  Status init();
  Status initShadowTarget();
  void initBatch(Batch& batch);
  void upload(GLuint buffer, size_t& capacity, const void* data, size_t count, size_t stride);
  void collect(const Scene& scene);
  void sortTranslucent(const Camera& camera);
  void drawShadowTexture();
  void drawBackdrop(const Scene& scene, float aspect);
  // Draws the backdrop through a cache: re-rendered only when the camera, style, size or samples change,
  // else copied (glBlitFramebuffer) into the bound target. Falls back to drawing when the copy is impossible.
  void drawCachedBackdrop(const Scene& scene, int width, int height, GLuint target);
  bool backdropCacheValid(const Scene& scene, int width, int height, int samples) const;
  void drawFloorShadow(const Scene& scene, const glm::mat4& viewProj);
  void drawFigures(const Scene& scene, const glm::mat4& view, const glm::mat4& projection);
  void drawBatch(Batch& batch);

  GLuint impostorProgram_ = 0, decalProgram_ = 0, backdropProgram_ = 0, shadowProgram_ = 0, floorShadowProgram_ = 0;
  GLuint emptyVao_ = 0, shadowVao_ = 0, shadowBuffer_ = 0, shadowFbo_ = 0, shadowTexture_ = 0;
  size_t shadowCapacity_ = 0;
  Batch opaque_, ghosts_, decals_;
  std::vector<Instance> unsorted_;                           // translucent instances in scene order
  std::vector<std::pair<float, std::uint32_t>> depthOrder_;  // (depth, index) for the back-to-front sort
  std::vector<glm::vec4> blobs_;                             // x, z, radius, strength
  glm::vec4 shadowRect_{0.0f, 0.0f, 1.0f, 1.0f};             // x0, z0, 1 / width, 1 / depth
  FrameStats stats_;
  // Backdrop cache: a framebuffer like the target holding the last sky + floor, and what it was drawn for.
  struct BackdropKey {
    Camera camera;
    Style style;
    int width = 0, height = 0, samples = -1;
  };
  GLuint backdropFbo_ = 0, backdropColour_ = 0;
  BackdropKey backdropKey_;
  bool backdropCacheBroken_ = false;

  struct ImpostorUniforms {
    GLint view, projection, lightDir, sky, ground;
  } iu_{};
  struct DecalUniforms {
    GLint viewProj, viewDir, lightDir, sky, ground;
  } du_{};
  struct BackdropUniforms {
    GLint right, up, forward, eye, floorHeight, tile, drawFloor, skyTop, skyHorizon, floorLight, floorDark, fade;
  } bu_{};
  struct FloorShadowUniforms {
    GLint viewProj, rect, floorHeight, shadow;
  } fsu_{};
  struct ShadowUniforms {
    GLint rect;
  } su_{};
};

}  // namespace mm::render
