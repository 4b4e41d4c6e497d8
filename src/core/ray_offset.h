// Ray origins that leave a surface by a bound on the hit point's own rounding error, not by a
// scene-sized epsilon (pbrt-v4's OffsetRayOrigin; Wächter and Binder, Ray Tracing Gems ch. 6).
#pragma once
#include <optional>

#include "core/math.h"

namespace penumbra {

// Unit roundoff of float (2^-24) and pbrt's gamma(n) = n u / (1 - n u), the bound on the
// relative error of n chained float operations.
inline constexpr float kFloatRoundoff = 0x1p-24f;
inline constexpr float gammaBound(int n) { return (n * kFloatRoundoff) / (1.0f - n * kFloatRoundoff); }

// The float after / before v (towards +inf / -inf), as std::nextafter gives it: one step of
// the bits for finite v, with no libm call (pbrt's NextFloatUp / NextFloatDown).
float nextFloatUp(float v);
float nextFloatDown(float v);

// A point on a surface (metres) and a per-component bound on |stored - exact| (metres, >= 0):
// the exact point lies in the box p +- error.
struct SurfacePoint {
  glm::vec3 p{0.0f};
  glm::vec3 error{0.0f};
};

// The point where the ray origin + t dir (double precision) crosses the plane of triangle
// (v0, v1, v2), with the barycentrics of the crossing, or nothing when the ray is parallel to
// the plane or the triangle is degenerate. The crossing may lie outside the triangle (b < 0):
// callers re-intersecting a triangle a float tracer already reported want its plane.
struct TriangleCrossing {
  double t = 0.0;
  glm::dvec3 b{0.0};  // weights of v0, v1, v2 (sum 1)
};
std::optional<TriangleCrossing> crossTrianglePlane(const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2,
                                                   const glm::dvec3& origin, const glm::dvec3& dir);

// The point sum b_i v_i, evaluated in double and rounded to float, with its error bound: the
// rounding to float (half an ulp per component) plus the double evaluation's (negligible), plus
// the float error a tracer makes when it tests this triangle from this point (Embree works in
// float relative to the ray origin: gamma(7) of the farthest vertex's distance, in every
// direction: 0.4 um for a 1 m triangle, 0.6 mm for a 1 km one). The bound depends on this
// triangle and this point only, never on the rest of the scene.
SurfacePoint pointOnTriangle(const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2, const glm::dvec3& b);

// A conservative bound for a point whose triangle is unknown (a G-buffer position that could
// not be re-intersected): 64 ulps of its largest coordinate, in every direction (the GPU's
// perspective-correct interpolation is a few ulps of the vertices; 64 covers triangles a few
// times larger than the point's distance from the origin).
glm::vec3 conservativeError(const glm::vec3& p);

// pbrt's OffsetRayOrigin: p pushed along the unit normal n (towards the side rays leave from)
// by d = dot(|n|, error), so that the exact surface is behind the origin whatever the error
// inside the box, then each moved coordinate rounded one more float away from the surface.
// `scale` multiplies the bound (1 = the bound itself; tests sweep it to show the result does
// not depend on it). A zero bound still moves the point off the surface by one float, and
// never to a denormal (tracers flush those to 0).
glm::vec3 offsetRayOrigin(const glm::vec3& p, const glm::vec3& error, const glm::vec3& n, float scale = 1.0f);

}  // namespace penumbra
