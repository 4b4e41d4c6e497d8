// primaryHits: Receivers from Embree camera rays, the GL-free stand-in for the G-buffer.
#pragma once
#include "raytrace/embree_scene.h"
#include "raytrace/receivers.h"

namespace penumbra::raytrace {

// One ray through each pixel centre of a width x height image (the Camera convention: NDC
// x = 2(i + 0.5)/W - 1, y = 1 - 2(j + 0.5)/H, row 0 at the top, vertical fovY, aspect W/H).
// Position: the nearest hit. Normal: the interpolated vertex normal (geometric without vertex
// normals), flipped to face the camera, as a two-sided G-buffer stores it. Parallel over rows.
Receivers primaryHits(const EmbreeScene& scene, const scene::Camera& camera, int width, int height);

}  // namespace penumbra::raytrace
