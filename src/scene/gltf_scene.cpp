// loadGltfScene: a bare glTF file made a scene, with its own or default lights and camera.
#include "scene/gltf_scene.h"

#include "scene/gltf_loader.h"

namespace penumbra::scene {

Light defaultLight(const Bounds3& bounds) {
  glm::vec3 c = bounds.empty() ? glm::vec3(0.0f) : bounds.centre();
  glm::vec3 e = bounds.extent();
  float h = std::max(e.x, e.z);
  if (!(h > 0.0f)) h = bounds.diagonal();
  if (!(h > 0.0f)) h = 1.0f;
  float top = bounds.empty() ? 0.0f : bounds.hi.y, floor = bounds.empty() ? 0.0f : bounds.lo.y;
  Light l;
  l.type = LightType::kRect;
  l.position = {c.x, top + h, c.z};
  l.direction = {0.0f, -1.0f, 0.0f};
  l.up = {0.0f, 0.0f, -1.0f};
  l.size = glm::vec2(0.25f * h);
  l.intensity = kPi / unoccludedIrradianceFactor(l, {c.x, floor, c.z}, {0.0f, 1.0f, 0.0f});
  return l;
}

Light directionalLight(const Bounds3& bounds, const glm::vec3& direction, const glm::vec3& color, float lux) {
  glm::vec3 c = bounds.empty() ? glm::vec3(0.0f) : bounds.centre();
  float dist = 2.0f * bounds.diagonal();
  if (!(dist > 0.0f)) dist = 1.0f;
  Light l;
  l.type = LightType::kRect;
  l.direction = direction;
  l.position = c - dist * direction;
  l.up = std::abs(direction.y) < 0.9f ? glm::vec3(0, 1, 0) : glm::vec3(0, 0, -1);
  l.orthonormalize();
  l.size = glm::vec2(2.0f * dist * std::tan(0.5f * radians(0.53f)));  // the sun's angular size
  l.color = color;
  l.intensity = lux / unoccludedIrradianceFactor(l, c, -l.direction);
  return l;
}

Scene loadGltfScene(const std::string& path) {
  Scene s;
  s.path = path;
  GltfExtras x = appendGltf(path, glm::mat4(1.0f), s);
  Bounds3 b = s.bounds();
  for (const GltfLight& g : x.lights) {
    if (g.type == "directional") {
      s.lights.push_back(directionalLight(b, g.direction, g.color, g.intensity));
      continue;
    }
    Light l;  // point, and spot without its cone: penumbra's point lights are isotropic
    l.type = LightType::kPoint;
    l.position = g.position;
    l.direction = g.direction;
    l.color = g.color;
    l.intensity = g.intensity;
    l.orthonormalize();
    s.lights.push_back(l);
  }
  if (s.lights.empty()) s.lights.push_back(defaultLight(b));
  if (x.hasCamera) {
    Camera& c = s.camera;
    c.position = x.cameraPosition;
    c.up = x.cameraUp;
    c.fovY = x.cameraFovY;
    // The target only fixes the view direction; put it level with the bounds' centre.
    glm::vec3 toCentre = b.centre() - c.position;
    float d = glm::dot(toCentre, x.cameraForward);
    if (!(d > 1e-6f * std::max(1.0f, b.diagonal()))) d = std::max(glm::length(toCentre), 1.0f);
    c.target = c.position + d * x.cameraForward;
    s.hasCamera = true;
  } else {
    s.camera = s.framingCamera();
  }
  validateScene(s);
  return s;
}

}  // namespace penumbra::scene
