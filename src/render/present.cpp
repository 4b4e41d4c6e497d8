// Presenter: fullscreen triangle over a texture.
#include "render/present.h"
#include "gpu/bindings.h"

namespace penumbra::render {

Presenter::Presenter() : program_(gpu::Program::graphics("fullscreen.vert", "present.frag")) {
  GLuint vao = 0;
  glCreateVertexArrays(1, &vao);
  vao_ = gpu::VertexArray(vao);
}

void Presenter::draw(GLuint texture, int x, int y, int width, int height, float exposure, bool grey,
                     const glm::vec3& background) const {
  glViewport(x, y, width, height);
  glDisable(GL_DEPTH_TEST);
  glDisable(GL_BLEND);
  program_.set("uExposure", exposure);
  program_.set("uGrey", grey ? 1 : 0);
  program_.set("uBackground", background);
  program_.use();
  glBindTextureUnit(BIND_TEX_PASS_INPUT, texture);
  glBindVertexArray(vao_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
}

}  // namespace penumbra::render
