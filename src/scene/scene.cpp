// Scene queries: triangle count, bounds, framing camera and depth range.
#include "scene/scene.h"

namespace penumbra::scene {

size_t Scene::triangleCount() const {
  size_t n = 0;
  for (const Mesh& m : meshes) n += m.triangleCount();
  return n;
}

Bounds3 Scene::bounds() const {
  Bounds3 b;
  for (const Mesh& m : meshes)
    for (const glm::vec3& p : m.positions) b.extend(p);
  return b;
}

Camera Scene::framingCamera() const {
  Bounds3 b = bounds();
  Camera cam;
  float radius = std::max(0.5f * b.diagonal(), 1e-6f);
  cam.target = b.empty() ? glm::vec3(0.0f) : b.centre();
  cam.fovY = radians(45.0f);
  float dist = radius / std::sin(0.5f * cam.fovY) * 1.1f;
  cam.position = cam.target + dist * glm::normalize(glm::vec3(0.6f, 0.55f, 0.9f));
  cam.up = glm::vec3(0.0f, 1.0f, 0.0f);
  return cam;
}

glm::vec2 Scene::nearFar(const glm::vec3& eye) const {
  Bounds3 b = bounds();
  float radius = std::max(0.5f * b.diagonal(), 1e-6f);
  float dist = glm::length(eye - b.centre());
  float farPlane = dist + radius * 1.01f;
  // Keep far/near <= ~1e4 for depth precision; the near plane hugs the bounds when outside.
  float nearPlane = std::max(dist - radius * 1.01f, farPlane * 1e-4f);
  return {nearPlane, farPlane};
}

}  // namespace penumbra::scene
