// An independent reference tracer for the tests: double precision throughout, its own BVH,
// no Embree, no float offsets.
#pragma once
#include <vector>

#include "core/image.h"
#include "raytrace/receivers.h"
#include "scene/scene.h"

namespace penumbra::raytrace::testing {

class DoubleTracer {
 public:
  explicit DoubleTracer(const scene::Scene& scene);

  // Nearest triangle hit by origin + t dir with t in (tmin, tmax): its index (t in *t), or -1.
  int intersect(const glm::dvec3& origin, const glm::dvec3& dir, double tmin, double tmax, double* t) const;
  // Does any triangle but `skip` cross origin + t dir for t in (tmin, tmax)?
  bool occluded(const glm::dvec3& origin, const glm::dvec3& dir, double tmin, double tmax, int skip = -1) const;
  // Unit geometric normal of triangle i (right-hand winding).
  glm::dvec3 normal(int i) const { return tris_[i].n; }
  size_t triangleCount() const { return tris_.size(); }

 private:
  struct Tri {
    glm::dvec3 v0, e1, e2, n;
  };
  struct Node {
    glm::dvec3 lo, hi;
    int first = 0, count = 0;  // leaf: triangles [first, first + count) of order_
    int left = -1, right = -1;
  };
  int build(int first, int count);
  template <bool AnyHit>
  int traverse(const glm::dvec3& o, const glm::dvec3& d, double tmin, double tmax, int skip, double* t) const;
  std::vector<Tri> tris_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

// ATT at each covered receiver of `r` for these light points (LightCells::points, so that a
// method using the same points differs only by precision), by the same ratio estimator
// (LightCells::Summary::attenuation): the visible share of the points above the receiver's
// plane times the exact fraction of the light's area above it (one point: 1). A light point
// is visible when the segment from the receiver, moved off its surface along its normal by 4
// ulps of its largest coordinate (a float point's own rounding: no use of penumbra's error
// bounds), to the light point (ending at EmbreeScene::kSegmentEnd, as the tracers do) is clear
// in double. Points on or behind the light's plane get 0. Channels Y, A (A = covered).
Image referenceAttenuation(const DoubleTracer& tracer, const scene::Light& light, const Receivers& r,
                           const std::vector<glm::vec3>& lightPoints);

}  // namespace penumbra::raytrace::testing
