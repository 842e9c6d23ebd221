// The offscreen back end: an OSMesa core-profile 3.3 context (llvmpipe) drawing into a multisampled FBO.
// glad first: it stands in for <GL/gl.h>, which osmesa.h would include.
#include <glad/gl.h>
// clang-format off
#include <GL/osmesa.h>
// clang-format on

#include <vector>

#include "render/context.h"
#include "render/framebuffer.h"

namespace mm::render {
namespace {

class OffscreenContext final : public Context {
 public:
  OffscreenContext(OSMesaContext ctx, int samples) : ctx_(ctx), samples_(samples) {}
  ~OffscreenContext() override {
    if (OSMesaGetCurrentContext() == ctx_ || makeCurrent().ok()) fbo_.reset();  // GL objects die in their context
    OSMesaDestroyContext(ctx_);
  }

  Backend backend() const override { return Backend::kOffscreen; }

  Status makeCurrent() override {
    // OSMesa needs a colour buffer to make a context current; we draw into our FBO, so a 1x1 one suffices.
    if (OSMesaGetCurrentContext() != ctx_ && !OSMesaMakeCurrent(ctx_, winsys_, GL_UNSIGNED_BYTE, 1, 1))
      return makeError("OSMesaMakeCurrent failed");
    // Every OSMesa context shares one set of GL entry points; reload only when GLAD points elsewhere (a window).
    if (glad_glGetString == reinterpret_cast<PFNGLGETSTRINGPROC>(OSMesaGetProcAddress("glGetString")))
      return okStatus();
    if (gladLoadGL(reinterpret_cast<GLADloadfunc>(OSMesaGetProcAddress)) == 0)
      return makeError("could not load OpenGL functions from OSMesa");
    return okStatus();
  }

  Status init(int width, int height) {
    if (auto s = makeCurrent(); !s) return s;
    fbo_ = std::make_unique<Framebuffer>();
    return fbo_->resize(width, height, samples_);
  }

  int width() const override { return fbo_->width(); }
  int height() const override { return fbo_->height(); }
  Status resize(int width, int height) override { return fbo_->resize(width, height, samples_); }

  void beginFrame() override { fbo_->bind(); }
  Status readPixels(Image& out) override { return fbo_->read(out); }
  void endFrame() override {}

 private:
  OSMesaContext ctx_;
  int samples_;
  unsigned char winsys_[4] = {0, 0, 0, 0};
  std::unique_ptr<Framebuffer> fbo_;
};

}  // namespace

Result<std::unique_ptr<Context>> createOffscreenContext(const ContextOptions& options) {
  const int attribs[] = {OSMESA_FORMAT,
                         OSMESA_RGBA,
                         OSMESA_DEPTH_BITS,
                         0,
                         OSMESA_PROFILE,
                         OSMESA_CORE_PROFILE,
                         OSMESA_CONTEXT_MAJOR_VERSION,
                         3,
                         OSMESA_CONTEXT_MINOR_VERSION,
                         3,
                         0};
  OSMesaContext ctx = OSMesaCreateContextAttribs(attribs, nullptr);
  if (ctx == nullptr) return makeError("OSMesa could not create an OpenGL 3.3 core context (libosmesa6 installed?)");
  auto context = std::make_unique<OffscreenContext>(ctx, options.samples);
  if (auto s = context->init(options.width, options.height); !s) return s.error();
  return std::unique_ptr<Context>(std::move(context));
}

}  // namespace mm::render
