// Single-sided meshes (glTF's doubleSided false): the camera sees through their back faces in
// the rasteriser and in the ray tracers' camera rays alike, and they cast shadows from both
// sides, for every method.
#include <gtest/gtest.h>

#include <glm/gtc/matrix_transform.hpp>

#include "hard_cases_common.h"
#include "raytrace/embree_scene.h"
#include "raytrace/primary_hits.h"
#include "scene/shapes.h"

namespace penumbra::test {
namespace {

constexpr int kSize = 96;

// A 4 m double-sided ground, a 1 m single-sided square 1 m above it whose front faces down,
// a 0.5 m light 3 m up facing down, and a camera `height` above the origin looking down
// (below the square at height 0.5, looking up when `up`).
scene::Scene squareFacingDown(bool doubleSided, float height, bool up = false) {
  scene::Scene s;
  s.meshes.push_back(groundPlane(4.0f));
  scene::Mesh square = scene::makePlane(1.0f, 1.0f, glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0)) *
                                                        glm::rotate(glm::mat4(1.0f), glm::pi<float>(), glm::vec3(1, 0, 0)));
  square.doubleSided = doubleSided;
  s.meshes.push_back(square);
  s.lights.push_back(downRectLight(0.5f, 3.0f));
  s.camera = hc::cameraAbove(glm::vec3(0.0f), height, 1.5f);
  if (up) s.camera.target = glm::vec3(0.0f, 2.0f, 0.0f);
  return s;
}

// Covered pixels of a positions image (X, Y, Z, A) whose point is on the square (y = 1).
int onSquare(const Image& positions) {
  int n = 0;
  for (int y = 0; y < positions.height(); ++y)
    for (int x = 0; x < positions.width(); ++x) n += positions.at(x, y, 3) > 0.0f && positions.at(x, y, 1) > 0.5f;
  return n;
}

int onSquare(const raytrace::Receivers& r) {
  int n = 0;
  for (size_t k = 0; k < r.pixelCount(); ++k) n += r.covered[k] && r.position[k].y > 0.5f;
  return n;
}

TEST(SingleSided, TheCameraSeesThroughBackFacesInTheRasteriserAndInCameraRays) {
  for (bool doubleSided : {true, false}) {
    const scene::Scene s = squareFacingDown(doubleSided, 4.0f);  // the square's back to the camera
    const hc::Frame f = hc::renderAny(s, hc::settingsFor(shadow::Method::kNone), kSize, kSize);
    const raytrace::Receivers rays = raytrace::primaryHits(raytrace::EmbreeScene(s), s.camera, kSize, kSize);
    // The square spans a third of the 3 m view: about 1000 pixels.
    if (doubleSided) {
      EXPECT_GT(onSquare(f.positions), 900);
      EXPECT_GT(onSquare(rays), 900);
    } else {
      EXPECT_EQ(onSquare(f.positions), 0) << writeDiagnostic("single_sided_gbuffer", f.positions);
      EXPECT_EQ(onSquare(rays), 0);
    }
    // Either way both see the same surfaces, pixel by pixel (an edge pixel may fall either way).
    int differ = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x)
        differ += (f.positions.at(x, y, 1) > 0.5f) != (rays.position[rays.index(x, y)].y > 0.5f);
    EXPECT_LE(differ, 8) << "doubleSided " << doubleSided;
  }
  // From below the square its front faces the camera: seen either way.
  const scene::Scene below = squareFacingDown(false, 0.5f, true);
  const hc::Frame f = hc::renderAny(below, hc::settingsFor(shadow::Method::kNone), kSize, kSize);
  EXPECT_GT(onSquare(f.positions), 1000);
  EXPECT_GT(onSquare(raytrace::primaryHits(raytrace::EmbreeScene(below), below.camera, kSize, kSize)), 1000);
}

TEST(SingleSided, ItsShadowIsCastFromBothSidesByEveryMethod) {
  // The light sees the square's back. On the ground, |x|, |z| < 0.875 is in its umbra (every
  // point of the light is hidden); the test holds |x|, |z| < 0.6 dark and |x| or |z| > 1.4
  // lit, where the camera sees the ground through the culled square.
  const scene::Scene s = squareFacingDown(false, 4.0f);
  for (shadow::Method m : hc::allMethods()) {
    if (m == shadow::Method::kNone) continue;
    const hc::Frame f = hc::renderAny(s, hc::accurateSettings(m, 16), kSize, kSize);
    int dark = 0, lit = 0, bad = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        if (f.positions.at(x, y, 3) == 0.0f) continue;
        const glm::vec2 p(std::abs(f.positions.at(x, y, 0)), std::abs(f.positions.at(x, y, 2)));
        const float att = f.att.at(x, y, 0);
        if (std::max(p.x, p.y) < 0.6f) {
          ++dark;
          bad += att > 0.02f;
        } else if (std::max(p.x, p.y) > 1.4f) {
          ++lit;
          bad += att < 0.98f;
        }
      }
    EXPECT_GT(dark, 1000) << hc::name(m);
    EXPECT_GT(lit, 1000) << hc::name(m);
    EXPECT_EQ(bad, 0) << hc::name(m) << " " << writeDiagnostic(std::string("single_sided_") + hc::name(m), f.att);
  }
}

}  // namespace
}  // namespace penumbra::test
