// shadowRegion: casters and their shadow footprints.
#include "shadow/shadow_region.h"

#include <vector>

namespace penumbra::shadow {

namespace {

// Fits a plane to the mesh (its first non-degenerate triangle) and checks every vertex.
bool planeOf(const scene::Mesh& m, float tol, glm::vec3& n, float& d) {
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    glm::vec3 cr = glm::cross(b - a, c - a);
    float len = glm::length(cr);
    if (!(len > 0.0f)) continue;
    n = cr / len;
    d = glm::dot(n, a);
    for (const glm::vec3& p : m.positions)
      if (std::abs(glm::dot(n, p) - d) > tol) return false;
    return true;
  }
  return false;
}

Bounds3 meshBounds(const scene::Mesh& m) {
  Bounds3 b;
  for (const glm::vec3& p : m.positions) b.extend(p);
  return b;
}

// Signed distances of the box's corners to the plane: all >= -tol, or all <= tol.
int sideOf(const Bounds3& b, const glm::vec3& n, float d, float tol) {
  bool pos = false, neg = false;
  for (int i = 0; i < 8; ++i) {
    glm::vec3 c((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
    float s = glm::dot(n, c) - d;
    pos |= s > tol;
    neg |= s < -tol;
  }
  return pos && neg ? 0 : pos ? 1 : neg ? -1 : 2;  // 2: in the plane
}

}  // namespace

Bounds3 shadowRegion(const scene::Scene& scene, const scene::Light& light) {
  const Bounds3 all = scene.bounds();
  const float tol = 1e-5f * std::max(all.diagonal(), 1e-30f);
  std::vector<Bounds3> bounds;
  for (const scene::Mesh& m : scene.meshes) bounds.push_back(meshBounds(m));

  // Light points: the centre and its outline (a point light: itself).
  std::vector<glm::vec3> lightPts = light.outline(16);
  lightPts.push_back(light.position);

  Bounds3 region;
  bool anyCaster = false;
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    if (bounds[i].empty()) continue;
    glm::vec3 n;
    float d;
    if (planeOf(scene.meshes[i], tol, n, d)) {
      float sl = glm::dot(n, light.position) - d;
      int lightSide = sl > tol ? 1 : sl < -tol ? -1 : 0;
      bool receiverOnly = lightSide != 0;
      for (size_t j = 0; j < scene.meshes.size() && receiverOnly; ++j) {
        if (j == i || bounds[j].empty()) continue;
        int s = sideOf(bounds[j], n, d, tol);
        receiverOnly = s == lightSide || s == 2;
      }
      if (receiverOnly) continue;
    }
    anyCaster = true;
    region.extend(bounds[i]);
    // Shadow footprint: rays from each light point through each corner, to the far side of
    // the scene's bounds (the ray's exit from them).
    for (int c = 0; c < 8; ++c) {
      const Bounds3& b = bounds[i];
      glm::vec3 corner((c & 1) ? b.hi.x : b.lo.x, (c & 2) ? b.hi.y : b.lo.y, (c & 4) ? b.hi.z : b.lo.z);
      for (const glm::vec3& l : lightPts) {
        glm::vec3 dir = corner - l;
        if (glm::length(dir) <= 0.0f) continue;
        float tExit = kInfinity;  // slab exit of corner + t * dir from `all`
        for (int a = 0; a < 3; ++a) {
          if (dir[a] > 0.0f) tExit = std::min(tExit, (all.hi[a] - corner[a]) / dir[a]);
          if (dir[a] < 0.0f) tExit = std::min(tExit, (all.lo[a] - corner[a]) / dir[a]);
        }
        if (std::isfinite(tExit) && tExit > 0.0f) region.extend(corner + tExit * dir);
      }
    }
  }
  if (!anyCaster) return all;
  // Never beyond the scene itself.
  region.lo = glm::max(region.lo, all.lo);
  region.hi = glm::min(region.hi, all.hi);
  return region;
}

}  // namespace penumbra::shadow
