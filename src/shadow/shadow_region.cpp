// shadowRegion: casters and their shadow footprints.
#include "shadow/shadow_region.h"

#include <algorithm>
#include <vector>

namespace penumbra::shadow {

namespace {

// Fits a plane to the mesh (its first non-degenerate triangle) and checks every vertex.
bool planeOf(const scene::Mesh& m, float tol, glm::vec3& n, float& d) {
  for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
    glm::vec3 a = m.positions[m.indices[t]], b = m.positions[m.indices[t + 1]], c = m.positions[m.indices[t + 2]];
    glm::vec3 cr = glm::cross(b - a, c - a);
    float len = glm::length(cr);
    if (!(len > 0.0f)) continue;
    n = cr / len;
    d = glm::dot(n, a);
    for (const glm::vec3& p : m.positions)
      if (std::abs(glm::dot(n, p) - d) > tol) return false;
    return true;
  }
  return false;
}

// The planar and one-side tests allow, for mesh i, 1e-5 of its own size (kOwnRel: a floor's
// bumps, a box poking a hair through a slightly tilted floor) plus the float rounding of a
// plane's signed distance n . p - d, a few ulps of the magnitudes involved (kRoundingRel, ~16
// ulps). Never a fraction of the scene's size: small geometry stays a caster in a big scene
// (with 1e-5 of the scene's size, as before, a 1 cm die on a 2 km ground was flat, and a coin
// 1 cm above it lay in the ground's plane).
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
    glm::vec3 c((i & 1) ? b.hi.x : b.lo.x, (i & 2) ? b.hi.y : b.lo.y, (i & 4) ? b.hi.z : b.lo.z);
    float s = glm::dot(n, c) - d;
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

  // Whether a box other than `skip` has a corner with dot(n, c) - d < -tol (sign < 0) or > tol
  // (sign > 0): exactly the test of every box in turn, with subtrees whose bounds stay inside
  // skipped.
  bool anyPast(const glm::vec3& n, float d, float tol, int sign, int skip) const {
    if (nodes_.empty()) return false;
    auto past = [&](const Bounds3& b) {
      float e = extremeOf(b, n, d, sign);
      return sign < 0 ? e < -tol : e > tol;
    };
    std::vector<int> stack = {0};
    while (!stack.empty()) {
      const Node& node = nodes_[stack.back()];
      stack.pop_back();
      if (!past(node.bounds)) continue;
      if (node.count > 0) {
        for (size_t k = node.first; k < node.first + node.count; ++k)
          if (order_[k] != skip && past(boxes_[order_[k]])) return true;
        continue;
      }
      stack.push_back(node.left + 1);
      stack.push_back(node.left);
    }
    return false;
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

}  // namespace

namespace {

Bounds3 regionOf(const scene::Scene& scene, const scene::Light& light, bool& anyCaster) {
  const Bounds3 all = scene.bounds();
  const float sceneMagnitude = magnitude(all), lightMagnitude = magnitude(light.position);
  std::vector<Bounds3> bounds;
  for (const scene::Mesh& m : scene.meshes) bounds.push_back(meshBounds(m));
  const BoundsTree tree(bounds);

  // Light points: the centre and its outline (a point light: itself).
  std::vector<glm::vec3> lightPts = light.outline(16);
  lightPts.push_back(light.position);

  Bounds3 region;
  anyCaster = false;
  const float lightPlane = glm::dot(light.direction, light.position);
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    if (bounds[i].empty()) continue;
    const float own = magnitude(bounds[i]), size = kOwnRel * bounds[i].diagonal();
    const float lightTol = size + kRoundingRel * (own + lightMagnitude);
    // Behind a one-sided area light's plane, a mesh gets no light from it, so casts nothing.
    if (light.isArea() && extremeOf(bounds[i], light.direction, lightPlane, 1) <= lightTol) continue;
    glm::vec3 n;
    float d;
    if (planeOf(scene.meshes[i], size + kRoundingRel * own, n, d)) {
      float sl = glm::dot(n, light.position) - d;
      int lightSide = sl > lightTol ? 1 : sl < -lightTol ? -1 : 0;
      // Receiver-only: every other mesh on the light's side or in the plane, i.e. none reaching
      // past the plane on the far side.
      if (lightSide != 0 &&
          !tree.anyPast(n, d, size + kRoundingRel * (own + sceneMagnitude), -lightSide, static_cast<int>(i)))
        continue;
    }
    anyCaster = true;
    region.extend(bounds[i]);
    // Shadow footprint: rays from each light point through each corner, to the far side of
    // the scene's bounds (the ray's exit from them).
    for (int c = 0; c < 8; ++c) {
      const Bounds3& b = bounds[i];
      glm::vec3 corner((c & 1) ? b.hi.x : b.lo.x, (c & 2) ? b.hi.y : b.lo.y, (c & 4) ? b.hi.z : b.lo.z);
      for (const glm::vec3& l : lightPts) {
        glm::vec3 dir = corner - l;
        if (glm::length(dir) <= 0.0f) continue;
        float tExit = kInfinity;  // slab exit of corner + t * dir from `all`
        for (int a = 0; a < 3; ++a) {
          if (dir[a] > 0.0f) tExit = std::min(tExit, (all.hi[a] - corner[a]) / dir[a]);
          if (dir[a] < 0.0f) tExit = std::min(tExit, (all.lo[a] - corner[a]) / dir[a]);
        }
        if (std::isfinite(tExit) && tExit > 0.0f) region.extend(corner + tExit * dir);
      }
    }
  }
  if (!anyCaster) return all;
  // Never beyond the scene itself.
  region.lo = glm::max(region.lo, all.lo);
  region.hi = glm::min(region.hi, all.hi);
  return region;
}

}  // namespace

Bounds3 shadowRegion(const scene::Scene& scene, const scene::Light& light) {
  bool casters = false;
  return regionOf(scene, light, casters);
}

LightRegion lightRegion(const scene::Scene& scene, const scene::Light& light) {
  LightRegion r;
  r.bounds = regionOf(scene, light, r.casters);
  for (const scene::Mesh& m : scene.meshes) {
    Bounds3 b = meshBounds(m);
    b.lo = glm::max(b.lo, r.bounds.lo);
    b.hi = glm::min(b.hi, r.bounds.hi);
    if (glm::all(glm::lessThanEqual(b.lo, b.hi))) r.parts.push_back(b);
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
