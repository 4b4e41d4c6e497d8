// DepthImage: a depth map from a point of the light's plane, as per-texel surface planes, with a
// min/max pyramid; and building the set of them for a light and its receivers (CPU, Embree).
#pragma once
#include <cstdint>
#include <vector>

#include "raytrace/embree_scene.h"
#include "raytrace/progress.h"
#include "raytrace/receivers.h"
#include "shadow/light_view.h"

namespace penumbra::raytrace {

struct DepthImageSettings {
  int count = 4;             // M images
  int resolution = 1024;     // R x R texels each
  int cells = 16;            // light cells per side: the viewpoints sit at corner-cell centres
  float nearFraction = 0.02f;  // near plane = this * the farthest receiver's depth (see below)
  // Two neighbouring texels belong to one continuous surface when their planes, evaluated at
  // the shared edge's midpoint, agree to this fraction of inverse depth (0.5%: the planes of
  // one flat or gently curved surface agree to ~1e-6; a leaf 5 cm over a floor 3 m away
  // differs by 1.7%). Only sure crossings use it (see ImageTracer).
  float continuityTolerance = 5e-3f;
  uint32_t seed = 1;         // places viewpoints beyond the first four
  float offsetScale = 1.0f;  // the shadow rays' origin offset scale (shadowRayOrigin)
  // One image per viewpoint along the light's direction even where the light's shadow region
  // calls for a hemicube's faces (see buildDepthImages): the comparison `--single-view` makes.
  bool singleView = false;
};

// Perspective view from `viewpoint` (in the light's plane, see depthViewpoints) along the
// light's direction. View space:
// x along light.right(), y along light.upOrtho(), z along light.direction (metres); a point's
// tangent coordinates are (x / z, y / z), and the image covers the tangent rectangle
// [tanLo, tanHi] with R x R texels; texel (i, j) spans image coordinates [i, i + 1) x [j, j + 1)
// with X = R (x/z - tanLo.x) / (tanHi.x - tanLo.x), likewise Y (j grows along y; no flip).
//
// Each texel stores what the view ray through its centre hit as a plane: inverse linear depth
// w = 1 / z (1/metres; z = distance along the view axis, not along the ray) at the centre and
// its gradient per texel step, from the hit's geometric normal. 1/z is affine in image space
// on a plane, so the plane is exact across the texel for planar geometry at any slope, which
// removes the usual shadow-map acne at grazing angles. Background texels store w = 0
// (infinitely far; nothing beyond the farthest receiver is kept either, it can hide no ray).
class DepthImage {
 public:
  struct Texel {
    float w = 0.0f;   // 1/z at the texel centre; 0 = background
    float gx = 0.0f;  // dw per unit of X (one texel)
    float gy = 0.0f;  // dw per unit of Y
    uint32_t flags = 0;
  };
  static constexpr uint32_t kSurface = 1;   // something was hit
  static constexpr uint32_t kInterior = 2;  // continuous with all four neighbours
  struct Range {
    float minW = 0.0f;  // the farthest surface in the node (1/z)
    float maxW = 0.0f;  // the nearest
  };
  // A node whose texels all lie on one plane (a floor, a box face, background): w = w0 +
  // gx (X - Xc) + gy (Y - Yc) about the node's centre (Xc, Yc), and no texel's plane deviates
  // from it by more than `deviation` (1/metres) anywhere in the node. deviation < 0: not planar.
  struct NodePlane {
    float w = 0.0f, gx = 0.0f, gy = 0.0f;
    float deviation = -1.0f;
  };

  glm::vec3 viewpoint{0.0f}, forward{0.0f, -1.0f, 0.0f}, right{1.0f, 0.0f, 0.0f}, up{0.0f, 0.0f, -1.0f};
  // The viewpoint's index: the images of one viewpoint (its hemicube faces, or its one image)
  // split the directions from it between them, so that together they see every segment once.
  int group = 0;
  shadow::FaceKind face = shadow::FaceKind::kSingle;
  glm::vec2 tanLo{-1.0f}, tanHi{1.0f};
  float zNear = 0.0f;  // metres: the image (and the ray test) covers z >= zNear only
  float zFar = 0.0f;   // metres: the farthest receiver (plus a margin)
  int resolution = 0;
  bool empty = true;   // nothing to see: every ray is unblocked in this image

  glm::vec3 toView(const glm::vec3& world) const {
    glm::vec3 d = world - viewpoint;
    return {glm::dot(d, right), glm::dot(d, up), glm::dot(d, forward)};
  }
  const Texel& texel(int i, int j) const { return texels_[static_cast<size_t>(j) * resolution + i]; }
  Texel& texel(int i, int j) { return texels_[static_cast<size_t>(j) * resolution + i]; }
  // Linear depth at a texel centre (metres), infinity for background.
  float depth(int i, int j) const { float w = texel(i, j).w; return w > 0.0f ? 1.0f / w : kInfinity; }

  // Pyramid: level 0 is the texels (a texel's range covers its plane over its square), level
  // L node (i, j) covers texels [i 2^L, (i + 1) 2^L) in both axes; the top level is 1 x 1.
  // Besides the min/max range each node may carry a plane (NodePlane) so that rays over large
  // flat regions are settled without descending to the texels.
  struct Node {
    Range range;
    NodePlane plane;
  };
  int levelCount() const { return static_cast<int>(levelSize_.size()); }
  int levelSize(int level) const { return levelSize_[level]; }
  // Level >= 1 only (level 0: texelRange / texelPlane).
  const Node& node(int level, int i, int j) const {
    return nodes_[levelOffset_[level] + static_cast<size_t>(j) * levelSize_[level] + i];
  }
  static Range texelRange(const Texel& t) {
    // The plane over the texel's square: centre value +- half a step in each axis.
    float half = 0.5f * (std::abs(t.gx) + std::abs(t.gy));
    return {t.w - half, t.w + half};
  }
  static NodePlane texelPlane(const Texel& t) { return {t.w, t.gx, t.gy, 0.0f}; }

  // Fills the texels from Embree (parallel over rows) and builds the flags and pyramid.
  void render(const EmbreeScene& scene, float continuityTolerance, const ProgressSpan& progress);

 private:
  void buildFlags(float continuityTolerance);
  void buildPyramid();
  std::vector<Texel> texels_;
  std::vector<int> levelSize_;
  std::vector<size_t> levelOffset_;  // into nodes_, per level (entry 0 unused)
  std::vector<Node> nodes_;          // levels 1 .. top, one contiguous array
};

// Viewpoints as parameters over the light's bounding square (the rect itself; for a disk the
// square around it, so their hull holds the whole disk): M = 1 is the centre; otherwise the
// centres of the four corner cells first (opposite corners for M = 2), so that every ray's
// light point lies within the viewpoints' hull (up to half a cell), then M - 4 stratified
// points (cell centres of a correlated multi-jittered set) inside them. M >= 4 is what the
// tracer's combination needs: with one or two images, stretches near a penumbra receiver are
// often hidden from all of them and count as blocked (M = 1 is the centre's hard shadow).
std::vector<glm::vec2> depthViewpoints(int count, int cells, uint32_t seed);

// Builds the images for shadow rays from these receivers to this light: M viewpoints, each
// with one image or, where the light's shadow region reaches further than kSingleFaceTan off
// its axis (shadow::needsHemicube, the render plan's rule: a room), one per hemicube face.
//
// One image per viewpoint: every shadow segment lies in H = hull(receivers' ray origins,
// light). Each image covers the projection of the scene's triangles clipped to H's bounding
// box and to z >= zNear, plus the receivers, intersected with the projection of H itself:
// outside it, a ray meets no geometry, so the tracer counts such stretches as unblocked.
// zNear = nearFraction * the farthest receiver's depth: closer to the light, segments fan out
// without bound in the image; occluders nearer to the light than zNear are ignored
// (documented limitation).
//
// Hemicube faces (shadow::hemicubeFaces): face f of a viewpoint owns the directions from it in
// f's cone (the front face's tangent square [-1, 1]^2, a side face's [-1, 1] x [0, 1]), so the
// faces of one viewpoint see every point in front of the light exactly once (up to two texels
// of overlap at their seams) at a bounded angle: no texel stretches over a wall seen edge-on.
// Each covers what of H's box holds geometry or receivers in its cone beyond zNear along its
// own axis; a face with nothing there is empty (a segment passing through it meets nothing).
// The viewpoint's texel budget, settings.resolution^2, is shared among its faces so that their
// texels have one footprint on the receivers: face f gets R_f proportional to its window's
// tangent extent times its receivers' median depth along its axis (the median of all of them
// for a face holding none: its occluders shadow the others'), sum R_f^2 = R^2, R_f >= 16.
std::vector<DepthImage> buildDepthImages(const EmbreeScene& embree, const scene::Scene& scene,
                                         const scene::Light& light, const Receivers& receivers,
                                         const DepthImageSettings& settings, const ProgressSpan& progress);

}  // namespace penumbra::raytrace
