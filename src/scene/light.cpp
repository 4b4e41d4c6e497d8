// Light geometry, sampling and Lambert's polygon formula for unoccluded irradiance.
#include "scene/light.h"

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
    for (int i = 0; i < segments; ++i) {
      float a = -2.0f * kPi * i / segments;
      out.push_back(position + radius * equalArea * (std::cos(a) * r + std::sin(a) * u));
    }
  } else {
    out.push_back(position);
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

DiskHorizon diskHorizon(const Light& disk, const glm::dvec3& p, const glm::dvec3& n) {
  // n . (q - p) over the disk's points q ranges over n . (c - p) +- R |n - (n . d) d|.
  const double centre = glm::dot(n, glm::dvec3(disk.position) - p);
  const double nd = glm::dot(n, glm::normalize(glm::dvec3(disk.direction)));
  const double half = disk.radius * std::sqrt(std::max(0.0, 1.0 - nd * nd));
  if (centre - half >= 0.0) return DiskHorizon::kAbove;
  if (centre + half <= 0.0) return DiskHorizon::kBelow;
  return DiskHorizon::kStraddles;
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
      case DiskHorizon::kStraddles: break;
    }
  }
  return polygonIrradianceFactor(light.outline(), p, n);
}

}  // namespace penumbra::scene
