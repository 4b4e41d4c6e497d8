// ShadowTracer: the shadow-ray query the samplers use, with an Embree implementation.
#pragma once
#include <span>

#include "raytrace/embree_scene.h"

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
};

// Exact (to float) visibility through Embree; full recomputes use 8-wide packets.
class EmbreeTracer final : public ShadowTracer {
 public:
  explicit EmbreeTracer(const EmbreeScene& scene) : scene_(scene) {}
  bool occluded(const glm::vec3& origin, const glm::vec3& lightPoint) const override {
    return scene_.occluded(origin, lightPoint);
  }
  void occludedMany(const glm::vec3& origin, std::span<const glm::vec3> lightPoints,
                    std::span<uint8_t> out) const override {
    scene_.occluded(origin, lightPoints, out);
  }

 private:
  const EmbreeScene& scene_;
};

// Shadow-ray origin for a receiver at p with unit normal n (facing the viewer: the side of
// the surface that is seen): p moved by eps (metres, use EmbreeScene::epsilon()) along n, so
// rays to light points below the seen side's tangent plane go into the surface and are
// blocked by it, as they are for an opaque surface; a surface seen from its unlit side is
// dark. lightCentre is unused and kept for the callers' convenience.
inline glm::vec3 shadowRayOrigin(const glm::vec3& p, const glm::vec3& n, const glm::vec3& /*lightCentre*/, float eps) {
  return p + eps * n;
}

}  // namespace penumbra::raytrace
