#include "render/renderer.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <cstring>
#include <glm/gtc/type_ptr.hpp>

#include "render/gl_util.h"
#include "render/meshes.h"

namespace mm::render {
namespace {

constexpr size_t kInitialInstances = 2048;
constexpr int kShadowTextureSize = 256;
const glm::vec3 kAmbientSky(0.80f, 0.86f, 0.95f);
const glm::vec3 kAmbientGround(0.45f, 0.42f, 0.40f);

const void* byteOffset(size_t bytes) { return reinterpret_cast<const void*>(bytes); }

}  // namespace

Result<std::unique_ptr<Renderer>> Renderer::create() {
  std::unique_ptr<Renderer> r(new Renderer());
  if (auto s = r->init(); !s) return s.error();
  return r;
}

Renderer::~Renderer() {
  for (GLuint p : {meshProgram_, sphereProgram_, backdropProgram_, shadowProgram_, floorShadowProgram_}) glDeleteProgram(p);
  for (Batch* b : {&opaqueSpheres_, &opaqueCylinders_, &ghostSpheres_, &ghostCylinders_}) {
    glDeleteVertexArrays(1, &b->vao);
    glDeleteBuffers(1, &b->buffer);
  }
  const GLuint buffers[3] = {cylinder_.vbo, cylinder_.ebo, shadowBuffer_};
  glDeleteBuffers(3, buffers);
  const GLuint vaos[2] = {emptyVao_, shadowVao_};
  glDeleteVertexArrays(2, vaos);
  glDeleteFramebuffers(1, &shadowFbo_);
  glDeleteFramebuffers(1, &backdropFbo_);
  glDeleteRenderbuffers(1, &backdropColour_);
  glDeleteTextures(1, &shadowTexture_);
}

Status Renderer::init() {
  struct Spec {
    GLuint* program;
    const char* vert;
    std::initializer_list<std::string_view> frag;
  };
  for (const Spec& spec : {Spec{&meshProgram_, "mesh.vert", {"lighting.glsl", "mesh.frag"}},
                           Spec{&sphereProgram_, "sphere.vert", {"lighting.glsl", "sphere.frag"}},
                           Spec{&backdropProgram_, "backdrop.vert", {"backdrop.frag"}},
                           Spec{&shadowProgram_, "shadow.vert", {"shadow.frag"}},
                           Spec{&floorShadowProgram_, "floor_shadow.vert", {"floor_shadow.frag"}}}) {
    auto program = buildProgram(spec.vert, spec.frag);
    if (!program) return program.error();
    *spec.program = *program;
  }
  auto loc = [](GLuint p, const char* name) { return glGetUniformLocation(p, name); };
  const GLuint m = meshProgram_, s = sphereProgram_, b = backdropProgram_;
  mu_ = {loc(m, "uViewProj"), loc(m, "uCylinder"), loc(m, "uEye"), loc(m, "uLightDir"), loc(m, "uSkyColour"),
         loc(m, "uGroundColour")};
  spu_ = {loc(s, "uView"), loc(s, "uProjection"), loc(s, "uLightDir"), loc(s, "uSkyColour"), loc(s, "uGroundColour")};
  bu_ = {loc(b, "uRight"),      loc(b, "uUp"),          loc(b, "uForward"),    loc(b, "uEye"),
         loc(b, "uFloorHeight"), loc(b, "uTile"),       loc(b, "uDrawFloor"),  loc(b, "uSkyTop"),
         loc(b, "uSkyHorizon"), loc(b, "uFloorLight"),  loc(b, "uFloorDark"),  loc(b, "uFadeDistance")};
  const GLuint f = floorShadowProgram_;
  fsu_ = {loc(f, "uViewProj"), loc(f, "uShadowRect"), loc(f, "uFloorHeight"), loc(f, "uShadow")};
  su_ = {loc(shadowProgram_, "uShadowRect")};

  const MeshData cylinder = unitCylinder(12);
  glGenBuffers(1, &cylinder_.vbo);
  glBindBuffer(GL_ARRAY_BUFFER, cylinder_.vbo);
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(cylinder.vertices.size() * sizeof(float)),
               cylinder.vertices.data(), GL_STATIC_DRAW);
  glGenBuffers(1, &cylinder_.ebo);
  glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, cylinder_.ebo);
  glBufferData(GL_ELEMENT_ARRAY_BUFFER, static_cast<GLsizeiptr>(cylinder.indices.size() * sizeof(std::uint16_t)),
               cylinder.indices.data(), GL_STATIC_DRAW);
  cylinder_.indexCount = static_cast<GLsizei>(cylinder.indices.size());
  initBatch(opaqueSpheres_, nullptr);
  initBatch(ghostSpheres_, nullptr);
  initBatch(opaqueCylinders_, &cylinder_);
  initBatch(ghostCylinders_, &cylinder_);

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
  if (auto st = initShadowTarget(); !st) return st;
  return checkGl("creating the renderer");
}

Status Renderer::initShadowTarget() {
  glGenTextures(1, &shadowTexture_);
  glBindTexture(GL_TEXTURE_2D, shadowTexture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, kShadowTextureSize, kShadowTextureSize, 0, GL_RED, GL_UNSIGNED_BYTE,
               nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  GLint previous = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &previous);
  glGenFramebuffers(1, &shadowFbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, shadowFbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, shadowTexture_, 0);
  const bool complete = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(previous));
  if (!complete) return makeError("the shadow framebuffer is incomplete");
  return okStatus();
}

void Renderer::initBatch(Batch& batch, const Mesh* mesh) {
  batch.items.reserve(kInitialInstances);
  glGenVertexArrays(1, &batch.vao);
  glBindVertexArray(batch.vao);
  if (mesh != nullptr) {
    batch.indexCount = mesh->indexCount;
    glBindBuffer(GL_ARRAY_BUFFER, mesh->vbo);
    glEnableVertexAttribArray(0);
    glVertexAttribPointer(0, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), nullptr);
    glEnableVertexAttribArray(1);
    glVertexAttribPointer(1, 3, GL_FLOAT, GL_FALSE, 6 * sizeof(float), byteOffset(3 * sizeof(float)));
    glBindBuffer(GL_ELEMENT_ARRAY_BUFFER, mesh->ebo);
  }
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

void Renderer::clear(const Style& style) {
  glClearColor(style.skyHorizon.r, style.skyHorizon.g, style.skyHorizon.b, 1.0f);
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glColorMask(GL_TRUE, GL_TRUE, GL_TRUE, GL_TRUE);
  glClear(GL_COLOR_BUFFER_BIT | GL_DEPTH_BUFFER_BIT);
}

void Renderer::draw(const Scene& scene, int width, int height) {
  const float aspect = static_cast<float>(width) / static_cast<float>(std::max(height, 1));
  collect(scene);
  GLint target = 0;
  glGetIntegerv(GL_DRAW_FRAMEBUFFER_BINDING, &target);
  drawShadowTexture();
  glBindFramebuffer(GL_FRAMEBUFFER, static_cast<GLuint>(target));
  glViewport(0, 0, width, height);
  const glm::mat4 view = scene.camera.view(), projection = scene.camera.projection(aspect);
  drawCachedBackdrop(scene, width, height, static_cast<GLuint>(target));
  drawFloorShadow(scene, projection * view);
  drawFigures(scene, view, projection);
  glBindVertexArray(0);
}

void Renderer::drawShadowTexture() {
  glBindFramebuffer(GL_FRAMEBUFFER, shadowFbo_);
  glViewport(0, 0, kShadowTextureSize, kShadowTextureSize);
  glClearColor(1.0f, 1.0f, 1.0f, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
  if (blobs_.empty()) return;
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_CULL_FACE);
  glEnable(GL_BLEND);
  glBlendEquation(GL_MIN);
  glUseProgram(shadowProgram_);
  glUniform4fv(su_.rect, 1, glm::value_ptr(shadowRect_));
  upload(shadowBuffer_, shadowCapacity_, blobs_.data(), blobs_.size(), sizeof(glm::vec4));
  glBindVertexArray(shadowVao_);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(blobs_.size()));
  glBlendEquation(GL_FUNC_ADD);
  glDisable(GL_BLEND);
}

namespace {
bool sameBytes(const void* a, const void* b, size_t n) { return std::memcmp(a, b, n) == 0; }
}  // namespace

bool Renderer::backdropCacheValid(const Scene& scene, int width, int height, int samples) const {
  const BackdropKey& k = backdropKey_;
  const Camera& c = scene.camera;
  const Style& s = scene.style;
  return k.width == width && k.height == height && k.samples == samples && k.camera.yawDegrees == c.yawDegrees &&
         k.camera.pitchDegrees == c.pitchDegrees && k.camera.distance == c.distance && k.camera.target == c.target &&
         k.camera.fovYDegrees == c.fovYDegrees && k.camera.nearPlane == c.nearPlane &&
         k.camera.farPlane == c.farPlane && sameBytes(&k.style.skyTop, &s.skyTop, sizeof(glm::vec3) * 4) &&
         k.style.tileMetres == s.tileMetres && k.style.floorHeight == s.floorHeight &&
         k.style.drawFloor == s.drawFloor;
}

void Renderer::drawCachedBackdrop(const Scene& scene, int width, int height, GLuint target) {
  const float aspect = static_cast<float>(width) / static_cast<float>(std::max(height, 1));
  GLint samples = 0;
  glGetIntegerv(GL_SAMPLES, &samples);
  if (backdropCacheBroken_) {
    clear(scene.style);
    drawBackdrop(scene, aspect);
    return;
  }
  if (!backdropCacheValid(scene, width, height, samples)) {
    if (backdropKey_.width != width || backdropKey_.height != height || backdropKey_.samples != samples) {
      if (backdropFbo_ == 0) glGenFramebuffers(1, &backdropFbo_);
      if (backdropColour_ == 0) glGenRenderbuffers(1, &backdropColour_);
      glBindRenderbuffer(GL_RENDERBUFFER, backdropColour_);
      glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
      glBindFramebuffer(GL_FRAMEBUFFER, backdropFbo_);
      glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, backdropColour_);
      if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE) {
        backdropCacheBroken_ = true;
        glBindFramebuffer(GL_FRAMEBUFFER, target);
        drawCachedBackdrop(scene, width, height, target);
        return;
      }
    }
    glBindFramebuffer(GL_FRAMEBUFFER, backdropFbo_);
    glViewport(0, 0, width, height);
    drawBackdrop(scene, aspect);
    ++stats_.backdropRedraws;
    backdropKey_ = {scene.camera, scene.style, width, height, samples};
  }
  glBindFramebuffer(GL_READ_FRAMEBUFFER, backdropFbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, target);
  glBlitFramebuffer(0, 0, width, height, 0, 0, width, height, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, target);
  glViewport(0, 0, width, height);
  if (!drainGlErrors().empty()) {  // e.g. a window whose sample layout cannot take the copy
    backdropCacheBroken_ = true;
    clear(scene.style);
    drawBackdrop(scene, aspect);
    return;
  }
  glClearDepth(1.0);
  glDepthMask(GL_TRUE);
  glClear(GL_DEPTH_BUFFER_BIT);
}

void Renderer::drawBackdrop(const Scene& scene, float aspect) {
  const Style& st = scene.style;
  const Camera& cam = scene.camera;
  const float tanY = std::tan(glm::radians(cam.fovYDegrees) * 0.5f);
  const glm::vec3 right = cam.right() * (tanY * aspect), up = cam.up() * tanY, forward = cam.forward();
  const glm::vec3 eye = cam.eye();
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glDisable(GL_BLEND);
  glDisable(GL_CULL_FACE);
  glUseProgram(backdropProgram_);
  glUniform3fv(bu_.right, 1, glm::value_ptr(right));
  glUniform3fv(bu_.up, 1, glm::value_ptr(up));
  glUniform3fv(bu_.forward, 1, glm::value_ptr(forward));
  glUniform3fv(bu_.eye, 1, glm::value_ptr(eye));
  glUniform1f(bu_.floorHeight, st.floorHeight);
  glUniform1f(bu_.tile, st.tileMetres);
  glUniform1i(bu_.drawFloor, st.drawFloor ? 1 : 0);
  glUniform3fv(bu_.skyTop, 1, glm::value_ptr(st.skyTop));
  glUniform3fv(bu_.skyHorizon, 1, glm::value_ptr(st.skyHorizon));
  glUniform3fv(bu_.floorLight, 1, glm::value_ptr(st.floorLight));
  glUniform3fv(bu_.floorDark, 1, glm::value_ptr(st.floorDark));
  glUniform1f(bu_.fade, std::max(14.0f, 5.0f * cam.distance));
  glBindVertexArray(emptyVao_);
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glDepthMask(GL_TRUE);
}

void Renderer::drawFloorShadow(const Scene& scene, const glm::mat4& viewProj) {
  if (blobs_.empty() || !scene.style.drawFloor) return;
  glDisable(GL_DEPTH_TEST);
  glDepthMask(GL_FALSE);
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_DST_COLOR, GL_ZERO, GL_ZERO, GL_ONE);
  glUseProgram(floorShadowProgram_);
  glUniformMatrix4fv(fsu_.viewProj, 1, GL_FALSE, glm::value_ptr(viewProj));
  glUniform4fv(fsu_.rect, 1, glm::value_ptr(shadowRect_));
  glUniform1f(fsu_.floorHeight, scene.style.floorHeight);
  glActiveTexture(GL_TEXTURE0);
  glBindTexture(GL_TEXTURE_2D, shadowTexture_);
  glUniform1i(fsu_.shadow, 0);
  glBindVertexArray(emptyVao_);
  glDrawArrays(GL_TRIANGLE_STRIP, 0, 4);
  glDisable(GL_BLEND);
  glDepthMask(GL_TRUE);
}

void Renderer::drawBatch(Batch& batch) {
  if (batch.items.empty()) return;
  upload(batch.buffer, batch.capacity, batch.items.data(), batch.items.size(), sizeof(Instance));
  glBindVertexArray(batch.vao);
  if (batch.indexCount == 0)
    glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(batch.items.size()));
  else
    glDrawElementsInstanced(GL_TRIANGLES, batch.indexCount, GL_UNSIGNED_SHORT, nullptr,
                            static_cast<GLsizei>(batch.items.size()));
}

void Renderer::drawFigures(const Scene& scene, const glm::mat4& view, const glm::mat4& projection) {
  const glm::mat4 viewProj = projection * view;
  const Camera& cam = scene.camera;
  const glm::vec3 eye = cam.eye();
  // Key light from above, over the viewer's left shoulder, so the visible side is always lit.
  const glm::vec3 kLightDir = glm::normalize(-0.55f * cam.forward() - 0.45f * cam.right() + 0.9f * glm::vec3(0, 1, 0));
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glUseProgram(meshProgram_);
  glUniformMatrix4fv(mu_.viewProj, 1, GL_FALSE, glm::value_ptr(viewProj));
  glUniform1i(mu_.cylinder, 1);
  glUniform3fv(mu_.eye, 1, glm::value_ptr(eye));
  glUniform3fv(mu_.lightDir, 1, glm::value_ptr(kLightDir));
  glUniform3fv(mu_.sky, 1, glm::value_ptr(kAmbientSky));
  glUniform3fv(mu_.ground, 1, glm::value_ptr(kAmbientGround));
  glUseProgram(sphereProgram_);
  glUniformMatrix4fv(spu_.view, 1, GL_FALSE, glm::value_ptr(view));
  glUniformMatrix4fv(spu_.projection, 1, GL_FALSE, glm::value_ptr(projection));
  glUniform3fv(spu_.lightDir, 1, glm::value_ptr(kLightDir));
  glUniform3fv(spu_.sky, 1, glm::value_ptr(kAmbientSky));
  glUniform3fv(spu_.ground, 1, glm::value_ptr(kAmbientGround));

  // Opaque: cylinders (back faces culled), then sphere impostors with alpha-to-coverage edges.
  glDisable(GL_BLEND);
  glEnable(GL_CULL_FACE);
  glUseProgram(meshProgram_);
  drawBatch(opaqueCylinders_);
  glDisable(GL_CULL_FACE);
  glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  glUseProgram(sphereProgram_);
  drawBatch(opaqueSpheres_);
  glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);

  // Translucent ghosts and markers over them.
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  glEnable(GL_CULL_FACE);
  glUseProgram(meshProgram_);
  drawBatch(ghostCylinders_);
  glDisable(GL_CULL_FACE);
  glUseProgram(sphereProgram_);
  drawBatch(ghostSpheres_);
  glDisable(GL_BLEND);
}

}  // namespace mm::render
