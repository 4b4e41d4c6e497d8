// ImageTracer: shadow rays traced through depth images instead of the scene's geometry.
#pragma once
#include <vector>

#include "raytrace/depth_image.h"
#include "raytrace/shadow_tracer.h"

namespace penumbra::raytrace {

struct ImageTracerSettings {
  // A ray point is behind a texel's surface when its depth exceeds the surface's by this
  // fraction (compared as (1 + bias) / z_ray < 1 / z_surface). The planes are exact for planar
  // geometry, so this only absorbs float error and the curvature within a texel.
  float relativeBias = 2e-4f;
};

// Tests a segment against the depth images (see occluded()). Holds the images (consecutive
// images of one `group` are one viewpoint's faces, at most 64 viewpoints); thread-safe.
// Valid for segments from the receivers the images were built for to the light (inside the
// hull their frusta cover); anything outside that hull counts as empty space.
class ImageTracer final : public ShadowTracer {
 public:
  ImageTracer(std::vector<DepthImage> images, ImageTracerSettings settings = {});

  // The segment from origin to just short of lightPoint, parameter t in [0, 1], in each image:
  //  1. Clip it to the image's frustum (z >= zNear, the tangent rectangle); what lies outside
  //     meets no geometry (see buildDepthImages) and is unblocked.
  //  2. March its projection top-down through the min/max pyramid, from the coarsest level at
  //     which its bounding box spans 2 x 2 nodes: skip nodes the ray passes wholly in front
  //     of (its 1/z above the node's max), mark wholly hidden those it passes wholly behind,
  //     settle planar nodes against their plane (descending only into the band around the
  //     crossing), and at texels compare with the texel's plane (1/z is affine along the
  //     projected ray and on the plane, so the crossing point is exact).
  //  3. A stretch behind a texel's surface is only *hidden*: this image cannot say whether the
  //     ray passes through that surface or behind a silhouette. It is *blocked* for sure where
  //     the ray crosses the surface inside an interior texel (continuous with its four
  //     neighbours, so the surface really spans the crossing point, no silhouette near).
  // Combining: viewpoints are taken nearest to lightPoint first (a viewpoint's hemicube faces
  // together act as one image: each marches the part of a stretch in its window); each
  // viewpoint marches only the stretches all earlier ones found hidden. Result: blocked at the first sure crossing,
  // unblocked as soon as every stretch has been seen in front of the surfaces by some image,
  // blocked if a stretch stays hidden from every image (it lies inside or behind geometry from
  // every viewpoint: a genuine blocker, unless a gap between occluders hides from them all,
  // which is where the tracer's few false blocks come from; its leaks come from sub-texel
  // geometry: edges and thin parts between the texel centres the images sampled).
  bool occluded(const glm::vec3& origin, const glm::vec3& lightPoint) const override;

  const std::vector<DepthImage>& images() const { return images_; }

 private:
  std::vector<DepthImage> images_;
  std::vector<int> groups_;  // viewpoint g's images are [groups_[g], groups_[g + 1])
  ImageTracerSettings settings_;
};

}  // namespace penumbra::raytrace
