#include "render/offscreen.h"

namespace mm::render {

Result<std::unique_ptr<Offscreen>> Offscreen::create(int width, int height, int samples) {
  ContextOptions options;
  options.backend = Backend::kOffscreen;
  options.width = width;
  options.height = height;
  options.samples = samples;
  auto context = createContext(options);
  if (!context) return context.error();
  std::unique_ptr<Offscreen> o(new Offscreen());
  o->context_ = std::move(*context);
  auto renderer = Renderer::create();
  if (!renderer) return renderer.error();
  o->renderer_ = std::move(*renderer);
  return o;
}

Status Offscreen::render(const Scene& scene) {
  if (auto s = context_->makeCurrent(); !s) return s;
  context_->beginFrame();
  renderer_->draw(scene, context_->width(), context_->height());
  auto s = context_->readPixels(image_);
  context_->endFrame();
  return s;
}

Status Offscreen::renderEmpty(const Style& style) {
  if (auto s = context_->makeCurrent(); !s) return s;
  context_->beginFrame();
  renderer_->clear(style);
  auto s = context_->readPixels(image_);
  context_->endFrame();
  return s;
}

}  // namespace mm::render
