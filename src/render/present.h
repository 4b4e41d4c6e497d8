// Draws a linear image texture into the current framebuffer's viewport (sRGB encoded).
#pragma once
#include "gpu/program.h"
#include "gpu/resources.h"

namespace penumbra::render {

class Presenter {
 public:
  Presenter();
  // grey: show channel R unencoded (attenuation); otherwise RGB * exposure over `background`
  // (linear, weighted by 1 - A: where nothing was drawn), sRGB encoded.
  void draw(GLuint texture, int x, int y, int width, int height, float exposure = 1.0f, bool grey = false,
            const glm::vec3& background = glm::vec3(0.0f)) const;

 private:
  gpu::Program program_;
  gpu::VertexArray vao_;
};

}  // namespace penumbra::render
