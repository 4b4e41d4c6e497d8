// GpuScene: upload and draw.
#include "render/gpu_scene.h"
#include "core/error.h"
#include "gpu/bindings.h"
#include "scene/lod.h"

namespace penumbra::render {

namespace {
struct Vertex {
  glm::vec3 position;
  glm::vec3 normal;
  glm::vec2 uv;
};
static_assert(sizeof(Vertex) == 32);
}  // namespace

GpuScene::GpuScene(const scene::Scene& scene) : bounds_(scene.bounds()) {
  std::vector<Vertex> vertices;
  std::vector<uint32_t> indices;
  for (const scene::Mesh& m : scene.meshes) {
    if (m.indices.empty()) continue;
    Draw d{};
    d.count = static_cast<GLsizei>(m.indices.size());
    d.firstIndex = indices.size();
    d.baseVertex = static_cast<GLint>(vertices.size());
    d.baseColor = glm::vec4(1.0f);
    d.texture = -1;
    d.cullBackFaces = !m.doubleSided;
    if (m.material >= 0 && m.material < static_cast<int>(scene.materials.size())) {
      const scene::Material& mat = scene.materials[m.material];
      d.baseColor = mat.baseColorFactor;
      d.texture = mat.baseColorTexture;
    }
    for (const glm::vec3& p : m.positions) d.bounds.extend(p);
    for (size_t i = 0; i < m.positions.size(); ++i) {
      Vertex v{m.positions[i], i < m.normals.size() ? m.normals[i] : glm::vec3(0, 1, 0),
               i < m.uvs.size() ? m.uvs[i] : glm::vec2(0.0f)};
      vertices.push_back(v);
    }
    indices.insert(indices.end(), m.indices.begin(), m.indices.end());
    triangles_ += m.triangleCount();
    draws_.push_back(d);
  }
  for (const Draw& d : draws_) {
    counts_.push_back(d.count);
    offsets_.push_back(reinterpret_cast<const void*>(d.firstIndex * sizeof(uint32_t)));
    baseVertices_.push_back(d.baseVertex);
  }

  vertices_ = gpu::createBuffer(static_cast<GLsizeiptr>(vertices.size() * sizeof(Vertex)), vertices.data(), 0);
  indices_ = gpu::createBuffer(static_cast<GLsizeiptr>(indices.size() * sizeof(uint32_t)), indices.data(), 0);
  GLuint vao = 0;
  glCreateVertexArrays(1, &vao);
  vao_ = gpu::VertexArray(vao);
  glVertexArrayVertexBuffer(vao, 0, vertices_.id(), 0, sizeof(Vertex));
  glVertexArrayElementBuffer(vao, indices_.id());
  const GLuint offsets[] = {offsetof(Vertex, position), offsetof(Vertex, normal), offsetof(Vertex, uv)};
  const GLint sizes[] = {3, 3, 2};
  for (GLuint a = 0; a < 3; ++a) {
    glEnableVertexArrayAttrib(vao, a);
    glVertexArrayAttribFormat(vao, a, sizes[a], GL_FLOAT, GL_FALSE, offsets[a]);
    glVertexArrayAttribBinding(vao, a, 0);
  }

  // Base-colour textures are sRGB-encoded (glTF): SRGB8_ALPHA8 decodes them on sampling.
  for (const scene::Texture& t : scene.textures) {
    if (t.width <= 0 || t.height <= 0) {
      textures_.emplace_back();
      continue;
    }
    GLuint id = 0;
    glCreateTextures(GL_TEXTURE_2D, 1, &id);
    int levels = 1 + static_cast<int>(std::floor(std::log2(std::max(t.width, t.height))));
    glTextureStorage2D(id, levels, GL_SRGB8_ALPHA8, t.width, t.height);
    glPixelStorei(GL_UNPACK_ALIGNMENT, 1);
    glTextureSubImage2D(id, 0, 0, 0, t.width, t.height, GL_RGBA, GL_UNSIGNED_BYTE, t.rgba.data());
    glGenerateTextureMipmap(id);
    glTextureParameteri(id, GL_TEXTURE_MIN_FILTER, GL_LINEAR_MIPMAP_LINEAR);
    glTextureParameteri(id, GL_TEXTURE_MAG_FILTER, GL_LINEAR);
    textures_.emplace_back(id);
  }
}

void GpuScene::drawAll() const {
  if (draws_.empty()) return;
  glBindVertexArray(vao_.id());
  glMultiDrawElementsBaseVertex(GL_TRIANGLES, counts_.data(), GL_UNSIGNED_INT, offsets_.data(),
                                static_cast<GLsizei>(draws_.size()), baseVertices_.data());
}

void GpuScene::buildLods(const scene::Scene& scene) {
  if (lodsBuilt_) return;
  lodsBuilt_ = true;
  // The levels go after the full meshes' indices, which stay where the draws find them.
  const size_t full = draws_.empty() ? 0 : draws_.back().firstIndex + draws_.back().count;
  std::vector<uint32_t> levels;
  size_t d = 0;
  for (const scene::Mesh& m : scene.meshes) {
    if (m.indices.empty()) continue;
    PENUMBRA_CHECK(d < draws_.size() && draws_[d].count == static_cast<GLsizei>(m.indices.size()),
                   "GpuScene::buildLods: not the scene it was made from");
    for (const scene::LodLevel& l : scene::buildLods(m)) {
      draws_[d].lods.push_back({full + levels.size(), static_cast<GLsizei>(l.indices.size())});
      draws_[d].lodErrors.push_back(l.errorM);
      levels.insert(levels.end(), l.indices.begin(), l.indices.end());
    }
    ++d;
  }
  if (levels.empty()) return;
  // One buffer for both: the full indices copied on the GPU, the levels uploaded after them.
  gpu::Buffer indices = gpu::createBuffer(static_cast<GLsizeiptr>((full + levels.size()) * sizeof(uint32_t)), nullptr);
  glCopyNamedBufferSubData(indices_.id(), indices.id(), 0, 0, static_cast<GLsizeiptr>(full * sizeof(uint32_t)));
  glNamedBufferSubData(indices.id(), static_cast<GLintptr>(full * sizeof(uint32_t)),
                       static_cast<GLsizeiptr>(levels.size() * sizeof(uint32_t)), levels.data());
  indices_ = std::move(indices);
  glVertexArrayElementBuffer(vao_.id(), indices_.id());
}

size_t GpuScene::drawShaded(const gpu::Program& untextured, const gpu::Program& textured, const DrawDetail& detail) const {
  glBindVertexArray(vao_.id());
  glCullFace(GL_BACK);  // front faces counter-clockwise, GL's default
  bool culling = false;
  size_t drawn = 0;
  for (const Draw& d : draws_) {
    if (d.cullBackFaces != culling) {
      culling = d.cullBackFaces;
      culling ? glEnable(GL_CULL_FACE) : glDisable(GL_CULL_FACE);
    }
    bool tex = d.texture >= 0 && d.texture < static_cast<int>(textures_.size()) && textures_[d.texture];
    const gpu::Program& prog = tex ? textured : untextured;
    prog.use();
    glProgramUniform4fv(prog.id(), prog.location("uBaseColor"), 1, &d.baseColor[0]);
    if (tex) glBindTextureUnit(BIND_TEX_PASS_INPUT, textures_[d.texture].id());
    size_t first = d.firstIndex;
    GLsizei count = d.count;
    if (detail.errorPerMetre > 0.0f && !d.lods.empty()) {
      // The nearest point of the mesh's bounds to the eye: no vertex is nearer.
      const glm::vec3 nearest = glm::clamp(detail.eye, d.bounds.lo, d.bounds.hi);
      const int level = scene::pickLod(d.lodErrors, detail.errorPerMetre * glm::distance(detail.eye, nearest));
      if (level >= 0) first = d.lods[level].firstIndex, count = d.lods[level].count;
    }
    glDrawElementsBaseVertex(GL_TRIANGLES, count, GL_UNSIGNED_INT,
                             reinterpret_cast<const void*>(first * sizeof(uint32_t)), d.baseVertex);
    drawn += static_cast<size_t>(count) / 3;
  }
  glDisable(GL_CULL_FACE);
  return drawn;
}

}  // namespace penumbra::render
