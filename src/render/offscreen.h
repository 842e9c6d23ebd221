// Offscreen rendering in one object: an OSMesa context, a renderer and the read-back image. Used by the
// `render` command, the golden-image tests and the benchmark.
#pragma once

#include <memory>

#include "core/base/error.h"
#include "core/plot/image.h"
#include "render/context.h"
#include "render/renderer.h"
#include "render/scene.h"

namespace mm::render {

class Offscreen {
 public:
  static Result<std::unique_ptr<Offscreen>> create(int width, int height, int samples = 4);

  // Draws `scene` and reads it back into image(); no allocation once warm.
  Status render(const Scene& scene);
  // Clears and reads back only (the benchmark's empty frame).
  Status renderEmpty(const Style& style);

  const Image& image() const { return image_; }
  Context& context() { return *context_; }
  Renderer& renderer() { return *renderer_; }
  float aspect() const { return static_cast<float>(context_->width()) / static_cast<float>(context_->height()); }

 private:
  Offscreen() = default;
  std::unique_ptr<Context> context_;  // declared first: destroyed last
  std::unique_ptr<Renderer> renderer_;
  Image image_;
};

}  // namespace mm::render
