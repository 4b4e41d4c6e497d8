// Surface points with error bounds, and offset ray origins.
#include "core/ray_offset.h"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>

namespace penumbra {

float nextFloatUp(float v) {
  if (!std::isfinite(v)) return std::nextafter(v, kInfinity);
  if (v == 0.0f) return std::numeric_limits<float>::denorm_min();  // from +0 and -0 alike
  const uint32_t bits = std::bit_cast<uint32_t>(v);
  return std::bit_cast<float>(v > 0.0f ? bits + 1 : bits - 1);
}

float nextFloatDown(float v) { return -nextFloatUp(-v); }

std::optional<TriangleCrossing> crossTrianglePlane(const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2,
                                                   const glm::dvec3& origin, const glm::dvec3& dir) {
  // Möller-Trumbore in double, without the inside test.
  const glm::dvec3 a(v0), e1 = glm::dvec3(v1) - a, e2 = glm::dvec3(v2) - a;
  const glm::dvec3 pv = glm::cross(dir, e2);
  const double det = glm::dot(e1, pv);
  const double scale = glm::length(e1) * glm::length(e2) * glm::length(dir);
  if (!(std::abs(det) > 1e-12 * scale)) return std::nullopt;  // parallel or degenerate
  const glm::dvec3 s = origin - a;
  const double u = glm::dot(s, pv) / det;
  const glm::dvec3 q = glm::cross(s, e1);
  const double v = glm::dot(dir, q) / det;
  const double t = glm::dot(e2, q) / det;
  if (!std::isfinite(t) || !std::isfinite(u) || !std::isfinite(v)) return std::nullopt;
  return TriangleCrossing{t, glm::dvec3(1.0 - u - v, u, v)};
}

SurfacePoint pointOnTriangle(const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2, const glm::dvec3& b) {
  const glm::dvec3 pd = b.x * glm::dvec3(v0) + b.y * glm::dvec3(v1) + b.z * glm::dvec3(v2);
  SurfacePoint sp;
  sp.p = glm::vec3(pd);
  // 1. Rounding to float: half an ulp, bounded by u |p|; the double sum adds ~1e-16 relative
  // of the weighted magnitudes.
  const glm::dvec3 mag = glm::abs(b.x * glm::dvec3(v0)) + glm::abs(b.y * glm::dvec3(v1)) + glm::abs(b.z * glm::dvec3(v2));
  glm::vec3 err = kFloatRoundoff * glm::abs(sp.p) + glm::vec3(4e-16 * mag);
  // 2. The tracer's float test of this triangle (and of coplanar neighbours of its size) from
  // here: Embree subtracts the origin from each vertex, shears the result along the ray and
  // forms edge and plane products, so its hit distance is off by a few ulps of the vertices'
  // distance from the origin, in whichever direction the ray goes (pbrt's triangle bound:
  // gamma(7) of the magnitudes involved). Isotropic: the shear mixes the axes.
  const float reach = std::max({glm::length(v0 - sp.p), glm::length(v1 - sp.p), glm::length(v2 - sp.p)});
  err += glm::vec3(gammaBound(7) * reach);
  sp.error = err;
  return sp;
}

glm::vec3 conservativeError(const glm::vec3& p) {
  const glm::vec3 a = glm::abs(p);
  return glm::vec3(64.0f * kFloatRoundoff * std::max({a.x, a.y, a.z}));
}

glm::vec3 offsetRayOrigin(const glm::vec3& p, const glm::vec3& error, const glm::vec3& n, float scale) {
  const float d = scale * glm::dot(glm::abs(n), error);
  const glm::vec3 offset = d * n;
  glm::vec3 po = p + offset;
  for (int i = 0; i < 3; ++i) {
    // Round away from the surface: the sum may have rounded back towards it. A component with
    // no offset but a normal component still moves one float, so that a zero bound leaves the
    // plane; and never into the denormals, which tracers flush to 0.
    if (offset[i] == 0.0f && n[i] == 0.0f) continue;
    const bool up = offset[i] > 0.0f || (offset[i] == 0.0f && n[i] > 0.0f);
    po[i] = up ? nextFloatUp(po[i]) : nextFloatDown(po[i]);
    if (std::abs(po[i]) < std::numeric_limits<float>::min()) po[i] = (up ? 1.0f : -1.0f) * std::numeric_limits<float>::min();
  }
  return po;
}

}  // namespace penumbra
