// The scene's meshes, materials and textures on the GPU, and the draws over them.
#pragma once
#include <vector>

#include "gpu/program.h"
#include "gpu/resources.h"
#include "scene/scene.h"

namespace penumbra::render {

class GpuScene {
 public:
  // Uploads every mesh into one interleaved vertex buffer (position, normal, uv: 32 bytes)
  // and one index buffer. Requires a current GL 4.5 context.
  explicit GpuScene(const scene::Scene& scene);

  // Draws every mesh, setting uBaseColor and binding its texture at unit 0; meshes whose
  // material has a texture use `textured`, the rest `untextured` (both already configured
  // with their view uniforms). Single-sided meshes (Mesh::doubleSided false) are drawn with
  // their back faces culled, as the camera sees them.
  void drawShaded(const gpu::Program& untextured, const gpu::Program& textured) const;
  // Draws every mesh with one program and no material state (depth views, peeling): one
  // glMultiDrawElementsBaseVertex, both sides of every triangle (shadows are two-sided).
  void drawAll() const;

  bool hasTextures() const { return !textures_.empty(); }
  size_t triangleCount() const { return triangles_; }
  const Bounds3& bounds() const { return bounds_; }

 private:
  struct Draw {
    GLsizei count;
    size_t firstIndex;
    GLint baseVertex;
    glm::vec4 baseColor;
    int texture;  // index into textures_, or -1
    bool cullBackFaces;  // !Mesh::doubleSided
  };
  gpu::VertexArray vao_;
  gpu::Buffer vertices_;
  gpu::Buffer indices_;
  std::vector<gpu::Texture> textures_;
  std::vector<Draw> draws_;
  std::vector<GLsizei> counts_;
  std::vector<const void*> offsets_;
  std::vector<GLint> baseVertices_;
  size_t triangles_ = 0;
  Bounds3 bounds_;
};

}  // namespace penumbra::render
