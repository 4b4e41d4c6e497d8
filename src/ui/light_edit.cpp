// Light edits.
#include "ui/light_edit.h"

#include <algorithm>
#include <cmath>

namespace penumbra::ui {

namespace {
constexpr float kDeg = 3.14159265358979f / 180.0f;

// The light's in-plane axes; for a point light (no plane) a frame around its direction.
void planeAxes(const scene::Light& l, glm::vec3& right, glm::vec3& up) {
  glm::vec3 d = glm::normalize(l.direction);
  glm::vec3 u = l.up - glm::dot(l.up, d) * d;
  if (glm::length(u) < 1e-6f) u = std::abs(d.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, -1);
  u = glm::normalize(u - glm::dot(u, d) * d);
  right = glm::normalize(glm::cross(d, u));
  up = glm::cross(right, d);
}
}  // namespace

glm::vec2 directionAngles(const scene::Light& l) {
  glm::vec3 d = glm::normalize(l.direction);
  float el = std::asin(std::clamp(d.y, -1.0f, 1.0f));
  float az = std::abs(d.x) + std::abs(d.z) > 1e-6f ? std::atan2(d.x, d.z) : 0.0f;
  return {az / kDeg, el / kDeg};
}

void setDirectionAngles(scene::Light& l, glm::vec2 ae) {
  float az = ae.x * kDeg, el = std::clamp(ae.y, -90.0f, 90.0f) * kDeg;
  setDirection(l, {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)});
}

void setDirection(scene::Light& l, const glm::vec3& direction) {
  if (!(glm::length(direction) > 0.0f)) return;
  glm::vec3 right, up;
  planeAxes(l, right, up);
  l.direction = glm::normalize(direction);
  // Keep the old up where it still works; else the old right turned into the new plane.
  if (!l.orthonormalize()) {
    l.up = glm::cross(l.direction, right);
    if (glm::length(l.up) < 1e-6f) l.up = std::abs(l.direction.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, -1);
    l.orthonormalize();
  }
}

void moveInPlane(scene::Light& l, float dx, float dy) {
  glm::vec3 right, up;
  planeAxes(l, right, up);
  l.position += dx * right + dy * up;
}

void turnLight(scene::Light& l, float yaw, float pitch) {
  glm::vec3 right, up;
  planeAxes(l, right, up);
  glm::mat4 r = glm::rotate(glm::mat4(1.0f), pitch, right);
  r = glm::rotate(glm::mat4(1.0f), yaw, glm::vec3(0, 1, 0)) * r;
  l.up = glm::vec3(r * glm::vec4(up, 0.0f));
  setDirection(l, glm::vec3(r * glm::vec4(l.direction, 0.0f)));
}

}  // namespace penumbra::ui
