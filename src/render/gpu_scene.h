// The scene's meshes, materials and textures on the GPU, and the draws over them.
#pragma once
#include <vector>

#include "gpu/program.h"
#include "gpu/resources.h"
#include "scene/scene.h"

namespace penumbra::render {

// How coarse GpuScene::drawShaded may draw each mesh (scene/lod.h).
struct DrawDetail {
  glm::vec3 eye{0.0f};         // world space, metres
  float errorPerMetre = 0.0f;  // allowed error in metres per metre of distance from eye; >= 0
};

class GpuScene {
 public:
  // Uploads every mesh into one interleaved vertex buffer (position, normal, uv: 32 bytes)
  // and one index buffer. Requires a current GL 4.5 context.
  explicit GpuScene(const scene::Scene& scene);

  // Draws every mesh, setting uBaseColor and binding its texture at unit 0; meshes whose
  // material has a texture use `textured`, the rest `untextured` (both already configured
  // with their view uniforms). Single-sided meshes (Mesh::doubleSided false) are drawn with
  // their back faces culled, as the camera sees them.
  // `detail` lets a mesh be drawn at a coarser level (scene/lod.h): its coarsest level whose
  // error is at most detail.errorPerMetre times the distance from detail.eye to the mesh's
  // bounds (0 there, the eye inside them: the full mesh). With errorPerMetre 0 (the default),
  // or before buildLods(), every mesh is drawn in full. Returns the triangles drawn.
  size_t drawShaded(const gpu::Program& untextured, const gpu::Program& textured, const DrawDetail& detail = {}) const;
  // Builds every mesh's levels of detail and uploads them beside the full meshes (about 0.1 s
  // for the engine's 121k triangles, so only when a caller first wants them). `scene` must be
  // the one this was made from. Later calls do nothing.
  void buildLods(const scene::Scene& scene);
  bool hasLods() const { return lodsBuilt_; }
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
    Bounds3 bounds;      // the mesh's vertices, world space
    struct Level {
      size_t firstIndex;
      GLsizei count;
    };
    std::vector<Level> lods;       // coarser levels (after buildLods)
    std::vector<float> lodErrors;  // theirs, metres, ascending (scene::LodLevel::errorM)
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
  bool lodsBuilt_ = false;
  Bounds3 bounds_;
};

}  // namespace penumbra::render
