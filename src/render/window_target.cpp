// The window's framebuffer: bind, clear, scissor, read back.
#include "render/window_target.h"

#include <algorithm>
#include <cmath>
#include <vector>

#include "gpu/gl.h"

namespace penumbra::render {

void bindWindow(int width, int height) {
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(0, 0, std::max(width, 1), std::max(height, 1));
}

void clearViewport(int width, int height, const glm::vec3& colour) {
  glViewport(0, 0, width, height);
  glClearColor(colour.x, colour.y, colour.z, 1.0f);
  glClear(GL_COLOR_BUFFER_BIT);
}

ScissorRegion::ScissorRegion(int x, int y, int width, int height) {
  glEnable(GL_SCISSOR_TEST);
  glScissor(x, y, width, height);
}

ScissorRegion::~ScissorRegion() { glDisable(GL_SCISSOR_TEST); }

namespace {
float srgbToLinear(float v) { return v <= 0.04045f ? v / 12.92f : std::pow((v + 0.055f) / 1.055f, 2.4f); }
}  // namespace

Image readDisplayed(int x, int y, int width, int height) {
  std::vector<unsigned char> px(static_cast<size_t>(width) * height * 4);
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glReadPixels(x, y, width, height, GL_RGBA, GL_UNSIGNED_BYTE, px.data());
  Image out(width, height, {"R", "G", "B"});
  for (int row = 0; row < height; ++row)
    for (int col = 0; col < width; ++col) {
      const unsigned char* p = &px[(static_cast<size_t>(height - 1 - row) * width + col) * 4];  // GL rows bottom-up
      for (int c = 0; c < 3; ++c) out.at(col, row, c) = srgbToLinear(p[c] / 255.0f);
    }
  return out;
}

}  // namespace penumbra::render
