// Shaft: a convex region holding every segment between two boxes (Haines and Wallace's shaft
// culling), so that a tile of receivers can prove no triangle blocks any of its shadow rays.
#pragma once
#include <array>

#include "core/math.h"

namespace penumbra::raytrace {

// An axis-aligned box in double precision (metres), lo <= hi per component.
struct BoxD {
  glm::dvec3 lo{0.0}, hi{0.0};
};

class Shaft {
 public:
  // Holds every segment from a point of `a` to a point of `b`: the boxes' union bounding box
  // cut by the planes through one edge of each box that bound the boxes' projections along an
  // axis (for each axis, the other two coordinates' 2D convex hull of the two rectangles,
  // extruded). It contains the convex hull of a and b, usually tightly.
  Shaft(const BoxD& a, const BoxD& b);

  // false only when no point of the box [lo, hi] is in the shaft. May return true for a box
  // outside it (the tests are conservative: each plane alone, by a rounding margin).
  bool mayMeetBox(const glm::dvec3& lo, const glm::dvec3& hi) const;
  // false only when the triangle meets no segment from a point of a to a point of b: it lies
  // outside the shaft's box or beyond one of its planes, or its own plane has both boxes
  // strictly on one side. Triangles given by their float vertices (scene meshes).
  bool mayMeetTriangle(const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2) const;

  int planeCount() const { return planeCount_; }

 private:
  struct Plane {
    glm::dvec3 n{0.0};    // outward (not unit); inside: dot(n, x) <= d
    double d = 0.0;
    double margin = 0.0;  // above any rounding of dot(n, x) - d for x near the shaft
  };
  glm::dvec3 lo_{0.0}, hi_{0.0};        // the union bounding box
  std::array<Plane, 12> planes_{};      // at most 4 per axis
  int planeCount_ = 0;
  std::array<glm::dvec3, 16> corners_{};  // both boxes' corners: the hull's vertices are among them
  double scale_ = 0.0;                  // the largest |coordinate| of any corner
};

}  // namespace penumbra::raytrace
