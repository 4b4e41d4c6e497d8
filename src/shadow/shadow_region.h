// The region a light's views must cover: the geometry that can cast shadows, and where
// those shadows can fall. Fitting views to it, rather than to the whole scene, spends the
// views' texels where shadows are (a ground plane reaching far past the casters costs none).
#pragma once
#include <vector>

#include "core/math.h"
#include "scene/scene.h"

namespace penumbra::shadow {

// The region holds every caster's footprint: its bounds, extended along the light's rays from
// any point of the light past each of its corners to the far side of the scene's bounds. A
// planar mesh (all vertices within 1e-5 of its own size, plus float rounding, of one plane)
// with the whole light on one side of its plane (within the same) shadows only what lies past
// that plane (by more than float rounding): its part of the region is the parts of other meshes reaching past the plane,
// within its footprint, and where the rays from the light to them cross it. With nothing past
// (a floor) it is a receiver only; a box sunk into a floor adds its sunk half, not the floor.
// Points outside the region are never shadowed by the light. A mesh wholly behind an area
// light's plane casts nothing (the light emits on one side). If nothing casts, the scene's
// bounds.
Bounds3 shadowRegion(const scene::Scene& scene, const scene::Light& light);

// The bounds of box b's shadow volume within the scene's bounds `all` (b inside them): every
// point on a ray from a point of the box `light` through a point of b, past b. Exact for those
// boxes (a caster's bounds and the light's: Light::bounds); the ends that move outwards reach
// `all`'s when the light's box meets b's on every axis (a shade around a lamp).
Bounds3 footprint(const Bounds3& b, const Bounds3& light, const Bounds3& all);

// A light's region and its parts: each mesh's bounds within the region (what a hemicube face
// fits its views to: the geometry in its cone, not the box around the room).
struct LightRegion {
  Bounds3 bounds;
  std::vector<Bounds3> parts;
  bool casters = true;  // false: every mesh is receiver-only, so nothing shadows this light
  // Planar meshes that cast because the light reaches through their plane (a panel partly
  // below the floor: the floor hides that part); the plan names them.
  std::vector<size_t> crossedPlanes;
};
// More than kMaxRegionParts meshes are merged into that many boxes, neighbours along the
// region's longest axis.
inline constexpr size_t kMaxRegionParts = 256;
LightRegion lightRegion(const scene::Scene& scene, const scene::Light& light);

}  // namespace penumbra::shadow
