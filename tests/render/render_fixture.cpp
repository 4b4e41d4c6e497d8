// Render-test set-up.
#include "render_fixture.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

#include "core/error.h"
#include "core/image_io.h"
#include "platform/context.h"
#include "scene/shapes.h"

namespace penumbra::test {

void ensureContext() {
  static std::unique_ptr<platform::Context> context = [] {
    try {
      return platform::createHeadlessContext();
    } catch (const std::exception& e) {
      std::fprintf(stderr, "no headless OpenGL 4.5 context: %s\n", e.what());
      std::abort();
    }
  }();
  context->makeCurrent();
}

scene::Mesh groundPlane(float size, float scale) {
  return scene::makePlane(size * scale, size * scale, glm::mat4(1.0f));
}

scene::Mesh squareOccluder(float side, float height, float thickness, float scale) {
  glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, height * scale, 0.0f));
  return scene::makeBox(glm::vec3(side, thickness, side) * scale, m);
}

scene::Light downRectLight(float side, float height, float scale) {
  scene::Light l;
  l.type = scene::LightType::kRect;
  l.position = glm::vec3(0.0f, height * scale, 0.0f);
  l.direction = glm::vec3(0.0f, -1.0f, 0.0f);
  l.up = glm::vec3(0.0f, 0.0f, -1.0f);
  l.size = glm::vec2(side * scale);
  l.intensity = 1.0f;
  return l;
}

scene::Camera topDownCamera(float height, float halfWidth, float scale) {
  scene::Camera c;
  c.position = glm::vec3(0.0f, height * scale, 0.0f);
  c.target = glm::vec3(0.0f);
  c.up = glm::vec3(0.0f, 0.0f, -1.0f);
  c.fovY = 2.0f * std::atan(halfWidth / height);
  return c;
}

void addCasterBelow(scene::Scene& scene, float s) {
  scene.meshes.push_back(scene::makeBox(glm::vec3(0.4f * s, 0.2f * s, 0.4f * s),
                                        glm::translate(glm::mat4(1.0f), glm::vec3(0.0f, -0.2f * s, 0.0f))));
}

scene::Scene planeUnderTiltedLight(float elevationDeg, float s) {
  scene::Scene sc;
  sc.meshes.push_back(groundPlane(4.0f, s));
  scene::Light l = downRectLight(0.8f, 0.0f, s);
  float e = radians(elevationDeg);
  l.position = s * glm::vec3(3.0f * std::cos(e), 3.0f * std::sin(e), 0.5f);
  l.direction = glm::normalize(-l.position);
  l.up = glm::vec3(0.0f, 1.0f, 0.0f);
  PENUMBRA_CHECK(l.orthonormalize(), "tilted test light");
  sc.lights.push_back(l);
  sc.camera = topDownCamera(6.0f, 2.2f, s);
  addCasterBelow(sc, s);
  return sc;
}

RenderResult renderMethod(const scene::Scene& scene, const shadow::ShadowSettings& s, int width, int height) {
  ensureContext();
  render::Renderer r(scene);
  r.setSettings(s);
  r.renderFrame(scene.camera, width, height);
  return {r.readShadow(), r.readPositions(), r.readColor()};
}

std::string writeDiagnostic(const std::string& name, const Image& image) {
  std::filesystem::path dir = std::filesystem::temp_directory_path() / "penumbra-test-diagnostics";
  std::filesystem::create_directories(dir);
  std::string path = (dir / (name + ".exr")).string();
  writeExr(path, image);
  writePng((dir / (name + ".png")).string(), image, PngEncoding::kLinearGrey);  // channel 0, viewable
  return path;
}

}  // namespace penumbra::test
