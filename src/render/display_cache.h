// The presented 3-D view kept in an RGBA8 target: redrawn only when what it shows changes,
// copied to the window every frame (on llvmpipe a copy costs about a third of presenting the
// linear RGBA32F image again). The viewer also keeps one at the 3-D view's own reduced size
// while moving, presented there and scaled up by the copy (Viewer::present).
#pragma once
#include "gpu/resources.h"

namespace penumbra::render {

class DisplayCache {
 public:
  // Makes the target width x height (reallocated when the size changes) and binds it as the
  // framebuffer to draw into; true when it was reallocated (its content is then undefined).
  bool bind(int width, int height);
  // Copies the target into the window's framebuffer (0), same size.
  void blitToWindow() const;
  // Copies the target over the window's framebuffer (0) of windowWidth x windowHeight,
  // bilinearly filtered where the sizes differ.
  void blitToWindow(int windowWidth, int windowHeight) const;
  bool sized(int width, int height) const { return fbo_ && width == width_ && height == height_; }

 private:
  gpu::Texture colour_;
  gpu::Framebuffer fbo_;
  int width_ = 0, height_ = 0;
};

}  // namespace penumbra::render
