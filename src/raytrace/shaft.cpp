// Shaft: the union box and its bridge planes, and the conservative box and triangle tests.
#include "raytrace/shaft.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace penumbra::raytrace {

namespace {

// Relative rounding allowance of the double-precision tests below: each value they compare is a
// handful of products and sums (relative error a few 1e-16), so 1e-12 of the magnitudes
// involved is far above any rounding, and far below any distance a float scene resolves
// (a float point's own rounding is 6e-8 of its coordinates).
constexpr double kRelativeMargin = 1e-12;

double maxAbs(const glm::dvec3& v) { return std::max({std::abs(v.x), std::abs(v.y), std::abs(v.z)}); }
double sumAbs(const glm::dvec3& v) { return std::abs(v.x) + std::abs(v.y) + std::abs(v.z); }

}  // namespace

Shaft::Shaft(const BoxD& a, const BoxD& b) : lo_(glm::min(a.lo, b.lo)), hi_(glm::max(a.hi, b.hi)) {
  for (int k = 0; k < 8; ++k)
    for (int box = 0; box < 2; ++box) {
      const BoxD& q = box == 0 ? a : b;
      corners_[2 * k + box] = {(k & 1) ? q.hi.x : q.lo.x, (k & 2) ? q.hi.y : q.lo.y, (k & 4) ? q.hi.z : q.lo.z};
    }
  for (const glm::dvec3& c : corners_) scale_ = std::max(scale_, maxAbs(c));

  // For each axis k, the planes parallel to it: in the other two coordinates (i, j), the edges
  // of the two rectangles' convex hull that are not on their bounding box. Such an edge has an
  // outward normal with both components nonzero, so it joins the same corner (si, sj) of both
  // rectangles: the one extreme in that direction. A candidate that is no hull edge (one
  // rectangle's corner beyond the other's) still bounds the hull, only more loosely.
  for (int k = 0; k < 3; ++k) {
    const int i = (k + 1) % 3, j = (k + 2) % 3;
    for (int si = 0; si < 2; ++si)
      for (int sj = 0; sj < 2; ++sj) {
        const double ai = si ? a.hi[i] : a.lo[i], aj = sj ? a.hi[j] : a.lo[j];
        const double bi = si ? b.hi[i] : b.lo[i], bj = sj ? b.hi[j] : b.lo[j];
        const double di = bi - ai, dj = bj - aj;
        if (di == 0.0 || dj == 0.0) continue;  // an axis-aligned edge: the bounding box's own
        // The normal to the edge, pointing out of corner (si, sj).
        double ni = dj, nj = -di;
        if (ni * (si ? 1.0 : -1.0) + nj * (sj ? 1.0 : -1.0) < 0.0) ni = -ni, nj = -nj;
        if (!((ni > 0.0) == (si == 1) && (nj > 0.0) == (sj == 1))) continue;  // not outward there
        // Every corner of both boxes on its inner side, whatever the rounding: a supporting
        // plane of the hull (through the two edges, up to rounding, where it is a hull face).
        double d = -std::numeric_limits<double>::infinity();
        for (const glm::dvec3& c : corners_) d = std::max(d, ni * c[i] + nj * c[j]);
        Plane p;
        p.n[i] = ni;
        p.n[j] = nj;
        p.d = d;
        p.margin = kRelativeMargin * (std::abs(ni) + std::abs(nj)) * scale_;
        planes_[planeCount_++] = p;
      }
  }
}

bool Shaft::mayMeetBox(const glm::dvec3& lo, const glm::dvec3& hi) const {
  for (int k = 0; k < 3; ++k)
    if (hi[k] < lo_[k] || lo[k] > hi_[k]) return false;  // exact comparisons
  const double magnitude = std::max(maxAbs(lo), maxAbs(hi));
  for (int p = 0; p < planeCount_; ++p) {
    const Plane& q = planes_[p];
    // The box's corner deepest inside the plane.
    const glm::dvec3 c(q.n.x > 0.0 ? lo.x : hi.x, q.n.y > 0.0 ? lo.y : hi.y, q.n.z > 0.0 ? lo.z : hi.z);
    if (glm::dot(q.n, c) - q.d > q.margin + kRelativeMargin * sumAbs(q.n) * magnitude) return false;
  }
  return true;
}

bool Shaft::mayMeetTriangle(const glm::vec3& v0f, const glm::vec3& v1f, const glm::vec3& v2f) const {
  const glm::dvec3 v0(v0f), v1(v1f), v2(v2f);
  if (!mayMeetBox(glm::min(v0, glm::min(v1, v2)), glm::max(v0, glm::max(v1, v2)))) return false;
  // Beyond one plane with all three vertices.
  const double magnitude = std::max({maxAbs(v0), maxAbs(v1), maxAbs(v2)});
  for (int p = 0; p < planeCount_; ++p) {
    const Plane& q = planes_[p];
    const double m = q.margin + kRelativeMargin * sumAbs(q.n) * magnitude;
    if (glm::dot(q.n, v0) - q.d > m && glm::dot(q.n, v1) - q.d > m && glm::dot(q.n, v2) - q.d > m) return false;
  }
  // The triangle's plane with every corner of both boxes strictly on one side: no segment
  // between the boxes reaches it. (A receiver's own surface: its rays leave it by their offset,
  // many orders above this margin.)
  const glm::dvec3 e1 = v1 - v0, e2 = v2 - v0, n = glm::cross(e1, e2);
  double reach = 0.0;
  for (const glm::dvec3& c : corners_) reach = std::max(reach, maxAbs(c - v0));
  // s below is a product of three differences (two in the normal): 100 times the allowance.
  const double m = 1e2 * kRelativeMargin * maxAbs(e1) * maxAbs(e2) * (reach + maxAbs(v0));
  if (!(m > 0.0)) return true;  // degenerate: no plane to separate by
  bool allAbove = true, allBelow = true;
  for (const glm::dvec3& c : corners_) {
    const double s = glm::dot(n, c - v0);
    allAbove = allAbove && s > m;
    allBelow = allBelow && s < -m;
  }
  return !(allAbove || allBelow);
}

}  // namespace penumbra::raytrace
