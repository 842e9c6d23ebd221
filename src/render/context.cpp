#include "render/context.h"

#include <glad/gl.h>

namespace mm::render {

std::string Context::describe() const {
  const auto* version = reinterpret_cast<const char*>(glGetString(GL_VERSION));
  const auto* renderer = reinterpret_cast<const char*>(glGetString(GL_RENDERER));
  return std::string(version ? version : "?") + " on " + (renderer ? renderer : "?");
}

Result<std::unique_ptr<Context>> createContext(const ContextOptions& options) {
  if (options.width <= 0 || options.height <= 0)
    return makeError("render size must be positive, got " + std::to_string(options.width) + "x" +
                     std::to_string(options.height));
  switch (options.backend) {
    case Backend::kOffscreen:
      return createOffscreenContext(options);
    case Backend::kWindow:
      return createWindowContext(options);
  }
  return makeError("unknown render back end");
}

}  // namespace mm::render
