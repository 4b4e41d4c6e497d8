// Lights: point, rect and disk area lights, their geometry and sampling. Units: metres.
#pragma once
#include <optional>
#include <string>
#include <vector>

#include "core/math.h"

namespace penumbra::scene {

enum class LightType { kPoint, kRect, kDisk };

// An area light emits only on the side `direction` points to; a point behind its plane gets
// nothing from it. Emission: `color * intensity` is the radiance L of an area light
// (uniform, Lambertian emitter) and the radiant intensity I of a point light, so that the
// unoccluded irradiance is E = L * integral cos_i cos_l / r^2 dA, or E = I cos_i / r^2.
// How much of the run's shadow method one light gets: auto (the plan decides, see
// shadow/plan.h), soft (the method, never lowered), hard (a shadow map), off (unshadowed).
enum class ShadowMode { kAuto, kSoft, kHard, kOff };
const char* shadowModeName(ShadowMode m);
std::optional<ShadowMode> parseShadowMode(const std::string& name);  // nullopt: unknown

struct Light {
  LightType type = LightType::kRect;
  glm::vec3 position{0.0f, 3.0f, 0.0f};   // centre
  glm::vec3 direction{0.0f, -1.0f, 0.0f}; // unit normal of the emitting side
  glm::vec3 up{0.0f, 0.0f, -1.0f};        // unit, orthogonal to direction (orthogonalized on load)
  glm::vec2 size{1.0f, 1.0f};             // rect: width (along right()) and height (along up), metres
  float radius = 0.5f;                    // disk radius, metres
  glm::vec3 color{1.0f};
  float intensity = 1.0f;
  bool shadows = true;
  ShadowMode shadowMode = ShadowMode::kAuto;  // scene files: "shadow_mode"

  bool isArea() const { return type != LightType::kPoint; }
  // right = normalize(cross(direction, up)); up' = cross(right, direction) (= up once
  // orthogonalized). The rect spans position +- (w/2) right +- (h/2) up.
  glm::vec3 right() const { return glm::normalize(glm::cross(direction, up)); }
  glm::vec3 upOrtho() const { return glm::cross(right(), direction); }
  // Area in m^2 (0 for a point light).
  float area() const;
  // Half-extent of the light's footprint in its plane: largest distance of a light point
  // from the centre (0 for a point light).
  float extentRadius() const;
  // Point on the light for u in [0, 1)^2: the rect is mapped affinely (u = (0.5, 0.5) is the
  // centre), the disk concentrically. A point light returns its position.
  glm::vec3 pointAt(const glm::vec2& u) const;
  // The light's outline, counter-clockwise seen from the emitting side, world space: 4
  // vertices for a rect; for a disk a regular `segments`-gon of the disk's area (its radius
  // scaled by sqrt(2 pi / (n sin(2 pi / n)))), whose Lambert irradiance matches the disk's
  // within 3e-5 relative at 32 vertices (the inscribed 64-gon was 1.6e-3 low; tested in
  // tests/scene/light_test.cpp against a double-precision integral of the disk). Irradiance
  // uses it only where the disk straddles the receiver's horizon (diskHorizon).
  std::vector<glm::vec3> outline(int segments = kDiskOutlineVertices) const;
  static constexpr int kDiskOutlineVertices = 32;
  // Makes direction unit length and up orthogonal to it; false if either is degenerate.
  bool orthonormalize();
};

// N points on the light, stratified (correlated multi-jitter; N = 1 is the centre exactly),
// deterministic for (N, seed). World space.
std::vector<glm::vec3> lightSamples(const Light& light, int n, uint32_t seed = 1);

// Unoccluded irradiance factor at p with unit normal n: for area lights the integral of
// cos_i cos_l / r^2 dA over the part of the light above p's tangent plane; for a point light
// max(cos_i, 0) / r^2. Multiply by color * intensity for irradiance. A rect: Lambert's formula
// on its outline clipped to the horizon (exact). A disk (diskHorizon): entirely above the
// horizon, n . diskIrradianceVector (closed form, exact); straddling it, Lambert's formula on
// the equal-area 32-gon clipped to the horizon (within 1e-5 of |diskIrradianceVector|, the
// most the whole disk gives at p); entirely below, 0. The shader computes the same
// (shaders/common.glsl diskIrradiance, shaders/shade.frag).
float unoccludedIrradianceFactor(const Light& light, const glm::vec3& p, const glm::vec3& n);

// Lambert (1760): the integral of cos_i cos_l / r^2 dA over the polygon `outline` (world
// space, one-sided emitter with unit normal `lightNormal`) clipped to the half-space above
// p's tangent plane: 1/2 |sum_i theta_i (n . gamma_i)|, summed in double.
float polygonIrradianceFactor(const std::vector<glm::vec3>& outline, const glm::vec3& p, const glm::vec3& n);

// Where a disk light lies against the tangent plane of a receiver at p with unit normal n.
enum class DiskHorizon { kAbove, kStraddles, kBelow };
DiskHorizon diskHorizon(const Light& disk, const glm::dvec3& p, const glm::dvec3& n);

// The vector irradiance of a whole disk light at p in front of it (the configuration factors
// of a differential element parallel and perpendicular to a disk, Howell's catalogue): for every
// unit normal n whose horizon the disk lies entirely above, n . V is the integral of
// cos_i cos_l / r^2 dA over the disk. With h the height of p above the disk's plane, w its
// offset from the axis (r = |w|), R the radius, A = h^2 + r^2 + R^2 and
// D = sqrt((h^2 + (r - R)^2) (h^2 + (r + R)^2)) = sqrt(A^2 - 4 r^2 R^2):
//   V = -pi (F d + G w),  F = (D - (h^2 + r^2 - R^2)) / (2 D) = 2 R^2 h^2 / (D (D + h^2 + r^2 - R^2)),
//   G = 2 h R^2 / (D (A + D)),
// d the disk's normal (F is the parallel element's form factor, G r the perpendicular one's).
// Evaluated in units of A with the cancellation-free form of F, so exact to rounding at any
// distance and scale; 0 behind the disk's plane.
glm::dvec3 diskIrradianceVector(const Light& disk, const glm::dvec3& p);

}  // namespace penumbra::scene
