// makePlane and makeBox.
#include "scene/shapes.h"

namespace penumbra::scene {

namespace {

void transform(Mesh& mesh, const glm::mat4& m) {
  glm::mat3 nm = glm::transpose(glm::inverse(glm::mat3(m)));
  for (glm::vec3& p : mesh.positions) p = glm::vec3(m * glm::vec4(p, 1.0f));
  for (glm::vec3& n : mesh.normals) n = glm::normalize(nm * n);
  // A mirroring transform flips winding; keep triangles counter-clockwise from outside.
  if (glm::determinant(glm::mat3(m)) < 0.0f)
    for (size_t i = 0; i + 2 < mesh.indices.size(); i += 3) std::swap(mesh.indices[i + 1], mesh.indices[i + 2]);
}

// Appends the quad a, b, c, d (counter-clockwise seen from where n points).
void addQuad(Mesh& mesh, glm::vec3 a, glm::vec3 b, glm::vec3 c, glm::vec3 d, glm::vec3 n) {
  auto base = static_cast<uint32_t>(mesh.positions.size());
  mesh.positions.insert(mesh.positions.end(), {a, b, c, d});
  mesh.normals.insert(mesh.normals.end(), {n, n, n, n});
  mesh.uvs.insert(mesh.uvs.end(), {{0, 1}, {1, 1}, {1, 0}, {0, 0}});
  mesh.indices.insert(mesh.indices.end(), {base, base + 1, base + 2, base, base + 2, base + 3});
}

}  // namespace

Mesh makePlane(float w, float d, const glm::mat4& m, int material) {
  Mesh mesh;
  mesh.name = "plane";
  mesh.material = material;
  float x = 0.5f * w, z = 0.5f * d;
  addQuad(mesh, {-x, 0, z}, {x, 0, z}, {x, 0, -z}, {-x, 0, -z}, {0, 1, 0});
  transform(mesh, m);
  return mesh;
}

Mesh makeBox(const glm::vec3& size, const glm::mat4& m, int material) {
  Mesh mesh;
  mesh.name = "box";
  mesh.material = material;
  glm::vec3 h = 0.5f * size;
  glm::vec3 c[8];
  for (int i = 0; i < 8; ++i) c[i] = {(i & 1) ? h.x : -h.x, (i & 2) ? h.y : -h.y, (i & 4) ? h.z : -h.z};
  addQuad(mesh, c[1], c[3], c[7], c[5], {1, 0, 0});   // +x
  addQuad(mesh, c[4], c[6], c[2], c[0], {-1, 0, 0});  // -x
  addQuad(mesh, c[6], c[7], c[3], c[2], {0, 1, 0});   // +y
  addQuad(mesh, c[0], c[1], c[5], c[4], {0, -1, 0});  // -y
  addQuad(mesh, c[4], c[5], c[7], c[6], {0, 0, 1});   // +z
  addQuad(mesh, c[2], c[3], c[1], c[0], {0, 0, -1});  // -z
  transform(mesh, m);
  return mesh;
}

}  // namespace penumbra::scene
