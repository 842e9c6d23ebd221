#include "render/framebuffer.h"

#include <algorithm>
#include <cstring>

#include "render/gl_util.h"

namespace mm::render {

Framebuffer::~Framebuffer() { release(); }

void Framebuffer::release() {
  if (drawFbo_ == 0) return;
  glDeleteFramebuffers(1, &drawFbo_);
  glDeleteFramebuffers(1, &resolveFbo_);
  const GLuint rbs[2] = {colourRb_, depthRb_};
  glDeleteRenderbuffers(2, rbs);
  glDeleteTextures(1, &resolveTex_);
  drawFbo_ = colourRb_ = depthRb_ = resolveFbo_ = resolveTex_ = 0;
  width_ = height_ = samples_ = 0;
}

Status Framebuffer::resize(int width, int height, int samples) {
  if (width <= 0 || height <= 0)
    return makeError("framebuffer size must be positive, got " + std::to_string(width) + "x" + std::to_string(height));
  GLint maxSamples = 0;
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  samples = std::clamp(samples, 0, static_cast<int>(maxSamples));
  if (samples == 1) samples = 0;
  if (drawFbo_ != 0 && width == width_ && height == height_ && samples == samples_) return okStatus();
  release();
  width_ = width;
  height_ = height;
  samples_ = samples;

  glGenRenderbuffers(1, &colourRb_);
  glBindRenderbuffer(GL_RENDERBUFFER, colourRb_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glGenRenderbuffers(1, &depthRb_);
  glBindRenderbuffer(GL_RENDERBUFFER, depthRb_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  glGenFramebuffers(1, &drawFbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, colourRb_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, depthRb_);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    return makeError("the multisampled framebuffer is incomplete");

  glGenTextures(1, &resolveTex_);
  glBindTexture(GL_TEXTURE_2D, resolveTex_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &resolveFbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, resolveFbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, resolveTex_, 0);
  if (glCheckFramebufferStatus(GL_FRAMEBUFFER) != GL_FRAMEBUFFER_COMPLETE)
    return makeError("the resolve framebuffer is incomplete");
  glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  return checkGl("creating the offscreen framebuffer");
}

void Framebuffer::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  glViewport(0, 0, width_, height_);
}

void Framebuffer::resolve() {
  if (drawFbo_ == 0) return;
  glBindFramebuffer(GL_READ_FRAMEBUFFER, drawFbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, resolveFbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

Status Framebuffer::read(Image& out) {
  if (drawFbo_ == 0) return makeError("reading a framebuffer that was never sized");
  resolve();
  glBindFramebuffer(GL_READ_FRAMEBUFFER, resolveFbo_);
  readBoundPixels(width_, height_, rows_, out);
  glBindFramebuffer(GL_FRAMEBUFFER, drawFbo_);
  return checkGl("reading back the offscreen framebuffer");
}

void readBoundPixels(int width, int height, std::vector<std::uint8_t>& scratch, Image& out) {
  const size_t rowBytes = static_cast<size_t>(width) * 3;
  scratch.resize(rowBytes * static_cast<size_t>(height));
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(0, 0, width, height, GL_RGB, GL_UNSIGNED_BYTE, scratch.data());
  out.width = width;
  out.height = height;
  out.pixels.resize(scratch.size());
  for (int y = 0; y < height; ++y)
    std::memcpy(out.pixels.data() + static_cast<size_t>(y) * rowBytes,
                scratch.data() + static_cast<size_t>(height - 1 - y) * rowBytes, rowBytes);
}

}  // namespace mm::render
