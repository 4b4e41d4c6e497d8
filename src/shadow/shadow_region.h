// The region a light's views must cover: the geometry that can cast shadows, and where
// those shadows can fall. Fitting views to it, rather than to the whole scene, spends the
// views' texels where shadows are (a ground plane reaching far past the casters costs none).
#pragma once
#include <vector>

#include "core/math.h"
#include "scene/scene.h"

namespace penumbra::shadow {

// A mesh casts no shadow when it is planar (all vertices within 1e-5 of its own size, plus
// float rounding, of one plane) and every other mesh and the light lie on one side of that
// plane (within the same): such a
// receiver-only mesh (a floor) cannot block light to anything. The region is the bounds of
// every caster, extended along the light's rays from any point of the light past each caster
// to the far side of the scene's bounds. Points outside it are never shadowed by the light.
// A mesh wholly behind an area light's plane casts nothing (the light emits on one side).
// If nothing casts, the scene's bounds.
Bounds3 shadowRegion(const scene::Scene& scene, const scene::Light& light);

// A light's region and its parts: each mesh's bounds within the region (what a hemicube face
// fits its views to: the geometry in its cone, not the box around the room).
struct LightRegion {
  Bounds3 bounds;
  std::vector<Bounds3> parts;
  bool casters = true;  // false: every mesh is receiver-only, so nothing shadows this light
};
// More than kMaxRegionParts meshes are merged into that many boxes, neighbours along the
// region's longest axis.
inline constexpr size_t kMaxRegionParts = 256;
LightRegion lightRegion(const scene::Scene& scene, const scene::Light& light);

}  // namespace penumbra::shadow
