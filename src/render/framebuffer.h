// An offscreen render target: a multisampled colour + depth framebuffer object resolved into a single-sampled
// colour texture, which is read back into an mm::Image (offscreen renders) or sampled directly (the app shows
// its 3D view as that texture behind the panels). Needs a current GL context; no allocation when the size is
// unchanged.
#pragma once

#include <glad/gl.h>

#include <cstdint>
#include <vector>

#include "core/base/error.h"
#include "core/plot/image.h"

namespace mm::render {

class Framebuffer {
 public:
  Framebuffer() = default;
  ~Framebuffer();
  Framebuffer(const Framebuffer&) = delete;
  Framebuffer& operator=(const Framebuffer&) = delete;

  // (Re)creates the attachments when the size or sample count changes. `samples` is clamped to GL_MAX_SAMPLES;
  // 0 or 1 means no multisampling.
  Status resize(int width, int height, int samples);
  // Binds the (multisampled) draw target and sets the viewport.
  void bind() const;
  // Resolves the samples into the colour texture (leaves the default framebuffer bound).
  void resolve();
  // Resolves the samples and reads the colour into `out` (top row first, RGB); `out` keeps its storage.
  Status read(Image& out);
  // The resolved colour (RGBA8, bottom row first as GL textures are), valid after resolve() or read().
  GLuint texture() const { return resolveTex_; }

  int width() const { return width_; }
  int height() const { return height_; }
  int samples() const { return samples_; }

 private:
  void release();

  int width_ = 0, height_ = 0, samples_ = 0;
  GLuint drawFbo_ = 0, colourRb_ = 0, depthRb_ = 0;  // multisampled when samples_ > 1
  GLuint resolveFbo_ = 0, resolveTex_ = 0;           // single-sampled copy: glReadPixels, or sampled
  std::vector<std::uint8_t> rows_;                   // read-back buffer (bottom row first)
};

// Reads the currently bound read framebuffer (width x height, bottom-up) into `out` top-down.
void readBoundPixels(int width, int height, std::vector<std::uint8_t>& scratch, Image& out);

}  // namespace mm::render
