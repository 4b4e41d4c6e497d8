// Exact attenuation past a parallel planar occluder by polygon clipping in the light's plane.
#include "shadow/exact_attenuation.h"

#include <algorithm>

#include "core/error.h"
#include "core/polygon.h"

namespace penumbra::shadow {

float exactAttenuationParallel(const scene::Light& light, const std::vector<glm::vec3>& occluder,
                               const glm::vec3& p) {
  PENUMBRA_CHECK(light.type == scene::LightType::kRect, "exactAttenuationParallel needs a rect light");
  PENUMBRA_CHECK(occluder.size() >= 3, "the occluder needs at least 3 vertices");
  const glm::vec3 n = light.direction, r = light.right(), u = light.upOrtho();
  // Heights above the light's plane along its emitting normal (metres).
  double hp = glm::dot(glm::dvec3(p - light.position), glm::dvec3(n));
  if (hp <= 0.0) return 0.0f;
  double ho = glm::dot(glm::dvec3(occluder[0] - light.position), glm::dvec3(n));
  if (!(ho > 0.0 && ho < hp)) return 1.0f;

  // Project each vertex from p onto the light's plane (central projection, scale hp / (hp - ho)
  // about p), in the light's 2-D frame (right, up) centred on its position. Double precision:
  // the scale grows without bound as the occluder nears p.
  const double s = hp / (hp - ho);
  Polygon2 shadow;
  for (const glm::vec3& q : occluder) {
    glm::dvec3 x = glm::dvec3(p) + s * glm::dvec3(q - p) - glm::dvec3(light.position);
    shadow.emplace_back(static_cast<float>(glm::dot(x, glm::dvec3(r))), static_cast<float>(glm::dot(x, glm::dvec3(u))));
  }
  if (signedArea(shadow) < 0.0f) std::reverse(shadow.begin(), shadow.end());
  const float hw = 0.5f * light.size.x, hh = 0.5f * light.size.y;
  const Polygon2 rect = {{-hw, -hh}, {hw, -hh}, {hw, hh}, {-hw, hh}};  // CCW
  float covered = std::abs(signedArea(clipConvex(shadow, rect)));
  return std::clamp(1.0f - covered / light.area(), 0.0f, 1.0f);
}

}  // namespace penumbra::shadow
