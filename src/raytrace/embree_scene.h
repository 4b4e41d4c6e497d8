// EmbreeScene: the scene's triangles in an Embree BVH, for camera, depth-image and shadow rays.
#pragma once
#include <memory>
#include <span>
#include <vector>

#include "core/ray_offset.h"
#include "raytrace/occluder_bvh.h"
#include "scene/scene.h"

namespace penumbra::raytrace {

// RAII over an RTCDevice and a committed RTCScene with one triangle geometry per Mesh (meshes
// without triangles are skipped), built with RTC_SCENE_FLAG_ROBUST. Every query is const and
// thread-safe. Units: metres, world space. Triangles are two-sided for every query but
// intersectSeen().
class EmbreeScene {
 public:
  explicit EmbreeScene(const scene::Scene& scene);
  explicit EmbreeScene(const std::vector<scene::Mesh>& meshes);
  ~EmbreeScene();
  EmbreeScene(EmbreeScene&&) noexcept;
  EmbreeScene& operator=(EmbreeScene&&) noexcept;
  EmbreeScene(const EmbreeScene&) = delete;
  EmbreeScene& operator=(const EmbreeScene&) = delete;

  // Bounds of every vertex.
  const Bounds3& bounds() const;
  size_t triangleCount() const;

  struct Hit {
    float t = 0.0f;              // in units of |direction|
    glm::vec3 geometricNormal;   // unit, world space, the triangle's (winding: right-hand)
    glm::vec2 barycentric;       // Embree's (u, v): weights of vertices 1 and 2
    int mesh = -1;               // index into the meshes given to the constructor
    int triangle = -1;
  };
  // Nearest hit on origin + t * direction, t in (tnear, tfar); false if none.
  bool intersect(const glm::vec3& origin, const glm::vec3& direction, float tnear, float tfar, Hit& hit) const;
  // The nearest hit a camera sees: as intersect(), but passing through the back faces
  // (clockwise seen along the ray) of single-sided meshes (scene::Mesh::doubleSided false), as
  // the rasteriser culls them; false past kMaxBackFacesPassed of them in a row.
  bool intersectSeen(const glm::vec3& origin, const glm::vec3& direction, float tnear, float tfar, Hit& hit) const;
  static constexpr int kMaxBackFacesPassed = 256;
  // Interpolated vertex normal at a hit (the geometric normal when the mesh has none).
  glm::vec3 shadingNormal(const Hit& hit) const;
  // The vertices of a hit's triangle (mesh, triangle as in Hit).
  void triangle(int mesh, int triangle, glm::vec3& v0, glm::vec3& v1, glm::vec3& v2) const;
  // The hit point of the ray origin + t dir on the hit's triangle, re-intersected in double
  // (Embree's float t is off by ulps of the ray's length, far more than the point's own
  // rounding), with its error bound (core/ray_offset.h). Falls back to origin + hit.t dir with
  // a conservative bound when the ray is parallel to the triangle's plane.
  SurfacePoint surfacePoint(const Hit& hit, const glm::dvec3& origin, const glm::dvec3& dir) const;

  // Is anything hit on the segment from origin towards target? The segment ends just short of
  // the target (at (1 - 1e-4) of the distance) so geometry at the target itself, such as a
  // light's own quad, does not count. The caller offsets the origin (core/ray_offset.h).
  bool occluded(const glm::vec3& origin, const glm::vec3& target) const;
  // occluded(origin, targets[i]) for every i into out[i] (1 = occluded), traced as 8-wide
  // packets (a last 1 or 2 rays one by one). On every ray of the raytrace tests' scenes the
  // packets answer as occluded() does (coherence_sampler_test).
  void occluded(const glm::vec3& origin, std::span<const glm::vec3> targets, std::span<uint8_t> out) const;

  // The same triangles for region queries (shaft culling), built on the first call (thread-safe;
  // callers that time their set-up call it there).
  const OccluderBvh& occluders() const;

  // Fraction of the segment kept by occluded().
  static constexpr float kSegmentEnd = 1.0f - 1e-4f;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace penumbra::raytrace
