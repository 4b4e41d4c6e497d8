// The previewer's debug views over a renderer's last frame: the LAM's layers per pixel, a LAM
// layer as the light's centre sees it, and the error heat map between two shadow images
// (shaders/debug_view.frag). Draws into the current framebuffer's viewport.
#pragma once
#include "gpu/program.h"
#include "gpu/resources.h"
#include "render/renderer.h"

namespace penumbra::render {

enum class DebugMode {
  kLayerIndex = 0,  // the layer each pixel's surface falls in, one colour per layer
  kLayerCount = 1,  // layers held by the pixel's LAM texel, one colour per count
  kLayerDepth = 2,  // depth of layer k at the pixel's texel (grey; green where the pixel is in k)
  kLamAtt = 3,      // layer k's factor (visible share of the light above its horizon), centre's view
  kLamDepth = 4,    // layer k's depth in the light centre's view
  kError = 5,       // |ATT a - ATT b| * scale: black, red (1), yellow (2), white (3)
};

class DebugView {
 public:
  DebugView();
  // Modes kLayerIndex..kLamDepth: needs renderer.lam() (does nothing without one). The light
  // views (kLamAtt, kLamDepth) are drawn square, centred in the viewport.
  void drawLam(const Renderer& renderer, DebugMode mode, int layer, int x, int y, int width, int height) const;
  // kError between two RG shadow textures (R = ATT, G = coverage) of the same size.
  void drawError(GLuint shadowA, GLuint shadowB, float scale, int x, int y, int width, int height) const;

 private:
  void draw(int x, int y, int width, int height) const;
  gpu::Program program_;
  gpu::VertexArray vao_;
};

}  // namespace penumbra::render
