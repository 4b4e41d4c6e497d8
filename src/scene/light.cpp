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

float unoccludedIrradianceFactor(const Light& light, const glm::vec3& p, const glm::vec3& n) {
  glm::vec3 toLight = light.position - p;
  if (!light.isArea()) {
    float r2 = glm::dot(toLight, toLight);
    if (!(r2 > 0.0f)) return 0.0f;
    return std::max(0.0f, glm::dot(n, toLight)) / (r2 * std::sqrt(r2));
  }
  // One-sided emitter: p must lie in front of the light's plane.
  if (glm::dot(p - light.position, light.direction) <= 0.0f) return 0.0f;
  // Light polygon relative to p, clipped to p's upper hemisphere (the horizon).
  Polygon3 poly;
  for (const glm::vec3& v : light.outline()) poly.push_back(v - p);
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

}  // namespace penumbra::scene
