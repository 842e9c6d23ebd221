#include "app/view_target.h"

#include <glad/gl.h>

#include <algorithm>

namespace mm::app {

ViewTarget::~ViewTarget() { release(); }

void ViewTarget::release() {
  if (msFbo_) glDeleteFramebuffers(1, &msFbo_);
  if (fbo_) glDeleteFramebuffers(1, &fbo_);
  if (msColour_) glDeleteRenderbuffers(1, &msColour_);
  if (msDepth_) glDeleteRenderbuffers(1, &msDepth_);
  if (texture_) glDeleteTextures(1, &texture_);
  msFbo_ = fbo_ = msColour_ = msDepth_ = texture_ = 0;
  width_ = height_ = 0;
}

bool ViewTarget::resize(int width, int height, int samples) {
  width = std::max(1, width);
  height = std::max(1, height);
  GLint maxSamples = 1;
  glGetIntegerv(GL_MAX_SAMPLES, &maxSamples);
  samples = std::clamp(samples, 1, std::max(1, maxSamples));
  if (width == width_ && height == height_ && samples == samples_ && msFbo_) return true;
  release();
  width_ = width;
  height_ = height;
  samples_ = samples;
  glGenRenderbuffers(1, &msColour_);
  glBindRenderbuffer(GL_RENDERBUFFER, msColour_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_RGBA8, width, height);
  glGenRenderbuffers(1, &msDepth_);
  glBindRenderbuffer(GL_RENDERBUFFER, msDepth_);
  glRenderbufferStorageMultisample(GL_RENDERBUFFER, samples, GL_DEPTH_COMPONENT24, width, height);
  glGenFramebuffers(1, &msFbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, msFbo_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_RENDERBUFFER, msColour_);
  glFramebufferRenderbuffer(GL_FRAMEBUFFER, GL_DEPTH_ATTACHMENT, GL_RENDERBUFFER, msDepth_);
  const bool msOk = glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glGenTextures(1, &texture_);
  glBindTexture(GL_TEXTURE_2D, texture_);
  glTexImage2D(GL_TEXTURE_2D, 0, GL_RGBA8, width, height, 0, GL_RGBA, GL_UNSIGNED_BYTE, nullptr);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MIN_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_MAG_FILTER, GL_NEAREST);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_S, GL_CLAMP_TO_EDGE);
  glTexParameteri(GL_TEXTURE_2D, GL_TEXTURE_WRAP_T, GL_CLAMP_TO_EDGE);
  glBindTexture(GL_TEXTURE_2D, 0);
  glGenFramebuffers(1, &fbo_);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_);
  glFramebufferTexture2D(GL_FRAMEBUFFER, GL_COLOR_ATTACHMENT0, GL_TEXTURE_2D, texture_, 0);
  const bool ok = msOk && glCheckFramebufferStatus(GL_FRAMEBUFFER) == GL_FRAMEBUFFER_COMPLETE;
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  return ok;
}

void ViewTarget::bind() const {
  glBindFramebuffer(GL_FRAMEBUFFER, msFbo_);
  glViewport(0, 0, width_, height_);
}

void ViewTarget::resolve() const {
  glBindFramebuffer(GL_READ_FRAMEBUFFER, msFbo_);
  glBindFramebuffer(GL_DRAW_FRAMEBUFFER, fbo_);
  glBlitFramebuffer(0, 0, width_, height_, 0, 0, width_, height_, GL_COLOR_BUFFER_BIT, GL_NEAREST);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
}

}  // namespace mm::app
