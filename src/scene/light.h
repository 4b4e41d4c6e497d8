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
  // Half the range of dot(n, p) over the light's points p, for any n: the light lies within
  // dot(n, position) +- extentAlong(n) (0 for a point light).
  float extentAlong(const glm::vec3& n) const;
  // The light's bounding box in world space (exact: a rect's corners, a disk's rim).
  Bounds3 bounds() const;
  // Point on the light for u in [0, 1)^2: the rect is mapped affinely (u = (0.5, 0.5) is the
  // centre), the disk concentrically. A point light returns its position.
  glm::vec3 pointAt(const glm::vec2& u) const;
  // The light's outline, counter-clockwise seen from the emitting side, world space: 4
  // vertices for a rect; for a disk a regular `segments`-gon of the disk's area (its radius
  // scaled by sqrt(2 pi / (n sin(2 pi / n)))), whose Lambert irradiance matches the disk's
  // within 3e-5 relative at 32 vertices (the inscribed 64-gon was 1.6e-3 low; tested in
  // tests/scene/light_test.cpp against a double-precision integral of the disk). A disk's
  // irradiance does not use it (diskIrradianceVector, diskSegmentIrradiance).
  std::vector<glm::vec3> outline(int segments = kDiskOutlineVertices) const;
  // A convex polygon holding the whole light, world space: a rect's corners, a disk's
  // circumscribed `segments`-gon (radius / cos(pi / segments)), a point light itself.
  std::vector<glm::vec3> hull(int segments) const;
  static constexpr int kDiskOutlineVertices = 32;
  // Makes direction unit length and up orthogonal to it; false if either is degenerate.
  bool orthonormalize();

 private:
  // A regular `segments`-gon in the light's plane, `reach` metres from its centre to each
  // vertex, counter-clockwise seen from the emitting side (outline's and hull's disk).
  std::vector<glm::vec3> diskPolygon(int segments, float reach) const;
};

// N points on the light, stratified (correlated multi-jitter; N = 1 is the centre exactly),
// deterministic for (N, seed). World space.
std::vector<glm::vec3> lightSamples(const Light& light, int n, uint32_t seed = 1);

// Unoccluded irradiance factor at p with unit normal n: for area lights the integral of
// cos_i cos_l / r^2 dA over the part of the light above p's tangent plane; for a point light
// max(cos_i, 0) / r^2. Multiply by color * intensity for irradiance. A rect: Lambert's formula
// on its outline clipped to the horizon (exact). A disk (diskHorizon): entirely above the
// horizon, n . diskIrradianceVector (closed form, exact); straddling it, diskSegmentIrradiance
// (closed form, exact); entirely below, 0. The shader computes the same (shaders/common.glsl
// diskIrradiance and diskSegmentIrradiance, shaders/shade.frag).
float unoccludedIrradianceFactor(const Light& light, const glm::vec3& p, const glm::vec3& n);

// Lambert (1760): the integral of cos_i cos_l / r^2 dA over the polygon `outline` (world
// space, one-sided emitter with unit normal `lightNormal`) clipped to the half-space above
// p's tangent plane: 1/2 |sum_i theta_i (n . gamma_i)|, summed in double.
float polygonIrradianceFactor(const std::vector<glm::vec3>& outline, const glm::vec3& p, const glm::vec3& n);

// The fraction of the light's area above the tangent plane of a receiver at p with unit normal
// n (n . (q - p) > 0), exactly: a rect's outline clipped to the plane, its area over the
// rect's; a disk's circular segment, (acos(-t) + t sqrt(1 - t^2)) / pi with t the centre's
// height over the largest height offset of a rim point (clamped to [-1, 1]). A point light: 1
// above the plane, else 0. The shade pass divides a sampled ATT by it (shaders/shade.frag
// areaAboveHorizon), since ATT counts the part below as blocked and the irradiance already
// leaves it out.
double areaFractionAboveHorizon(const Light& light, const glm::dvec3& p, const glm::dvec3& n);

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

// The integral of cos_i cos_l / r^2 dA over the part of a disk light above the horizon of a
// receiver at p with unit normal n, exact, for any n (the disk entirely above the horizon:
// n . diskIrradianceVector; entirely below: 0; 0 behind the disk's plane). Where the horizon
// cuts the disk, the part above it is a circular segment. By Stokes, the integral over a planar
// region seen from p is -1/2 the contour integral of n . (v x dv) / |v|^2 (v = q - p) around
// its boundary, counter-clockwise about d (Lambert's formula is its polygonal case): the rim's
// arc above the horizon, then the chord back. In the frame (u1, u2, d), u1 along p's offset w
// from the axis, and in units of sqrt(A), A = h^2 + r^2 + R^2:
//   the rim: v(psi) = (R cos psi - r, R sin psi, -h), |v|^2 = 1 - rho cos psi, rho = 2 R r;
//   n . (v x dv/dpsi) = alpha + beta cos psi + gamma sin psi, alpha = R^2 n_d,
//     beta = R (h n_1 - r n_d), gamma = R h n_2 (n_i = n . u_i, n_d = n . d);
//   the arc: n . v(psi) = s0 + kappa cos(psi - psiN) >= 0, s0 = -(r n_1 + h n_d),
//     kappa = R |(n_1, n_2)|, so psi in psiN -+ mu, cos mu = -s0 / kappa.
// Its integral, with a^2 = 1 + rho, b^2 = 1 - rho = h^2 + (r - R)^2, S = a b:
//   gamma sin psi / (1 - rho cos psi) -> (gamma / rho) log(1 - rho cos psi), taken as
//     gamma (log1p(x) / x) (cos psi0 - cos psi1) / (1 - rho cos psi0), x = rho (cos psi0 - cos psi1) / (1 - rho cos psi0);
//   alpha + beta cos psi = (alpha + beta / rho) - (beta / rho) (1 - rho cos psi), and
//     integral dpsi / (1 - rho cos psi) = Theta / S, Theta = 2 atan((a / b) tan(psi / 2)) unwrapped
//     = psi + delta(psi), delta = 2 atan(z), z = eps sin psi / (1 - eps cos psi), eps = (a - b) / (a + b)
//     (smooth and periodic: no branch of tan(psi / 2)); so this part is
//     (alpha (1 + S) + beta rho) / (S (1 + S)) 2 mu + (alpha rho + beta) / S [delta / rho] from psi0 to psi1,
//     with alpha (1 + S) + beta rho = R^2 (n_d (S + X) + 2 r h n_1), X = h^2 + R^2 - r^2 (S + X as
//     4 h^2 r^2 / (S - X) where X < 0), alpha rho + beta = R (h n_1 + r n_d (X - 2 h^2)) and
//     delta / rho = 2 (atan(z) / z) (2 / (a + b)^2) sin psi / (1 - eps cos psi): no 1/rho left.
// The chord lies in the horizon's plane: Lambert's edge term (its angle, signed by
// n . (v1 x v0)). The arc's ends' cos and sin come from cos mu, sin mu and (n_1, n_2) / |(n_1, n_2)|
// by the angle sums, 1 - eps cos psi and 1 - rho cos psi as 2 b / (a + b) + 2 eps sin^2(psi / 2)
// and b^2 + 2 rho sin^2(psi / 2), so nothing cancels as rho -> 0 (the axis), at the rim (h -> 0,
// r -> R) or across psi = pi. Measured against the quadrature from 0.003 R to 30 R off the
// disk's plane, radii 0.01 to 3 m, scales 1e-3 to 1e4: 2.9e-10 relative (tests/scene/light_test.cpp).
double diskSegmentIrradiance(const Light& disk, const glm::dvec3& p, const glm::dvec3& n);

}  // namespace penumbra::scene
