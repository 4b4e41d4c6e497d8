// DebugView: one fullscreen-triangle program with a mode uniform.
#include "render/debug_view.h"
#include "gpu/bindings.h"

#include <algorithm>

namespace penumbra::render {

DebugView::DebugView() : program_(gpu::Program::graphics("fullscreen.vert", "debug_view.frag")) {
  GLuint vao = 0;
  glCreateVertexArrays(1, &vao);
  vao_ = gpu::VertexArray(vao);
}

void DebugView::draw(int x, int y, int width, int height) const {
  glViewport(x, y, width, height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  program_.use();
  glBindVertexArray(vao_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

void DebugView::drawLam(const Renderer& r, DebugMode mode, int layer, int x, int y, int width, int height) const {
  const Lam* lam = r.lam();
  if (!lam) return;
  lam->bindForDisplay(program_);
  program_.set("uMode", static_cast<int>(mode));
  program_.set("uLayer", layer);
  glBindTextureUnit(BIND_TEX_GBUFFER_POSITION, r.positionTexture());
  glBindTextureUnit(BIND_TEX_GBUFFER_NORMAL, r.normalTexture());
  if (mode == DebugMode::kLamAtt || mode == DebugMode::kLamDepth) {
    int side = std::min(width, height);
    draw(x + (width - side) / 2, y + (height - side) / 2, side, side);
  } else {
    draw(x, y, width, height);
  }
}

void DebugView::drawError(GLuint shadowA, GLuint shadowB, float scale, int x, int y, int width, int height) const {
  program_.set("uMode", static_cast<int>(DebugMode::kError));
  program_.set("uScale", scale);
  glBindTextureUnit(BIND_TEX_DEBUG_SHADOW_A, shadowA);
  glBindTextureUnit(BIND_TEX_DEBUG_SHADOW_B, shadowB);
  draw(x, y, width, height);
}

}  // namespace penumbra::render
