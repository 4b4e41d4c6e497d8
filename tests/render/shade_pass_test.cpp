// The shade pass compiles the irradiance code of each light type it shades (a point, a rect and
// a disk light in one pass and across soft passes each give their own irradiance), and the
// pipeline's floor frame draws what a frame draws.
#include <gtest/gtest.h>

#include "render_fixture.h"
#include "scene/light.h"

namespace penumbra::test {

namespace {

// The unoccluded plane under three lights of radiance 1 in one primary each: the rect at 30
// degrees (red), a disk of radius 0.4 m at `diskElevationDeg` (green; at 4 degrees it straddles
// every floor point's horizon: diskSegmentIrradiance) and a point light 2 m above (blue).
scene::Scene planeUnderThreeLightTypes(float diskElevationDeg) {
  scene::Scene sc = planeUnderTiltedLight(30.0f, 1.0f);
  sc.lights[0].color = glm::vec3(1.0f, 0.0f, 0.0f);
  scene::Light disk = sc.lights[0];
  disk.type = scene::LightType::kDisk;
  disk.radius = 0.4f;
  const float e = radians(diskElevationDeg);
  disk.position = glm::vec3(-3.0f * std::cos(e), 3.0f * std::sin(e), -0.5f);
  disk.direction = glm::normalize(-disk.position);
  disk.up = glm::vec3(0.0f, 1.0f, 0.0f);
  EXPECT_TRUE(disk.orthonormalize());
  disk.color = glm::vec3(0.0f, 1.0f, 0.0f);
  scene::Light point;
  point.type = scene::LightType::kPoint;
  point.position = glm::vec3(0.3f, 2.0f, 0.2f);
  point.color = glm::vec3(0.0f, 0.0f, 1.0f);
  sc.lights.push_back(disk);
  sc.lights.push_back(point);
  for (scene::Light& l : sc.lights) l.intensity = 1.0f;
  sc.ambient = glm::vec3(0.0f);
  return sc;
}

}  // namespace

// Method none shades all three in one pass; lam gives the rect and the disk a soft pass each
// (the rect's with the point light's shadow map, the disk's added after it). Either way pi times
// each channel is that light's unoccluded irradiance factor on the CPU
// (scene::unoccludedIrradianceFactor), within 1e-4 relative: a light type whose code a pass
// left out would read 0. Under lam the disk is 20 degrees up, wholly above the floor's horizon:
// where a light straddles it, the colour is E times ATT over the light's area above the
// horizon, which equals E only within the 16 samples' stratification (horizon_test.cpp holds
// that with 256).
class ShadePassLightTypes : public ::testing::TestWithParam<shadow::Method> {};

TEST_P(ShadePassLightTypes, EachLightAddsItsOwnIrradiance) {
  const scene::Scene sc = planeUnderThreeLightTypes(GetParam() == shadow::Method::kNone ? 4.0f : 20.0f);
  shadow::ShadowSettings st;
  st.method = GetParam();
  st.lightSamples = 16;
  st.lamSize = 256;
  RenderResult r = renderMethod(sc, st, 96, 96);
  int tested[3] = {0, 0, 0};
  double worst[3] = {0.0, 0.0, 0.0};
  for (int y = 1; y < 96; y += 2)
    for (int x = 1; x < 96; x += 2) {
      if (r.positions.at(x, y, 3) == 0.0f) continue;
      const glm::vec3 p(r.positions.at(x, y, 0), r.positions.at(x, y, 1), r.positions.at(x, y, 2));
      for (int l = 0; l < 3; ++l) {
        const double cpu = scene::unoccludedIrradianceFactor(sc.lights[l], p, glm::vec3(0, 1, 0));
        if (!(cpu > 1e-6)) continue;  // behind the light
        const double gpu = kPi * r.color.at(x, y, l);
        EXPECT_NEAR(gpu, cpu, 1e-4 * cpu) << "light " << l << " at pixel " << x << " " << y;
        worst[l] = std::max(worst[l], std::abs(gpu - cpu) / cpu);
        ++tested[l];
      }
    }
  for (int l = 0; l < 3; ++l) EXPECT_GT(tested[l], 500) << "light " << l;
  std::printf("[shading] %s: worst relative difference rect %.3g, disk %.3g, point %.3g\n",
              shadow::methodName(GetParam()), worst[0], worst[1], worst[2]);
}

INSTANTIATE_TEST_SUITE_P(Methods, ShadePassLightTypes, ::testing::Values(shadow::Method::kNone, shadow::Method::kLam),
                         [](const ::testing::TestParamInfo<shadow::Method>& i) {
                           return std::string(shadow::methodName(i.param));
                         });

// The floor frame (Renderer::renderFloorFrame) draws the frame's geometry into the same
// G-buffer: it covers exactly the pixels a frame covers (its constant position has w = 1), and
// its shade pass covers the whole image.
TEST(FloorFrame, CoversWhatAFrameCovers) {
  ensureContext();
  scene::Scene sc = planeUnderTiltedLight(30.0f, 1.0f);
  sc.camera = topDownCamera(6.0f, 3.0f);  // the 4 m plane and space around it
  render::Renderer r(sc);
  shadow::ShadowSettings st;
  st.method = shadow::Method::kNone;
  r.setSettings(st);
  r.renderFrame(sc.camera, 64, 48);
  const Image frame = r.readPositions();
  r.renderFloorFrame(sc.camera, 64, 48);
  const Image floor = r.readPositions();
  const Image color = r.readColor();
  int covered = 0;
  for (int y = 0; y < 48; ++y)
    for (int x = 0; x < 64; ++x) {
      ASSERT_EQ(floor.at(x, y, 3), frame.at(x, y, 3)) << x << " " << y;
      covered += frame.at(x, y, 3) != 0.0f;
      ASSERT_EQ(color.at(x, y, 3), 1.0f) << x << " " << y;
    }
  EXPECT_GT(covered, 100);
  EXPECT_LT(covered, 64 * 48);
  EXPECT_EQ(r.passLog().back(), "floor");
}

}  // namespace penumbra::test
