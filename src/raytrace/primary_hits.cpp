// Camera rays through pixel centres into Receivers.
#include "raytrace/primary_hits.h"

#include "core/error.h"
#include "core/parallel.h"

namespace penumbra::raytrace {

Receivers primaryHits(const EmbreeScene& scene, const scene::Camera& camera, int width, int height) {
  if (width <= 0 || height <= 0) throw InputError("primaryHits: image size must be positive");
  Receivers r;
  r.width = width;
  r.height = height;
  r.position.assign(r.pixelCount(), glm::vec3(0.0f));
  r.normal.assign(r.pixelCount(), glm::vec3(0.0f, 1.0f, 0.0f));
  r.covered.assign(r.pixelCount(), 0);
  // Camera basis as glm::lookAt builds it: the view looks down -z.
  glm::vec3 forward = glm::normalize(camera.target - camera.position);
  glm::vec3 right = glm::normalize(glm::cross(forward, camera.up));
  glm::vec3 up = glm::cross(right, forward);
  float tanY = std::tan(0.5f * camera.fovY);
  float tanX = tanY * static_cast<float>(width) / static_cast<float>(height);
  parallelFor(0, height, [&](int j) {
    float ndcY = 1.0f - 2.0f * (j + 0.5f) / height;
    for (int i = 0; i < width; ++i) {
      float ndcX = 2.0f * (i + 0.5f) / width - 1.0f;
      glm::vec3 dir = glm::normalize(forward + ndcX * tanX * right + ndcY * tanY * up);
      EmbreeScene::Hit hit;
      if (!scene.intersect(camera.position, dir, 0.0f, kInfinity, hit)) continue;
      size_t k = r.index(i, j);
      r.position[k] = camera.position + hit.t * dir;
      glm::vec3 n = scene.shadingNormal(hit);
      r.normal[k] = glm::dot(n, dir) > 0.0f ? -n : n;
      r.covered[k] = 1;
    }
  });
  return r;
}

}  // namespace penumbra::raytrace
