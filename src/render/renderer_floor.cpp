// The floor of a frame: sky and checkered floor (through a cache), and the soft contact shadows (blobs drawn
// top-down into a small texture with MIN blending, then multiplied onto the floor).
#include <algorithm>
#include <cmath>
#include <cstring>
#include <glm/gtc/type_ptr.hpp>

#include "render/gl_util.h"
#include "render/renderer.h"

namespace mm::render {
namespace {

constexpr int kShadowTextureSize = 128;

}  // namespace

Status Renderer::initShadowTarget() {
  glGenTextures(1, &shadowTexture_);
  glBindTexture(GL_TEXTURE_2D, shadowTexture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_R8, kShadowTextureSize, kShadowTextureSize, 0, GL_RED, GL_UNSIGNED_BYTE, nullptr);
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
         k.style.tileMetres == s.tileMetres && k.style.floorHeight == s.floorHeight && k.style.drawFloor == s.drawFloor;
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

}  // namespace mm::render
