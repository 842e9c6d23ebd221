// The 3D view's own render target: a multisampled colour + depth framebuffer the renderer draws into, resolved
// into a texture that the app shows behind the panels (ImGui background draw list). This keeps the 3D view
// independent of the window's layout: the renderer always draws a full target of the view's size.
#pragma once

namespace mm::app {

class ViewTarget {
 public:
  ViewTarget() = default;
  ~ViewTarget();
  ViewTarget(const ViewTarget&) = delete;
  ViewTarget& operator=(const ViewTarget&) = delete;

  // (Re)allocates when the size changes; needs a current GL context. false on an incomplete framebuffer.
  bool resize(int width, int height, int samples);
  void bind() const;     // draw target + viewport
  void resolve() const;  // multisampled colour -> texture
  unsigned texture() const { return texture_; }
  int width() const { return width_; }
  int height() const { return height_; }

 private:
  void release();
  int width_ = 0, height_ = 0, samples_ = 0;
  unsigned msFbo_ = 0, msColour_ = 0, msDepth_ = 0;
  unsigned fbo_ = 0, texture_ = 0;
};

}  // namespace mm::app
