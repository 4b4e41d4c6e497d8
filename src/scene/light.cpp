// Light geometry, sampling and Lambert's polygon formula for unoccluded irradiance.
#include "scene/light.h"

#include <algorithm>

#include "core/polygon.h"
#include "core/sampling.h"

namespace penumbra::scene {

namespace {
constexpr struct {
  ShadowMode mode;
  const char* name;
} kShadowModes[] = {{ShadowMode::kAuto, "auto"}, {ShadowMode::kSoft, "soft"}, {ShadowMode::kHard, "hard"},
                    {ShadowMode::kOff, "off"}};
}  // namespace

const char* shadowModeName(ShadowMode m) {
  for (const auto& e : kShadowModes)
    if (e.mode == m) return e.name;
  return "?";
}

std::optional<ShadowMode> parseShadowMode(const std::string& name) {
  for (const auto& e : kShadowModes)
    if (name == e.name) return e.mode;
  return std::nullopt;
}


float Light::area() const {
  switch (type) {
    case LightType::kRect: return size.x * size.y;
    case LightType::kDisk: return kPi * radius * radius;
    case LightType::kPoint: break;
  }
  return 0.0f;
}

float Light::extentRadius() const {
  switch (type) {
    case LightType::kRect: return 0.5f * glm::length(size);
    case LightType::kDisk: return radius;
    case LightType::kPoint: break;
  }
  return 0.0f;
}

float Light::extentAlong(const glm::vec3& n) const {
  switch (type) {
    case LightType::kRect: return 0.5f * (size.x * std::abs(glm::dot(n, right())) + size.y * std::abs(glm::dot(n, upOrtho())));
    case LightType::kDisk: {
      // The rim's reach along n: radius times the length of n's part in the disk's plane.
      const float along = glm::dot(n, direction);
      return radius * std::sqrt(std::max(0.0f, glm::dot(n, n) - along * along));
    }
    case LightType::kPoint: break;
  }
  return 0.0f;
}

Bounds3 Light::bounds() const {
  const glm::vec3 half(extentAlong({1, 0, 0}), extentAlong({0, 1, 0}), extentAlong({0, 0, 1}));
  Bounds3 b;
  b.extend(position - half);
  b.extend(position + half);
  return b;
}

glm::vec3 Light::pointAt(const glm::vec2& u) const {
  switch (type) {
    case LightType::kRect:
      return position + (u.x - 0.5f) * size.x * right() + (u.y - 0.5f) * size.y * upOrtho();
    case LightType::kDisk: {
      glm::vec2 d = radius * squareToDiskConcentric(u);
      return position + d.x * right() + d.y * upOrtho();
    }
    case LightType::kPoint: break;
  }
  return position;
}

std::vector<glm::vec3> Light::outline(int segments) const {
  std::vector<glm::vec3> out;
  // Seen from the emitting side (looking along -direction), right x up' = -direction, so
  // right -> up' is clockwise there; walk up' -> right to be counter-clockwise.
  glm::vec3 r = right(), u = upOrtho();
  if (type == LightType::kRect) {
    glm::vec3 hr = 0.5f * size.x * r, hu = 0.5f * size.y * u;
    out = {position - hr - hu, position - hr + hu, position + hr + hu, position + hr - hu};
  } else if (type == LightType::kDisk) {
    const double n = segments;
    const float equalArea = static_cast<float>(std::sqrt(2.0 * M_PI / (n * std::sin(2.0 * M_PI / n))));
    out = diskPolygon(segments, radius * equalArea);
  } else {
    out.push_back(position);
  }
  return out;
}

std::vector<glm::vec3> Light::hull(int segments) const {
  if (type != LightType::kDisk) return outline();
  return diskPolygon(segments, radius / std::cos(kPi / segments));
}

std::vector<glm::vec3> Light::diskPolygon(int segments, float reach) const {
  std::vector<glm::vec3> out;
  const glm::vec3 r = right(), u = upOrtho();
  for (int i = 0; i < segments; ++i) {
    float a = -2.0f * kPi * i / segments;
    out.push_back(position + reach * (std::cos(a) * r + std::sin(a) * u));
  }
  return out;
}

bool Light::orthonormalize() {
  float len = glm::length(direction);
  if (!(len > 0.0f) || !std::isfinite(len)) return false;
  direction /= len;
  if (type == LightType::kPoint) return true;
  glm::vec3 u = up - glm::dot(up, direction) * direction;
  float ul = glm::length(u);
  if (!(ul > 1e-6f * std::max(1.0f, glm::length(up)))) return false;
  up = u / ul;
  return true;
}

std::vector<glm::vec3> lightSamples(const Light& light, int n, uint32_t seed) {
  std::vector<glm::vec3> out;
  if (n <= 0) return out;  // a negative n must not become a huge size_t below
  if (n == 1 || !light.isArea()) {
    out.assign(n, light.position);
    return out;
  }
  for (const glm::vec2& u : multiJitteredSamples(n, seed)) out.push_back(light.pointAt(u));
  return out;
}

float polygonIrradianceFactor(const std::vector<glm::vec3>& outline, const glm::vec3& p, const glm::vec3& n) {
  // Light polygon relative to p, clipped to p's upper hemisphere (the horizon).
  Polygon3 poly;
  for (const glm::vec3& v : outline) poly.push_back(v - p);
  poly = clipToHalfSpace(poly, n, 0.0f);
  if (poly.size() < 3) return 0.0f;
  // Lambert (1760): integral of cos_i cos_l / r^2 dA = 1/2 sum_i theta_i (n . gamma_i).
  double sum = 0.0;
  for (size_t i = 0; i < poly.size(); ++i) {
    glm::dvec3 a = glm::normalize(glm::dvec3(poly[i]));
    glm::dvec3 b = glm::normalize(glm::dvec3(poly[(i + 1) % poly.size()]));
    glm::dvec3 c = glm::cross(a, b);
    double s = glm::length(c);
    if (s < 1e-12) continue;
    double theta = std::atan2(s, glm::dot(a, b));
    sum += theta * glm::dot(glm::dvec3(n), c / s);
  }
  return static_cast<float>(std::abs(0.5 * sum));
}

namespace {
// A disk's heights over the plane through p with unit normal n: n . (q - p) over its points q
// ranges over centre +- spread, centre = n . (c - p), spread = R |n - (n . d) d|.
struct DiskHeights {
  double centre, spread;
};
DiskHeights diskHeights(const Light& disk, const glm::dvec3& p, const glm::dvec3& n) {
  const double nd = glm::dot(n, glm::normalize(glm::dvec3(disk.direction)));
  return {glm::dot(n, glm::dvec3(disk.position) - p), disk.radius * std::sqrt(std::max(0.0, 1.0 - nd * nd))};
}
}  // namespace

DiskHorizon diskHorizon(const Light& disk, const glm::dvec3& p, const glm::dvec3& n) {
  const auto [centre, half] = diskHeights(disk, p, n);
  if (centre - half >= 0.0) return DiskHorizon::kAbove;
  if (centre + half <= 0.0) return DiskHorizon::kBelow;
  return DiskHorizon::kStraddles;
}

double areaFractionAboveHorizon(const Light& light, const glm::dvec3& p, const glm::dvec3& n) {
  const glm::dvec3 c(light.position);
  const double centre = glm::dot(n, c - p);
  switch (light.type) {
    case LightType::kPoint:
      return centre > 0.0 ? 1.0 : 0.0;
    case LightType::kDisk: {
      const double spread = diskHeights(light, p, n).spread;
      if (!(spread > 0.0)) return centre > 0.0 ? 1.0 : 0.0;  // the disk parallel to the plane
      const double t = std::clamp(centre / spread, -1.0, 1.0);
      return (std::acos(-t) + t * std::sqrt(std::max(0.0, 1.0 - t * t))) / M_PI;
    }
    case LightType::kRect: {
      // The corners about the centre clipped to the plane, edge by edge (Sutherland-Hodgman:
      // each corner above it, and each crossing; the CPU tracers call this per pixel, so no
      // allocation), the area by the 3-D shoelace sum, over the rect's. In double throughout.
      const double whole = light.area();
      if (!(whole > 0.0)) return centre > 0.0 ? 1.0 : 0.0;
      const glm::dvec3 r = 0.5 * static_cast<double>(light.size.x) * glm::dvec3(light.right());
      const glm::dvec3 u = 0.5 * static_cast<double>(light.size.y) * glm::dvec3(light.upOrtho());
      // Wholly on one side (the lowest corner above the plane, or the highest below): no clip,
      // the answer the clip would give without its rounding.
      const double reach = std::abs(glm::dot(n, r)) + std::abs(glm::dot(n, u));
      if (centre > reach) return 1.0;
      if (centre < -reach) return 0.0;
      const glm::dvec3 corners[4] = {-r - u, -r + u, r + u, r - u};
      const double offset = glm::dot(n, p - c);  // the plane: n . q = offset about the centre
      glm::dvec3 kept[8];  // at most 4 corners and 4 crossings, whatever rounding does to the signs
      int count = 0;
      for (int i = 0; i < 4; ++i) {
        const glm::dvec3 &a = corners[i], &b = corners[(i + 1) % 4];
        const double ha = glm::dot(n, a) - offset, hb = glm::dot(n, b) - offset;
        if (ha > 0.0) kept[count++] = a;
        if ((ha > 0.0) != (hb > 0.0)) kept[count++] = a + (b - a) * (ha / (ha - hb));
      }
      glm::dvec3 above(0.0);
      for (int i = 0; count >= 3 && i < count; ++i) above += glm::cross(kept[i], kept[(i + 1) % count]);
      return std::min(0.5 * glm::length(above) / whole, 1.0);
    }
  }
  return 0.0;
}

glm::dvec3 diskIrradianceVector(const Light& disk, const glm::dvec3& p) {
  const glm::dvec3 d = glm::normalize(glm::dvec3(disk.direction)), v = p - glm::dvec3(disk.position);
  const double h = glm::dot(v, d), R = disk.radius;
  if (!(h > 0.0)) return glm::dvec3(0.0);
  const glm::dvec3 w = v - h * d;  // offset from the axis
  // In units of A = h^2 + r^2 + R^2 (every term in [0, 1]).
  const double A = glm::dot(v, v) + R * R, inv = 1.0 / A;
  const double h2 = h * h * inv, r2 = glm::dot(w, w) * inv, R2 = R * R * inv;
  const double r = std::sqrt(r2), Rn = std::sqrt(R2);
  const double D = std::sqrt((h2 + (r - Rn) * (r - Rn)) * (h2 + (r + Rn) * (r + Rn)));
  const double B = h2 + r2 - R2;
  const double F = B > 0.0 ? 2.0 * R2 * h2 / (D * (D + B)) : 0.5 * (D - B) / D;
  const double G = 2.0 * h * R2 * inv / (D * (1.0 + D));  // 2 h R^2 / (D (A + D)) in world units
  return -M_PI * (F * d + G * w);
}

double diskSegmentIrradiance(const Light& disk, const glm::dvec3& p, const glm::dvec3& n) {
  const glm::dvec3 d = glm::normalize(glm::dvec3(disk.direction)), v = p - glm::dvec3(disk.position);
  const double hw = glm::dot(v, d), Rw = disk.radius;
  if (!(hw > 0.0) || !(Rw > 0.0)) return 0.0;
  const glm::dvec3 w = v - hw * d;  // offset from the axis
  const double rw = glm::length(w);
  // The frame (u1, u2, d), u1 along the offset (any in-plane direction on the axis).
  const glm::dvec3 u1 = rw > 0.0 ? w / rw : glm::normalize(glm::cross(d, glm::dvec3(disk.up)));
  const glm::dvec3 u2 = glm::cross(d, u1);
  const double n1 = glm::dot(n, u1), n2 = glm::dot(n, u2), nd = glm::dot(n, d);
  // Lengths in units of sqrt(A), A = h^2 + r^2 + R^2, so |v(psi)|^2 = 1 - rho cos psi.
  const double invL = 1.0 / std::sqrt(glm::dot(v, v) + Rw * Rw);
  const double h = hw * invL, r = rw * invL, R = Rw * invL;
  // The rim above the horizon: n . v(psi) = s0 + kappa cos(psi - psiN) >= 0, psi in psiN +- mu.
  const double m12 = std::hypot(n1, n2), s0 = -(r * n1 + h * nd), kappa = R * m12;
  if (s0 - kappa >= 0.0) return std::max(0.0, glm::dot(n, diskIrradianceVector(disk, p)));  // all above
  if (s0 + kappa <= 0.0 || m12 == 0.0) return 0.0;                                         // all below
  const double sinK = std::sqrt(std::max((kappa - s0) * (kappa + s0), 0.0));
  const double mu = std::atan2(sinK, -s0);
  // cos and sin of psiN, mu and the arc's ends psi0,1 = psiN -+ mu (angle sums, no trigonometry).
  const double cMu = -s0 / kappa, sMu = sinK / kappa, cN = n1 / m12, sN = n2 / m12;
  const double c0 = cN * cMu + sN * sMu, sn0 = sN * cMu - cN * sMu;
  const double c1 = cN * cMu - sN * sMu, sn1 = sN * cMu + cN * sMu;
  auto halfSin2 = [](double c, double s) { return c > 0.0 ? s * s / (2.0 * (1.0 + c)) : 0.5 * (1.0 - c); };
  const double hs0 = halfSin2(c0, sn0), hs1 = halfSin2(c1, sn1);  // sin^2(psi / 2)
  const double rho = 2.0 * R * r, a = std::sqrt(h * h + (r + R) * (r + R)), b = std::sqrt(h * h + (r - R) * (r - R));
  const double S = a * b, eps = (a - b) / (a + b), epsRho = 2.0 / ((a + b) * (a + b)), b2 = 2.0 * b / (a + b);
  const double X = h * h + (R - r) * (R + r);                          // 1 - 2 r^2
  const double P = X >= 0.0 ? S + X : 4.0 * h * h * r * r / (S - X);  // S + X without cancellation
  // (Theta - psi) / rho at the arc's ends: 2 atan(z) / rho, z = eps sin psi / (1 - eps cos psi).
  auto deltaOverRho = [&](double s, double hs) {
    const double den = b2 + 2.0 * eps * hs, z = eps * s / den;  // den = 1 - eps cos psi
    const double az = z != 0.0 ? std::atan(z) / z : 1.0;
    return 2.0 * az * epsRho * s / den;
  };
  const double term1 = R * R * (nd * P + 2.0 * r * h * n1) / (S * (1.0 + S)) * (2.0 * mu);
  const double term2 = R * (h * n1 + r * nd * (X - 2.0 * h * h)) / S * (deltaOverRho(sn1, hs1) - deltaOverRho(sn0, hs0));
  const double dc = 2.0 * sN * sMu;             // cos psi0 - cos psi1
  const double q0 = b * b + 2.0 * rho * hs0;    // 1 - rho cos psi0
  const double x = rho * dc / q0;
  const double term3 = R * h * n2 * (x != 0.0 ? std::log1p(x) / x : 1.0) * dc / q0;
  // The chord, from v(psi1) back to v(psi0), in the horizon's plane: Lambert's edge term.
  const glm::dvec3 v1(R * c1 - r, R * sn1, -h);
  const glm::dvec3 chord = 2.0 * R * sMu * glm::dvec3(sN, -cN, 0.0);  // v(psi0) - v(psi1)
  const glm::dvec3 c = glm::cross(v1, chord), nl(n1, n2, nd);
  const double cl = glm::length(c);
  const double chordTerm = cl > 0.0 ? std::atan2(cl, glm::dot(v1, v1 + chord)) * glm::dot(nl, c) / cl : 0.0;
  // The boundary runs counter-clockwise about d, along which the contour integral is -2 E.
  return std::max(0.0, -0.5 * (term1 + term2 + term3 + chordTerm));
}

float unoccludedIrradianceFactor(const Light& light, const glm::vec3& p, const glm::vec3& n) {
  glm::vec3 toLight = light.position - p;
  if (!light.isArea()) {
    float r2 = glm::dot(toLight, toLight);
    if (!(r2 > 0.0f)) return 0.0f;
    return std::max(0.0f, glm::dot(n, toLight)) / (r2 * std::sqrt(r2));
  }
  // One-sided emitter: p must lie in front of the light's plane.
  if (glm::dot(p - light.position, light.direction) <= 0.0f) return 0.0f;
  if (light.type == LightType::kDisk) {
    switch (diskHorizon(light, glm::dvec3(p), glm::dvec3(n))) {
      case DiskHorizon::kAbove:
        return static_cast<float>(std::max(0.0, glm::dot(glm::dvec3(n), diskIrradianceVector(light, glm::dvec3(p)))));
      case DiskHorizon::kBelow: return 0.0f;
      case DiskHorizon::kStraddles:
        return static_cast<float>(diskSegmentIrradiance(light, glm::dvec3(p), glm::dvec3(n)));
    }
  }
  return polygonIrradianceFactor(light.outline(), p, n);
}

}  // namespace penumbra::scene
