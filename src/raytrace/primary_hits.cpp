// Camera rays through pixel centres into Receivers, and G-buffer refinement.
#include "raytrace/primary_hits.h"

#include "core/error.h"
#include "core/parallel.h"

namespace penumbra::raytrace {

CameraRay cameraRay(const scene::Camera& camera, int width, int height, int i, int j) {
  // Camera basis as glm::lookAt builds it: the view looks down -z.
  const glm::dvec3 eye(camera.position);
  const glm::dvec3 forward = glm::normalize(glm::dvec3(camera.target) - eye);
  const glm::dvec3 right = glm::normalize(glm::cross(forward, glm::dvec3(camera.up)));
  const glm::dvec3 up = glm::cross(right, forward);
  const double tanY = std::tan(0.5 * static_cast<double>(camera.fovY));
  const double tanX = tanY * width / height;
  const double ndcX = 2.0 * (i + 0.5) / width - 1.0;
  const double ndcY = 1.0 - 2.0 * (j + 0.5) / height;
  return {eye, glm::normalize(forward + ndcX * tanX * right + ndcY * tanY * up)};
}

Receivers primaryHits(const EmbreeScene& scene, const scene::Camera& camera, int width, int height) {
  if (width <= 0 || height <= 0) throw InputError("primaryHits: image size must be positive");
  Receivers r;
  r.width = width;
  r.height = height;
  r.position.assign(r.pixelCount(), glm::vec3(0.0f));
  r.normal.assign(r.pixelCount(), glm::vec3(0.0f, 1.0f, 0.0f));
  r.covered.assign(r.pixelCount(), 0);
  r.error.assign(r.pixelCount(), glm::vec3(0.0f));
  parallelFor(0, height, [&](int j) {
    for (int i = 0; i < width; ++i) {
      const CameraRay ray = cameraRay(camera, width, height, i, j);
      const glm::vec3 dir(ray.dir);
      EmbreeScene::Hit hit;
      if (!scene.intersectSeen(glm::vec3(ray.origin), dir, 0.0f, kInfinity, hit)) continue;
      size_t k = r.index(i, j);
      SurfacePoint sp = scene.surfacePoint(hit, ray.origin, ray.dir);
      r.position[k] = sp.p;
      r.error[k] = sp.error;
      glm::vec3 n = scene.shadingNormal(hit);
      r.normal[k] = glm::dot(n, dir) > 0.0f ? -n : n;
      r.covered[k] = 1;
    }
  });
  return r;
}

void refineReceivers(const EmbreeScene& scene, const scene::Camera& camera, Receivers& r, float tolerance) {
  r.validate();
  r.error.resize(r.pixelCount());
  parallelFor(0, r.height, [&](int j) {
    for (int i = 0; i < r.width; ++i) {
      size_t k = r.index(i, j);
      if (!r.covered[k]) continue;
      r.error[k] = conservativeError(r.position[k]);
      const CameraRay ray = cameraRay(camera, r.width, r.height, i, j);
      EmbreeScene::Hit hit;
      if (!scene.intersectSeen(glm::vec3(ray.origin), glm::vec3(ray.dir), 0.0f, kInfinity, hit)) continue;
      SurfacePoint sp = scene.surfacePoint(hit, ray.origin, ray.dir);
      const double dist = glm::length(glm::dvec3(r.position[k]) - ray.origin);
      if (glm::length(glm::dvec3(sp.p) - glm::dvec3(r.position[k])) > tolerance * dist) continue;
      r.position[k] = sp.p;
      r.error[k] = sp.error;
      // The triangle's own normal, seen side: exact, where the G-buffer's comes from
      // screen-space derivatives.
      const glm::vec3 n = hit.geometricNormal;
      r.normal[k] = glm::dot(glm::dvec3(n), ray.dir) > 0.0 ? -n : n;
    }
  });
}

}  // namespace penumbra::raytrace
