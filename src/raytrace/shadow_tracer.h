// ShadowTracer: the shadow-ray query the samplers use, with an Embree implementation.
#pragma once
#include <span>

#include "raytrace/embree_scene.h"
#include "raytrace/occluder_bvh.h"
#include "raytrace/receivers.h"

namespace penumbra::raytrace {

// Answers "is the segment from origin to lightPoint blocked?". origin is already offset off
// its receiver (shadowRayOrigin()); implementations end the segment just short of lightPoint
// (EmbreeScene::kSegmentEnd). Const and thread-safe.
class ShadowTracer {
 public:
  virtual ~ShadowTracer() = default;
  virtual bool occluded(const glm::vec3& origin, const glm::vec3& lightPoint) const = 0;
  // Every light point from one origin: out[i] = 1 where occluded. Default: one by one.
  virtual void occludedMany(const glm::vec3& origin, std::span<const glm::vec3> lightPoints,
                            std::span<uint8_t> out) const;
  // Can anything block a segment inside the shaft? false only when nothing can: every segment
  // there is then unoccluded without a ray. Default: true (no culling).
  virtual bool mayBlock(const Shaft&) const { return true; }
};

// Exact (to float) visibility through Embree; batches (occludedMany) go as 8-wide packets.
// With `occluders` (the same triangles), mayBlock asks them; without, it answers true.
class EmbreeTracer final : public ShadowTracer {
 public:
  explicit EmbreeTracer(const EmbreeScene& scene, const OccluderBvh* occluders = nullptr)
      : scene_(scene), occluders_(occluders) {}
  bool occluded(const glm::vec3& origin, const glm::vec3& lightPoint) const override {
    return scene_.occluded(origin, lightPoint);
  }
  void occludedMany(const glm::vec3& origin, std::span<const glm::vec3> lightPoints,
                    std::span<uint8_t> out) const override {
    scene_.occluded(origin, lightPoints, out);
  }
  bool mayBlock(const Shaft& shaft) const override { return !occluders_ || !occluders_->empty(shaft); }

 private:
  const EmbreeScene& scene_;
  const OccluderBvh* occluders_;
};

// Shadow-ray origin for receiver k: its position offset along its normal (the seen side) by
// its own error bound (offsetRayOrigin, core/ray_offset.h), times `offsetScale` (1 = the bound;
// tests sweep it). Only the receiver's own rounding sets the offset, never the scene's size.
// Rays to light points on or below the seen side's tangent plane are not traced: the opaque
// receiver blocks them (see belowSurface), so a surface seen from its unlit side is dark.
inline glm::vec3 shadowRayOrigin(const Receivers& r, size_t k, float offsetScale = 1.0f) {
  return offsetRayOrigin(r.position[k], r.errorAt(k), r.normal[k], offsetScale);
}

// True when lightPoint is on or below the plane through p with unit normal n.
inline bool belowSurface(const glm::vec3& p, const glm::vec3& n, const glm::vec3& lightPoint) {
  return !(glm::dot(lightPoint - p, n) > 0.0f);
}

}  // namespace penumbra::raytrace
