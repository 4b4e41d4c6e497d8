// Camera rays through pixel centres: Receivers from Embree (the GL-free stand-in for the
// G-buffer), and G-buffer receivers re-intersected to full precision.
#pragma once
#include "raytrace/embree_scene.h"
#include "raytrace/receivers.h"

namespace penumbra::raytrace {

// The ray through pixel (i, j)'s centre of a width x height image, in double (the Camera
// convention: NDC x = 2(i + 0.5)/W - 1, y = 1 - 2(j + 0.5)/H, row 0 at the top, vertical fovY,
// aspect W/H). dir is unit length.
struct CameraRay {
  glm::dvec3 origin, dir;
};
CameraRay cameraRay(const scene::Camera& camera, int width, int height, int i, int j);

// One ray through each pixel centre. Position: the nearest hit, re-intersected in double on
// its triangle (EmbreeScene::surfacePoint), with its error bound. Normal: the interpolated
// vertex normal (geometric without vertex normals), flipped to face the camera, as a two-sided
// G-buffer stores it. Parallel over rows.
Receivers primaryHits(const EmbreeScene& scene, const scene::Camera& camera, int width, int height);

// G-buffer receivers made exact: each covered pixel's camera ray is traced with Embree; where
// its hit lies within `tolerance` (a fraction of the distance to the camera) of the G-buffer's
// position, that is the surface the GPU rasterized, and the position becomes the re-intersected
// point with its error bound; elsewhere (silhouettes, where the two disagree on which surface
// the pixel centre sees) the G-buffer's position keeps conservativeError(). Refined pixels take
// the triangle's geometric normal (facing the camera); coverage stays the G-buffer's. The camera and size must be the ones the G-buffer was drawn with.
void refineReceivers(const EmbreeScene& scene, const scene::Camera& camera, Receivers& receivers,
                     float tolerance = 1e-3f);

}  // namespace penumbra::raytrace
