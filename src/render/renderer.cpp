#include "render/renderer.h"

#include <algorithm>
#include <cstddef>
#include <glm/gtc/type_ptr.hpp>

#include "render/gl_util.h"
#include "render/meshes.h"

namespace mm::render {
namespace {

constexpr size_t kInitialInstances = 2048;
constexpr float kMarkerThickness = 0.004f;

Instance sphereAt(const glm::vec3& centre, float radius, const glm::vec3& colour, float opacity) {
  return {glm::vec4(centre, radius), glm::vec4(centre, 0.0f), glm::vec4(colour, opacity)};
}

Instance cylinderBetween(const glm::vec3& a, const glm::vec3& b, float radius, const glm::vec3& colour,
                         float opacity) {
  return {glm::vec4(a, radius), glm::vec4(b, 0.0f), glm::vec4(colour, opacity)};
}

void uploadMesh(const MeshData& data, GLuint& vbo, GLuint& ebo) {
  glGenBuffers(1, &vbo);
  glBindBuffer(GL_ARRAY_BUFFER, vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.vertices.size() * sizeof(float)),
               data.vertices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &ebo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(data.indices.size() * sizeof(std::uint16_t)),
               data.indices.data(), GL_STATIC_DRAW);
}

const void* byteOffset(size_t bytes) { return reinterpret_cast<const void*>(bytes); }

}  // namespace

Result<std::unique_ptr<Renderer>> Renderer::create() {
  std::unique_ptr<Renderer> r(new Renderer());
  if (auto s = r->init(); !s) return s.error();
  return r;
}

Renderer::~Renderer() {
  glDeleteProgram(meshProgram_);
  glDeleteProgram(backdropProgram_);
  glDeleteProgram(shadowProgram_);
  for (Batch* b : {&opaqueSpheres_, &opaqueCylinders_, &ghostSpheres_, &ghostCylinders_}) {
    glDeleteVertexArrays(1, &b->vao);
    glDeleteBuffers(1, &b->buffer);
  }
  const GLuint buffers[5] = {sphere_.vbo, sphere_.ebo, cylinder_.vbo, cylinder_.ebo, shadowBuffer_};
  glDeleteBuffers(5, buffers);
  const GLuint vaos[2] = {emptyVao_, shadowVao_};
  glDeleteVertexArrays(2, vaos);
}

Status Renderer::init() {
  auto mesh = buildProgram("mesh.vert", "mesh.frag");
  if (!mesh) return mesh.error();
  meshProgram_ = *mesh;
  auto backdrop = buildProgram("backdrop.vert", "backdrop.frag");
  if (!backdrop) return backdrop.error();
  backdropProgram_ = *backdrop;
  auto shadow = buildProgram("shadow.vert", "shadow.frag");
  if (!shadow) return shadow.error();
  shadowProgram_ = *shadow;

  auto loc = [](GLuint p, const char* name) { return glGetUniformLocation(p, name); };
  mu_ = {loc(meshProgram_, "uViewProj"), loc(meshProgram_, "uCylinder"),  loc(meshProgram_, "uEye"),
         loc(meshProgram_, "uLightDir"), loc(meshProgram_, "uSkyColour"), loc(meshProgram_, "uGroundColour")};
  const GLuint b = backdropProgram_;
  bu_ = {loc(b, "uInvViewProj"), loc(b, "uViewProj"),  loc(b, "uEye"),       loc(b, "uFloorHeight"),
         loc(b, "uTile"),        loc(b, "uDrawFloor"), loc(b, "uSkyTop"),    loc(b, "uSkyHorizon"),
         loc(b, "uFloorLight"),  loc(b, "uFloorDark"), loc(b, "uFadeDistance")};
  su_ = {loc(shadowProgram_, "uViewProj"), loc(shadowProgram_, "uFloorHeight"), loc(shadowProgram_, "uApply")};

  const MeshData sphere = unitSphere(20, 12), cylinder = unitCylinder(18);
  uploadMesh(sphere, sphere_.vbo, sphere_.ebo);
  sphere_.indexCount = static_cast<GLsizei>(sphere.indices.size());
  uploadMesh(cylinder, cylinder_.vbo, cylinder_.ebo);
  cylinder_.indexCount = static_cast<GLsizei>(cylinder.indices.size());
  initBatch(opaqueSpheres_, sphere_, false);
  initBatch(ghostSpheres_, sphere_, false);
  initBatch(opaqueCylinders_, cylinder_, true);
  initBatch(ghostCylinders_, cylinder_, true);

  glGenVertexArrays(1, &emptyVao_);
  glGenVertexArrays(1, &shadowVao_);
  glBindVertexArray(shadowVao_);
  glGenBuffers(1, &shadowBuffer_);
  glBindBuffer(GL_ARRAY_BUFFER, shadowBuffer_);
  shadowCapacity_ = kInitialInstances;
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(shadowCapacity_ * sizeof(glm::vec4)), nullptr,
               GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
  glVertexAttribDivisor(0, 1);
  glBindVertexArray(0);
  blobs_.reserve(kInitialInstances);
  return checkGl("creating the renderer");
}

void Renderer::initBatch(Batch& batch, const Mesh& mesh, bool cylinder) {
  batch.cylinder = cylinder;
  batch.indexCount = mesh.indexCount;
  batch.items.reserve(kInitialInstances);
  glGenVertexArrays(1, &batch.vao);
  glBindVertexArray(batch.vao);
  glBindBuffer(GL_ARRAY_BUFFER, mesh.vbo);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
  glEnableVertexAttribArray(1);
  glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), byteOffset(3 * sizeof(float)));
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh.ebo);
  glGenBuffers(1, &batch.buffer);
  glBindBuffer(GL_ARRAY_BUFFER, batch.buffer);
  batch.capacity = kInitialInstances;
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(batch.capacity * sizeof(Instance)), nullptr,
               GL_DYNAMIC_DRAW);
  for (GLuint a = 0; a < 3; ++a) {
    glEnableVertexAttribArray(2 + a);
    glVertexAttribPointer(2 + a, 4, GL_FLOAT, GL_FALSE, sizeof(Instance), byteOffset(a * sizeof(glm::vec4)));
    glVertexAttribDivisor(2 + a, 1);
  }
  glBindVertexArray(0);
}

void Renderer::upload(GLuint buffer, size_t& capacity, const void* data, size_t count, size_t stride) {
  glBindBuffer(GL_ARRAY_BUFFER, buffer);
  if (count > capacity) {  // grows only when a scene outgrows every earlier one
    capacity = std::max(count, capacity * 2);
    glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(capacity * stride), nullptr, GL_DYNAMIC_DRAW);
    ++stats_.bufferGrowths;
  }
  if (count > 0) glBufferSubData(GL_ARRAY_BUFFER, 0, static_cast<GLsizeiptr>(count * stride), data);
}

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
      if (i > 0) cylinders.items.push_back(cylinderBetween(t.points[i - 1], t.points[i], t.radius, t.colour, t.opacity));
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
    if (!f.castsShadow || scene.style.shadowStrength <= 0.0f) continue;
    // Soft contact shadow: a blob under every joint and bone middle, wider and fainter with height.
    auto blob = [&](const glm::vec3& p, float weight) {
      const float h = std::max(p.y - floorY, 0.0f);
      const float fall = std::clamp(1.0f - h / 1.1f, 0.0f, 1.0f);
      if (fall <= 0.0f) return;
      blobs_.push_back(glm::vec4(p.x, p.z, 3.0f * f.jointRadius + 0.45f * h,
                                 scene.style.shadowStrength * weight * fall * fall));
    };
    for (const glm::vec3& p : f.points) blob(p + f.offset, 1.0f);
    for (const auto& s : f.segments)
      blob(0.5f * (f.points[static_cast<size_t>(s[0])] + f.points[static_cast<size_t>(s[1])]) + f.offset, 0.9f);
  }
  stats_.opaqueInstances = static_cast<int>(opaqueSpheres_.items.size() + opaqueCylinders_.items.size());
  stats_.translucentInstances = static_cast<int>(ghostSpheres_.items.size() + ghostCylinders_.items.size());
  stats_.shadowBlobs = static_cast<int>(blobs_.size());
}

void Renderer::drawBatch(Batch& batch) {
  if (batch.items.empty()) return;
  upload(batch.buffer, batch.capacity, batch.items.data(), batch.items.size(), sizeof(Instance));
  glUniform1i(mu_.cylinder, batch.cylinder ? 1 : 0);
  glBindVertexArray(batch.vao);
  glDrawElementsInstanced(GL_TRIANGLES, batch.indexCount, GL_UNSIGNED_SHORT, nullptr,
                          static_cast<GLsizei>(batch.items.size()));
}

void Renderer::clear(const Style& style) {
  glClearColor(style.skyHorizon.r, style.skyHorizon.g, style.skyHorizon.b, 1.0f);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void Renderer::draw(const Scene& scene, int width, int height) {
  const Style& st = scene.style;
  const float aspect = static_cast<float>(width) / static_cast<float>(std::max(height, 1));
  const glm::mat4 viewProj = scene.camera.projection(aspect) * scene.camera.view();
  const glm::vec3 eye = scene.camera.eye();
  collect(scene);
  clear(st);

  // 1. Sky and floor, writing the floor's depth.
  glDisable(GL_BLEND);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_ALWAYS);
  glUseProgram(backdropProgram_);
  glUniformMatrix4fv(bu_.invViewProj, 1, GL_FALSE, glm::value_ptr(glm::inverse(viewProj)));
  glUniformMatrix4fv(bu_.viewProj, 1, GL_FALSE, glm::value_ptr(viewProj));
  glUniform3fv(bu_.eye, 1, glm::value_ptr(eye));
  glUniform1f(bu_.floorHeight, st.floorHeight);
  glUniform1f(bu_.tile, st.tileMetres);
  glUniform1i(bu_.drawFloor, st.drawFloor ? 1 : 0);
  glUniform3fv(bu_.skyTop, 1, glm::value_ptr(st.skyTop));
  glUniform3fv(bu_.skyHorizon, 1, glm::value_ptr(st.skyHorizon));
  glUniform3fv(bu_.floorLight, 1, glm::value_ptr(st.floorLight));
  glUniform3fv(bu_.floorDark, 1, glm::value_ptr(st.floorDark));
  glUniform1f(bu_.fade, std::max(12.0f, 4.0f * scene.camera.distance));
  glBindVertexArray(emptyVao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthFunc(GL_LESS);

  // 2. Contact shadows: MIN of the blobs into alpha, then colour *= alpha (alpha back to 1).
  if (!blobs_.empty() && st.drawFloor) {
    glDisable(GL_DEPTH_TEST);
    glDepthMask(GL_FALSE);
    glEnable(GL_BLEND);
    glUseProgram(shadowProgram_);
    glUniformMatrix4fv(su_.viewProj, 1, GL_FALSE, glm::value_ptr(viewProj));
    glUniform1f(su_.floorHeight, st.floorHeight);
    upload(shadowBuffer_, shadowCapacity_, blobs_.data(), blobs_.size(), sizeof(glm::vec4));
    glBindVertexArray(shadowVao_);
    const auto count = static_cast<GLsizei>(blobs_.size());
    glColorMask(GL_FALSE, GL_FALSE, GL_FALSE, GL_TRUE);
    glBlendEquation(GL_MIN);
    glUniform1i(su_.apply, 0);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, count);
    glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
    glBlendEquation(GL_FUNC_ADD);
    glBlendFuncSeparate(GL_ZERO, GL_DST_ALPHA, GL_ONE, GL_ZERO);
    glUniform1i(su_.apply, 1);
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, count);
    glDepthMask(GL_TRUE);
    glEnable(GL_DEPTH_TEST);
  }

  // 3. Opaque joints, bones, trails, markers; 4. translucent ghosts over them.
  glUseProgram(meshProgram_);
  glUniformMatrix4fv(mu_.viewProj, 1, GL_FALSE, glm::value_ptr(viewProj));
  glUniform3fv(mu_.eye, 1, glm::value_ptr(eye));
  const glm::vec3 light = glm::normalize(glm::vec3(0.35f, 0.85f, 0.45f));
  glUniform3fv(mu_.lightDir, 1, glm::value_ptr(light));
  glUniform3fv(mu_.sky, 1, glm::value_ptr(glm::vec3(0.80f, 0.86f, 0.95f)));
  glUniform3fv(mu_.ground, 1, glm::value_ptr(glm::vec3(0.45f, 0.42f, 0.40f)));
  glDisable(GL_BLEND);
  drawBatch(opaqueSpheres_);
  drawBatch(opaqueCylinders_);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  drawBatch(ghostCylinders_);
  drawBatch(ghostSpheres_);
  glDisable(GL_BLEND);
  glBindVertexArray(0);
}

}  // namespace mm::render
