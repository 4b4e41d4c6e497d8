// Render-test set-up.
#include "render_fixture.h"

#include <gtest/gtest.h>

#include <filesystem>
#include <memory>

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
