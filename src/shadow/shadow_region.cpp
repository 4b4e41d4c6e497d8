// shadowRegion: casters and their shadow footprints.
#include "shadow/shadow_region.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "core/polygon.h"
#include "shadow/light_view.h"

namespace penumbra::shadow {

namespace {

// A plane through a mesh: unit normal n, offset d = n . point, one of the mesh's vertices on
// it (a point near the geometry, for signed distances that keep their precision far from the
// origin), and the largest distance of a vertex from it (metres).
struct Plane {
  glm::vec3 n;
  float d;
  glm::vec3 point;
  float deviation = 0.0f;
};

// Fits a plane to the mesh (its first non-degenerate triangle) and checks every vertex.
bool planeOf(const scene::Mesh& m, float tol, Plane& plane) {
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    glm::vec3 cr = glm::cross(b - a, c - a);
    float len = glm::length(cr);
    if (!(len > 0.0f)) continue;
    plane.n = cr / len;
    plane.d = glm::dot(plane.n, a);
    plane.point = a;
    plane.deviation = 0.0f;
    for (const glm::vec3& p : m.positions) {
      plane.deviation = std::max(plane.deviation, std::abs(glm::dot(plane.n, p) - plane.d));
      if (plane.deviation > tol) return false;
    }
    return true;
  }
  return false;
}

// The planar test allows, for mesh i, 1e-5 of its own size (kOwnRel: a floor's bumps) plus the
// float rounding of a plane's signed distance n . p - d, a few ulps of the magnitudes involved
// (kRoundingRel, ~16 ulps). The light is on one side when it is beyond the vertices' measured
// deviation plus rounding. Other meshes reach past its plane when they do by more than rounding: what reaches past is all that a planar mesh adds, so a box
// poking a hair through a slightly tilted floor costs a sliver, and a 0.5 m trench under a
// 50 km ground quad (1e-5 of whose size is 1.1 m) is shadowed. Never a fraction of the
// scene's size: small geometry stays a caster in a big scene (with 1e-5 of the scene's size,
// as before, a 1 cm die on a 2 km ground was flat, and a coin 1 cm above it lay in the
// ground's plane).
constexpr float kOwnRel = 1e-5f, kRoundingRel = 1e-6f;

// The largest coordinate magnitude of a point, and of a box's points.
float magnitude(const glm::vec3& p) { return std::max({std::abs(p.x), std::abs(p.y), std::abs(p.z)}); }
float magnitude(const Bounds3& b) { return magnitude(glm::max(glm::abs(b.lo), glm::abs(b.hi))); }

Bounds3 meshBounds(const scene::Mesh& m) {
  Bounds3 b;
  for (const glm::vec3& p : m.positions) b.extend(p);
  return b;
}

// The corner of box b nearest to -inf (sign < 0) or +inf (sign > 0) along the plane's normal:
// min or max over the 8 corners of dot(n, c) - d. For a box inside another, the outer one's
// value is never further in (float products and sums are monotone), so it bounds its contents.
float extremeOf(const Bounds3& b, const glm::vec3& n, float d, int sign) {
  float e = sign < 0 ? kInfinity : -kInfinity;
  for (int i = 0; i < 8; ++i) {
    float s = glm::dot(n, b.corner(i)) - d;
    e = sign < 0 ? std::min(e, s) : std::max(e, s);
  }
  return e;
}

// A bounding-box tree over the meshes' bounds, to ask "does any mesh but one reach past this
// plane?" in about log n steps instead of n (n planar meshes asked n times was quadratic).
class BoundsTree {
 public:
  explicit BoundsTree(const std::vector<Bounds3>& boxes) : boxes_(boxes) {
    for (size_t i = 0; i < boxes.size(); ++i)
      if (!boxes[i].empty()) order_.push_back(static_cast<int>(i));
    if (order_.empty()) return;
    nodes_.resize(1);
    build(0, 0, order_.size());
  }

  // What a planar mesh in the plane `past` (normal n, through a point near the mesh; d = its
  // offset n . p) can shadow when the light is on its negative side: the bounds of the parts
  // on its positive side of every box but `skip` reaching more than tol past it
  // (dot(n, c) - d > tol at a corner), each cut to `within`. Empty if none. Exactly the test
  // of every box in turn: subtrees reaching nowhere past or outside `within` are skipped, and
  // one wholly past and inside `within` is taken whole (its boxes' bounds).
  Bounds3 pastParts(const HalfSpace& past, float d, float tol, int skip, const Bounds3& within) const {
    const glm::vec3& n = past.normal;
    Bounds3 out;
    if (nodes_.empty()) return out;
    std::vector<int> stack = {0};
    while (!stack.empty()) {
      const Node& node = nodes_[stack.back()];
      stack.pop_back();
      const Bounds3 cut = node.bounds.intersected(within);
      if (cut.empty() || extremeOf(node.bounds, n, d, 1) <= tol) continue;
      if (extremeOf(node.bounds, n, d, -1) > tol && cut.lo == node.bounds.lo && cut.hi == node.bounds.hi) {
        out.extend(node.bounds);
        continue;
      }
      if (node.count > 0) {
        for (size_t k = node.first; k < node.first + node.count; ++k) {
          const int j = order_[k];
          const Bounds3 part = boxes_[j].intersected(within);
          if (j == skip || part.empty() || extremeOf(boxes_[j], n, d, 1) <= tol) continue;
          for (const glm::vec3& p : clipBox(part, {past})) out.extend(p);
        }
        continue;
      }
      stack.push_back(node.left + 1);
      stack.push_back(node.left);
    }
    return out;
  }

 private:
  struct Node {
    Bounds3 bounds;
    size_t first = 0, count = 0;  // a leaf's range of order_; count 0: an inner node
    int left = -1;                // an inner node's children: left and left + 1
  };

  // Builds the subtree of order_[begin, end) into nodes_[at]: split at the median centre
  // along the widest axis, O(n log n) in all.
  void build(int at, size_t begin, size_t end) {
    Bounds3 b, centres;
    for (size_t k = begin; k < end; ++k) {
      b.extend(boxes_[order_[k]]);
      centres.extend(boxes_[order_[k]].centre());
    }
    nodes_[at].bounds = b;
    if (end - begin <= 4) {
      nodes_[at].first = begin;
      nodes_[at].count = end - begin;
      return;
    }
    glm::vec3 e = centres.extent();
    int axis = e.x >= e.y && e.x >= e.z ? 0 : e.y >= e.z ? 1 : 2;
    size_t mid = begin + (end - begin) / 2;
    std::nth_element(order_.begin() + begin, order_.begin() + mid, order_.begin() + end,
                     [&](int p, int q) { return boxes_[p].centre()[axis] < boxes_[q].centre()[axis]; });
    int left = static_cast<int>(nodes_.size());
    nodes_.resize(nodes_.size() + 2);  // the children sit side by side
    nodes_[at].left = left;
    build(left, begin, mid);
    build(left + 1, mid, end);
  }

  const std::vector<Bounds3>& boxes_;
  std::vector<int> order_;
  std::vector<Node> nodes_;
};

// The nearest float at or below (floatDown) or above (floatUp) v.
float floatDown(double v) {
  const float f = static_cast<float>(v);
  return double(f) > v ? std::nextafter(f, -kInfinity) : f;
}
float floatUp(double v) {
  const float f = static_cast<float>(v);
  return double(f) < v ? std::nextafter(f, kInfinity) : f;
}

}  // namespace

// footprint: every point p + t (p - l), t >= 0, for p in b and l in `light`, lies for k = 1 + t
// in the box k b - (k - 1) L (on each axis from k lo_b - (k - 1) hi_L to k hi_b - (k - 1) lo_L),
// which is b at k = 1 and whose ends move linearly with k. It meets `all` for k up to some
// kMax (each end moving towards `all`'s far side bounds k), and as the clipped ends move
// monotonically, the union's bounds are those of b and of the box at kMax, clipped. In double,
// rounded outwards to float.
Bounds3 footprint(const Bounds3& b, const Bounds3& light, const Bounds3& all) {
  double kMax = std::numeric_limits<double>::infinity();
  for (int a = 0; a < 3; ++a) {
    const double loSlope = double(b.lo[a]) - light.hi[a], hiSlope = double(b.hi[a]) - light.lo[a];
    if (loSlope > 0.0) kMax = std::min(kMax, 1.0 + (double(all.hi[a]) - b.lo[a]) / loSlope);
    if (hiSlope < 0.0) kMax = std::min(kMax, 1.0 + (double(all.lo[a]) - b.hi[a]) / hiSlope);
  }
  // A hair past kMax, so that rounding leaves the end that defines it at `all`'s side, not
  // short of it (the clipping makes that exact).
  kMax = 1.0 + (kMax - 1.0) * (1.0 + 1e-9);
  Bounds3 f = b;
  for (int a = 0; a < 3; ++a) {
    const double loSlope = double(b.lo[a]) - light.hi[a], hiSlope = double(b.hi[a]) - light.lo[a];
    if (loSlope < 0.0) {
      const double lo = std::isinf(kMax) ? double(all.lo[a]) : std::max(double(all.lo[a]), b.lo[a] + (kMax - 1.0) * loSlope);
      f.lo[a] = std::min(f.lo[a], floatDown(lo));
    }
    if (hiSlope > 0.0) {
      const double hi = std::isinf(kMax) ? double(all.hi[a]) : std::min(double(all.hi[a]), b.hi[a] + (kMax - 1.0) * hiSlope);
      f.hi[a] = std::max(f.hi[a], floatUp(hi));
    }
  }
  return f;
}

namespace {

Bounds3 regionOf(const scene::Scene& scene, const scene::Light& light, bool& anyCaster,
                 std::vector<size_t>* crossedPlanes = nullptr) {
  const Bounds3 all = scene.bounds();
  const float sceneMagnitude = magnitude(all), lightMagnitude = magnitude(light.position);
  std::vector<Bounds3> bounds;
  for (const scene::Mesh& m : scene.meshes) bounds.push_back(meshBounds(m));
  const BoundsTree tree(bounds);

  // The light's box, for the footprints; a polygon holding it, for where the rays to what a
  // planar mesh shadows cross its plane (a point light: itself).
  const Bounds3 lightBox = light.bounds();
  const std::vector<glm::vec3> lightPts = light.hull(16);

  Bounds3 region;
  anyCaster = false;
  const float lightPlane = glm::dot(light.direction, light.position);
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    if (bounds[i].empty()) continue;
    const float own = magnitude(bounds[i]), size = kOwnRel * bounds[i].diagonal();
    const float lightTol = size + kRoundingRel * (own + lightMagnitude);
    // Behind a one-sided area light's plane, a mesh gets no light from it, so casts nothing.
    if (light.isArea() && extremeOf(bounds[i], light.direction, lightPlane, 1) <= lightTol) continue;
    const Bounds3 shadow = footprint(bounds[i], lightBox, all);
    Plane plane;
    if (planeOf(scene.meshes[i], size + kRoundingRel * own, plane)) {
      // The sides of the plane the light has some of itself on: beyond the vertices' measured
      // deviation from the plane, plus rounding (not the planar test's allowance: a light
      // 0.3 m over a 50 km ground quad is above it). Both where it reaches through the plane
      // (a panel standing through the floor); neither where it lies in it.
      const float sideTol = plane.deviation + kRoundingRel * (own + lightMagnitude);
      const float sc = glm::dot(plane.n, light.position) - plane.d, reach = light.extentAlong(plane.n);
      auto someOn = [&](float side) { return side * sc + reach > sideTol; };  // some of the light on this side
      const bool through = someOn(1.0f) && someOn(-1.0f);
      bool casts = false;
      for (const float sf : {1.0f, -1.0f}) {
        if (!someOn(sf)) continue;
        // A planar mesh shadows, from the light's part on one side, only what lies past the
        // plane on the other, and only within its footprint: the parts of the meshes reaching
        // past it (none: a floor under a lamp, a receiver only; a box sunk into a floor: its
        // sunk half; under a panel standing through the floor, from its part below, all that
        // stands on the floor). The floor's own points are not among them: a plane shadows
        // none of itself, and the light's part beyond a point's horizon is the horizon's to
        // hide. Its views need those parts and the mesh's part in front of them: where the rays
        // from the light's part to them cross the plane. Signed distances are taken positive
        // past the plane. The crossings are taken from the vertices of the parts' box cut to
        // the far side (a tilted plane leaves corners of the box on the light's side, whose
        // rays cross nowhere near): central projection from a light point maps that convex cut
        // to the hull of its vertices'. From a light reaching through the plane, the light's
        // points on this side are its hull cut by the plane, the cut's edge included.
        const glm::vec3 n = -sf * plane.n;
        const HalfSpace past{n, plane.point};
        const Bounds3 shadowed =
            tree.pastParts(past, -sf * plane.d, kRoundingRel * (own + sceneMagnitude), static_cast<int>(i), shadow);
        if (shadowed.empty()) continue;
        casts = true;
        region.extend(shadowed);
        const Polygon3 part = through ? clipToHalfSpace(lightPts, -n, -glm::dot(n, plane.point)) : lightPts;
        for (const glm::vec3& r : clipBox(shadowed, {past})) {
          const float sr = glm::dot(n, r - plane.point);
          for (const glm::vec3& l : part) {
            const float s = glm::dot(n, l - plane.point);  // <= 0: this side of the light's
            if (s < sr) region.extend(l + (r - l) * (s / (s - sr)));
          }
        }
      }
      anyCaster = anyCaster || casts;
      if (casts && through && crossedPlanes) crossedPlanes->push_back(i);
      continue;
    }
    anyCaster = true;
    region.extend(shadow);
  }
  if (!anyCaster) return all;
  // Never beyond the scene itself.
  return region.intersected(all);
}

}  // namespace

Bounds3 shadowRegion(const scene::Scene& scene, const scene::Light& light) {
  bool casters = false;
  return regionOf(scene, light, casters);
}

LightRegion lightRegion(const scene::Scene& scene, const scene::Light& light) {
  LightRegion r;
  r.bounds = regionOf(scene, light, r.casters, &r.crossedPlanes);
  for (const scene::Mesh& m : scene.meshes) {
    const Bounds3 b = meshBounds(m).intersected(r.bounds);
    if (!b.empty()) r.parts.push_back(b);
  }
  // Many meshes (a million instances): merge neighbours along the region's longest axis into
  // kMaxRegionParts boxes, so fitting a face's views stays cheap.
  if (r.parts.size() > kMaxRegionParts) {
    const glm::vec3 e = r.bounds.extent();
    const int axis = e.x >= e.y && e.x >= e.z ? 0 : e.y >= e.z ? 1 : 2;
    std::sort(r.parts.begin(), r.parts.end(),
              [&](const Bounds3& a, const Bounds3& b) { return a.lo[axis] + a.hi[axis] < b.lo[axis] + b.hi[axis]; });
    std::vector<Bounds3> merged(kMaxRegionParts);
    for (size_t i = 0; i < r.parts.size(); ++i) {
      Bounds3& m = merged[i * kMaxRegionParts / r.parts.size()];
      m.extend(r.parts[i].lo);
      m.extend(r.parts[i].hi);
    }
    r.parts = std::move(merged);
  }
  return r;
}

}  // namespace penumbra::shadow
