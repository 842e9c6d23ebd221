#include "render/renderer.h"

#include <algorithm>
#include <cstddef>
#include <glm/gtc/type_ptr.hpp>

#include "render/gl_util.h"

namespace mm::render {
namespace {

constexpr size_t kInitialInstances = 2048;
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
  for (GLuint p : {impostorProgram_, decalProgram_, backdropProgram_, shadowProgram_, floorShadowProgram_})
    glDeleteProgram(p);
  for (Batch* b : {&opaque_, &ghosts_, &decals_}) {
    glDeleteVertexArrays(1, &b->vao);
    glDeleteBuffers(1, &b->buffer);
  }
  glDeleteBuffers(1, &shadowBuffer_);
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
  for (const Spec& spec : {Spec{&impostorProgram_, "impostor.vert", {"lighting.glsl", "impostor.frag"}},
                           Spec{&decalProgram_, "decal.vert", {"lighting.glsl", "decal.frag"}},
                           Spec{&backdropProgram_, "backdrop.vert", {"backdrop.frag"}},
                           Spec{&shadowProgram_, "shadow.vert", {"shadow.frag"}},
                           Spec{&floorShadowProgram_, "floor_shadow.vert", {"floor_shadow.frag"}}}) {
    auto program = buildProgram(spec.vert, spec.frag);
    if (!program) return program.error();
    *spec.program = *program;
  }
  auto loc = [](GLuint p, const char* name) { return glGetUniformLocation(p, name); };
  const GLuint i = impostorProgram_, d = decalProgram_, b = backdropProgram_;
  iu_ = {loc(i, "uView"), loc(i, "uProjection"), loc(i, "uLightDir"), loc(i, "uSkyColour"), loc(i, "uGroundColour")};
  du_ = {loc(d, "uViewProj"), loc(d, "uViewDir"), loc(d, "uLightDir"), loc(d, "uSkyColour"), loc(d, "uGroundColour")};
  bu_ = {loc(b, "uRight"),       loc(b, "uUp"),         loc(b, "uForward"),   loc(b, "uEye"),
         loc(b, "uFloorHeight"), loc(b, "uTile"),       loc(b, "uDrawFloor"), loc(b, "uSkyTop"),
         loc(b, "uSkyHorizon"),  loc(b, "uFloorLight"), loc(b, "uFloorDark"), loc(b, "uFadeDistance")};
  const GLuint f = floorShadowProgram_;
  fsu_ = {loc(f, "uViewProj"), loc(f, "uShadowRect"), loc(f, "uFloorHeight"), loc(f, "uShadow")};
  su_ = {loc(shadowProgram_, "uShadowRect")};

  for (Batch* batch : {&opaque_, &ghosts_, &decals_}) initBatch(*batch);
  unsorted_.reserve(kInitialInstances);
  depthOrder_.reserve(kInitialInstances);

  glGenVertexArrays(1, &emptyVao_);
  glGenVertexArrays(1, &shadowVao_);
  glBindVertexArray(shadowVao_);
  glGenBuffers(1, &shadowBuffer_);
  glBindBuffer(GL_ARRAY_BUFFER, shadowBuffer_);
  shadowCapacity_ = kInitialInstances;
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(shadowCapacity_ * sizeof(glm::vec4)), nullptr, GL_DYNAMIC_DRAW);
  glEnableVertexAttribArray(0);
  glVertexAttribPointer(0, 4, GL_FLOAT, GL_FALSE, sizeof(glm::vec4), nullptr);
  glVertexAttribDivisor(0, 1);
  glBindVertexArray(0);
  blobs_.reserve(kInitialInstances);
  if (auto st = initShadowTarget(); !st) return st;
  return checkGl("creating the renderer");
}

void Renderer::initBatch(Batch& batch) {
  batch.items.reserve(kInitialInstances);
  glGenVertexArrays(1, &batch.vao);
  glBindVertexArray(batch.vao);
  glGenBuffers(1, &batch.buffer);
  glBindBuffer(GL_ARRAY_BUFFER, batch.buffer);
  batch.capacity = kInitialInstances;
  glBufferData(GL_ARRAY_BUFFER, static_cast<GLsizeiptr>(batch.capacity * sizeof(Instance)), nullptr, GL_DYNAMIC_DRAW);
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
  sortTranslucent(scene.camera);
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

void Renderer::drawBatch(Batch& batch) {
  if (batch.items.empty()) return;
  upload(batch.buffer, batch.capacity, batch.items.data(), batch.items.size(), sizeof(Instance));
  glBindVertexArray(batch.vao);
  glDrawArraysInstanced(GL_TRIANGLE_STRIP, 0, 4, static_cast<GLsizei>(batch.items.size()));
}

void Renderer::drawFigures(const Scene& scene, const glm::mat4& view, const glm::mat4& projection) {
  const Camera& cam = scene.camera;
  // Key light from above, over the viewer's left shoulder, so the visible side is always lit.
  const glm::vec3 lightDir = glm::normalize(-0.55f * cam.forward() - 0.45f * cam.right() + 0.9f * glm::vec3(0, 1, 0));
  const glm::mat4 viewProj = projection * view;
  const glm::vec3 toEye = -cam.forward();
  glUseProgram(impostorProgram_);
  glUniformMatrix4fv(iu_.view, 1, GL_FALSE, glm::value_ptr(view));
  glUniformMatrix4fv(iu_.projection, 1, GL_FALSE, glm::value_ptr(projection));
  glUniform3fv(iu_.lightDir, 1, glm::value_ptr(lightDir));
  glUniform3fv(iu_.sky, 1, glm::value_ptr(kAmbientSky));
  glUniform3fv(iu_.ground, 1, glm::value_ptr(kAmbientGround));
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_LESS);
  glDisable(GL_CULL_FACE);

  // Opaque bones, joints and trails in one draw; alpha-to-coverage turns the analytic edge into MSAA coverage.
  glDisable(GL_BLEND);
  glEnable(GL_SAMPLE_ALPHA_TO_COVERAGE);
  drawBatch(opaque_);
  glDisable(GL_SAMPLE_ALPHA_TO_COVERAGE);

  // Floor decals under everything translucent (on the floor, they are the farthest thing along any ray from a
  // camera above it), then the translucent impostors back to front.
  glEnable(GL_BLEND);
  glBlendFuncSeparate(GL_SRC_ALPHA, GL_ONE_MINUS_SRC_ALPHA, GL_ZERO, GL_ONE);
  if (!decals_.items.empty()) {
    glUseProgram(decalProgram_);
    glUniformMatrix4fv(du_.viewProj, 1, GL_FALSE, glm::value_ptr(viewProj));
    glUniform3fv(du_.viewDir, 1, glm::value_ptr(toEye));
    glUniform3fv(du_.lightDir, 1, glm::value_ptr(lightDir));
    glUniform3fv(du_.sky, 1, glm::value_ptr(kAmbientSky));
    glUniform3fv(du_.ground, 1, glm::value_ptr(kAmbientGround));
    glDepthFunc(GL_LEQUAL);
    glDepthMask(GL_FALSE);
    drawBatch(decals_);
    glDepthMask(GL_TRUE);
    glDepthFunc(GL_LESS);
    glUseProgram(impostorProgram_);
  }
  drawBatch(ghosts_);
  glDisable(GL_BLEND);
}

}  // namespace mm::render
