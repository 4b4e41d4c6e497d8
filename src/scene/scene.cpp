// Scene queries: triangle count, bounds, framing camera and depth range; the limits on values.
#include "scene/scene.h"

#include <cstdio>

#include "core/error.h"

namespace penumbra::scene {

namespace {

std::string show(const glm::vec3& v) {
  char b[96];
  std::snprintf(b, sizeof b, "[%g, %g, %g]", v.x, v.y, v.z);
  return b;
}

// Checks |each component| <= limit (and finite) of a value named `what`.
class Limits {
 public:
  explicit Limits(const Scene& s) : path_(s.path) {}

  void position(const glm::vec3& v, const std::string& what) const {
    for (int i = 0; i < 3; ++i)
      if (!(std::abs(v[i]) <= kMaxCoordinate))
        fail(what, "is " + show(v) + ", beyond the " + number(kMaxCoordinate) +
                       " m limit on coordinates (float precision and the ray tracer need a smaller scene)");
  }

  void length(float v, const std::string& what) const {
    if (!(std::abs(v) <= kMaxCoordinate))
      fail(what, "is " + number(v) + ", beyond the " + number(kMaxCoordinate) + " m limit on sizes");
  }

  // `a * b` per component, computed in double so that the product cannot overflow here.
  void radiance(const glm::vec3& a, double b, const std::string& what) const {
    for (int i = 0; i < 3; ++i) {
      double e = static_cast<double>(a[i]) * b;
      if (!(std::abs(e) <= kMaxRadiance))
        fail(what, number(e) + " overflows: it must be at most " + number(kMaxRadiance));
    }
  }

 private:
  [[noreturn]] void fail(const std::string& what, const std::string& problem) const {
    throw InputError(path_ + ": " + what + " " + problem);
  }
  static std::string number(double v) {
    char b[32];
    std::snprintf(b, sizeof b, "%g", v);
    return b;
  }

  const std::string& path_;
};

}  // namespace

void validateScene(const Scene& s) {
  Limits check(s);
  for (size_t i = 0; i < s.meshes.size(); ++i) {
    const Mesh& m = s.meshes[i];
    std::string name = "mesh " + std::to_string(i) + (m.name.empty() ? "" : " \"" + m.name + "\"");
    for (size_t v = 0; v < m.positions.size(); ++v) check.position(m.positions[v], name + ": vertex " + std::to_string(v));
  }
  if (s.lights.size() > kMaxLights)
    throw InputError(s.path + ": " + std::to_string(s.lights.size()) + " lights: at most " +
                     std::to_string(kMaxLights) + " are supported");
  for (size_t i = 0; i < s.lights.size(); ++i) {
    const Light& l = s.lights[i];
    std::string at = "lights[" + std::to_string(i) + "]";
    check.position(l.position, at + ".position");
    if (l.type == LightType::kRect) {
      check.length(l.size.x, at + ".size[0]");
      check.length(l.size.y, at + ".size[1]");
    }
    if (l.type == LightType::kDisk) check.length(l.radius, at + ".radius");
    if (l.isArea()) check.position(l.position + l.extentRadius() * l.upOrtho(), at + " (its edge)");
    check.radiance(l.color, l.intensity, at + ": color * intensity =");
  }
  check.radiance(s.ambient, 1.0, "ambient: its largest component");
  if (s.hasCamera) {  // a framing camera stands back from valid bounds: it may go past the limit
    check.position(s.camera.position, "camera.position");
    check.position(s.camera.target, "camera.target");
  }
}

size_t Scene::triangleCount() const {
  size_t n = 0;
  for (const Mesh& m : meshes) n += m.triangleCount();
  return n;
}

Bounds3 Scene::bounds() const {
  Bounds3 b;
  for (const Mesh& m : meshes)
    for (const glm::vec3& p : m.positions) b.extend(p);
  return b;
}

Camera Scene::framingCamera() const {
  Bounds3 b = bounds();
  Camera cam;
  float radius = std::max(0.5f * b.diagonal(), 1e-6f);
  cam.target = b.empty() ? glm::vec3(0.0f) : b.centre();
  cam.fovY = radians(45.0f);
  float dist = radius / std::sin(0.5f * cam.fovY) * 1.1f;
  cam.position = cam.target + dist * glm::normalize(glm::vec3(0.6f, 0.55f, 0.9f));
  cam.up = glm::vec3(0.0f, 1.0f, 0.0f);
  return cam;
}

glm::vec2 nearFar(const Bounds3& b, const glm::vec3& eye) {
  float radius = std::max(0.5f * b.diagonal(), 1e-6f);
  float dist = glm::length(eye - b.centre());
  float farPlane = dist + radius * 1.01f;
  // The near plane hugs the bounds when outside them, and is far * 1e-7 at most from the eye
  // inside: reversed Z in float depth (core/projection.h) resolves depth relative to distance
  // whatever far / near is, so a scene spanning 100 km keeps the floor 2 m below the camera.
  // (A cap of 1e4 put the near plane 10 m out there and clipped every pixel.)
  float nearPlane = std::max(dist - radius * 1.01f, farPlane * 1e-7f);
  return {nearPlane, farPlane};
}

}  // namespace penumbra::scene
