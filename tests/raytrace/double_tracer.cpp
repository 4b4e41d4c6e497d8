// DoubleTracer: a median-split BVH over double-precision triangles, Möller-Trumbore hits.
#include "double_tracer.h"

#include <tbb/parallel_for.h>

#include <algorithm>
#include <numeric>

#include "raytrace/embree_scene.h"

namespace penumbra::raytrace::testing {

DoubleTracer::DoubleTracer(const scene::Scene& scene) {
  for (const scene::Mesh& m : scene.meshes)
    for (size_t k = 0; k + 2 < m.indices.size(); k += 3) {
      Tri t;
      t.v0 = glm::dvec3(m.positions[m.indices[k]]);
      t.e1 = glm::dvec3(m.positions[m.indices[k + 1]]) - t.v0;
      t.e2 = glm::dvec3(m.positions[m.indices[k + 2]]) - t.v0;
      glm::dvec3 c = glm::cross(t.e1, t.e2);
      double len = glm::length(c);
      t.n = len > 0.0 ? c / len : glm::dvec3(0.0, 1.0, 0.0);
      tris_.push_back(t);
    }
  order_.resize(tris_.size());
  std::iota(order_.begin(), order_.end(), 0);
  if (!tris_.empty()) build(0, static_cast<int>(tris_.size()));
}

int DoubleTracer::build(int first, int count) {
  Node n;
  n.lo = glm::dvec3(1e300);
  n.hi = glm::dvec3(-1e300);
  for (int i = first; i < first + count; ++i) {
    const Tri& t = tris_[order_[i]];
    for (const glm::dvec3& v : {t.v0, t.v0 + t.e1, t.v0 + t.e2}) {
      n.lo = glm::min(n.lo, v);
      n.hi = glm::max(n.hi, v);
    }
  }
  const int index = static_cast<int>(nodes_.size());
  nodes_.push_back(n);
  if (count <= 4) {
    nodes_[index].first = first;
    nodes_[index].count = count;
    return index;
  }
  const glm::dvec3 ext = n.hi - n.lo;
  const int axis = ext.x > ext.y && ext.x > ext.z ? 0 : ext.y > ext.z ? 1 : 2;
  auto centroid = [&](int i) { const Tri& t = tris_[i]; return 3.0 * t.v0[axis] + t.e1[axis] + t.e2[axis]; };
  const int mid = first + count / 2;
  std::nth_element(order_.begin() + first, order_.begin() + mid, order_.begin() + first + count,
                   [&](int a, int b) { return centroid(a) < centroid(b); });
  const int left = build(first, mid - first);
  const int right = build(mid, first + count - mid);
  nodes_[index].left = left;
  nodes_[index].right = right;
  return index;
}

namespace {

// Slab test of the box against the ray over (tmin, tmax), with the reciprocal direction.
bool hitsBox(const glm::dvec3& lo, const glm::dvec3& hi, const glm::dvec3& o, const glm::dvec3& inv, double tmin,
             double tmax) {
  for (int a = 0; a < 3; ++a) {
    double t0 = (lo[a] - o[a]) * inv[a], t1 = (hi[a] - o[a]) * inv[a];
    if (t0 > t1) std::swap(t0, t1);
    if (std::isnan(t0)) t0 = -1e300;  // 0 * inf: the origin is on the slab's plane
    if (std::isnan(t1)) t1 = 1e300;
    tmin = std::max(tmin, t0);
    tmax = std::min(tmax, t1 * (1.0 + 4e-16));
    if (tmin > tmax) return false;
  }
  return true;
}

}  // namespace

template <bool AnyHit>
int DoubleTracer::traverse(const glm::dvec3& o, const glm::dvec3& d, double tmin, double tmax, int skip,
                           double* tOut) const {
  if (nodes_.empty()) return -1;
  const glm::dvec3 inv(1.0 / d.x, 1.0 / d.y, 1.0 / d.z);
  int best = -1;
  int stack[128];
  int top = 0;
  stack[top++] = 0;
  while (top > 0) {
    const Node& n = nodes_[stack[--top]];
    if (!hitsBox(n.lo, n.hi, o, inv, tmin, tmax)) continue;
    if (n.left < 0) {
      for (int i = n.first; i < n.first + n.count; ++i) {
        const int k = order_[i];
        if (k == skip) continue;
        const Tri& t = tris_[k];
        const glm::dvec3 p = glm::cross(d, t.e2);
        const double det = glm::dot(t.e1, p);
        if (det == 0.0) continue;
        const glm::dvec3 s = o - t.v0;
        const double u = glm::dot(s, p) / det;
        if (u < 0.0 || u > 1.0) continue;
        const glm::dvec3 q = glm::cross(s, t.e1);
        const double v = glm::dot(d, q) / det;
        if (v < 0.0 || u + v > 1.0) continue;
        const double th = glm::dot(t.e2, q) / det;
        if (!(th > tmin && th < tmax)) continue;
        best = k;
        tmax = th;
        if (AnyHit) return best;
      }
    } else {
      stack[top++] = n.left;
      stack[top++] = n.right;
    }
  }
  if (tOut) *tOut = tmax;
  return best;
}

int DoubleTracer::intersect(const glm::dvec3& o, const glm::dvec3& d, double tmin, double tmax, double* t) const {
  return traverse<false>(o, d, tmin, tmax, -1, t);
}

bool DoubleTracer::occluded(const glm::dvec3& o, const glm::dvec3& d, double tmin, double tmax, int skip) const {
  return traverse<true>(o, d, tmin, tmax, skip, nullptr) >= 0;
}

Image referenceAttenuation(const DoubleTracer& tracer, const scene::Light& light, const Receivers& r,
                           const std::vector<glm::vec3>& lightPoints) {
  Image out(r.width, r.height, {"Y", "A"});
  tbb::parallel_for(0, r.height, [&](int y) {
    for (int x = 0; x < r.width; ++x) {
      const size_t k = r.index(x, y);
      if (!r.covered[k]) continue;
      out.at(x, y, 1) = 1.0f;
      const glm::dvec3 p(r.position[k]), n(r.normal[k]);
      if (!(glm::dot(p - glm::dvec3(light.position), glm::dvec3(light.direction)) > 0.0)) continue;
      // The float point is within half an ulp per coordinate of its surface, and this tracer's
      // double arithmetic is exact to ~1e-16: four ulps of its largest coordinate clear it.
      const glm::dvec3 a = glm::abs(p);
      const glm::dvec3 o = p + (4.0 * kFloatRoundoff * std::max({a.x, a.y, a.z}) + 1e-12) * n;
      int visible = 0, above = 0;
      for (const glm::vec3& l : lightPoints) {
        const glm::dvec3 seg = glm::dvec3(l) - o;
        if (!(glm::dot(glm::dvec3(l) - p, n) > 0.0)) continue;
        ++above;
        visible += !tracer.occluded(o, seg, 0.0, EmbreeScene::kSegmentEnd);
      }
      if (above == 0) continue;
      const double area = lightPoints.size() == 1 ? 1.0 : scene::areaFractionAboveHorizon(light, p, n);
      out.at(x, y, 0) = static_cast<float>(area * visible / above);
    }
  });
  return out;
}

}  // namespace penumbra::raytrace::testing
