// Math helpers over GLM shared by every module. Units: metres, radians; y is up (glTF's).
#pragma once
#include <glm/glm.hpp>
#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <cmath>
#include <limits>

namespace penumbra {

inline constexpr float kPi = 3.14159265358979323846f;
inline constexpr float kInfinity = std::numeric_limits<float>::infinity();

inline float radians(float degrees) { return degrees * (kPi / 180.0f); }
inline float degrees(float radians) { return radians * (180.0f / kPi); }

inline bool isFinite(float v) { return std::isfinite(v); }
inline bool isFinite(const glm::vec2& v) { return std::isfinite(v.x) && std::isfinite(v.y); }
inline bool isFinite(const glm::vec3& v) {
  return std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
}

// Axis-aligned bounding box in whatever space its points are in.
struct Bounds3 {
  glm::vec3 lo{kInfinity};
  glm::vec3 hi{-kInfinity};

  bool empty() const { return lo.x > hi.x || lo.y > hi.y || lo.z > hi.z; }
  void extend(const glm::vec3& p) {
    lo = glm::min(lo, p);
    hi = glm::max(hi, p);
  }
  void extend(const Bounds3& b) {
    if (b.empty()) return;
    extend(b.lo);
    extend(b.hi);
  }
  glm::vec3 centre() const { return 0.5f * (lo + hi); }
  // Corner i of 8: bit 0 picks hi.x over lo.x, bit 1 hi.y, bit 2 hi.z.
  glm::vec3 corner(int i) const { return {(i & 1) ? hi.x : lo.x, (i & 2) ? hi.y : lo.y, (i & 4) ? hi.z : lo.z}; }
  // The common part of two boxes (empty if they do not meet).
  Bounds3 intersected(const Bounds3& b) const {
    Bounds3 r;
    r.lo = glm::max(lo, b.lo);
    r.hi = glm::min(hi, b.hi);
    return r;
  }
  glm::vec3 extent() const { return empty() ? glm::vec3(0.0f) : hi - lo; }
  // Length of the diagonal; the scene's characteristic size for scale-relative biases.
  float diagonal() const { return glm::length(extent()); }
  Bounds3 transformed(const glm::mat4& m) const;
};

inline Bounds3 Bounds3::transformed(const glm::mat4& m) const {
  Bounds3 out;
  if (empty()) return out;
  for (int i = 0; i < 8; ++i) out.extend(glm::vec3(m * glm::vec4(corner(i), 1.0f)));
  return out;
}

// An orthonormal basis (tangent, bitangent) completing the unit vector n (Duff et al. 2017).
inline void orthonormalBasis(const glm::vec3& n, glm::vec3& t, glm::vec3& b) {
  float sign = std::copysign(1.0f, n.z);
  float a = -1.0f / (sign + n.z);
  float bb = n.x * n.y * a;
  t = glm::vec3(1.0f + sign * n.x * n.x * a, sign * bb, -sign * n.x);
  b = glm::vec3(bb, sign + n.y * n.y * a, -n.y);
}

}  // namespace penumbra
