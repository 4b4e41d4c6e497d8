// Hard shadows against the analytic answer: a point light above a square occluder above a
// plane shadows exactly the occluder's projection, up to one pixel at its edge.
#include <gtest/gtest.h>

#include "render_fixture.h"

namespace penumbra::test {

namespace {

// Counts pixels on the ground whose shadow test disagrees with the projection of the
// occluder's top face (y = 1.01) from a light at `lightPos`; disagreements within one pixel
// footprint of the projected edge are tolerated, others counted in `far`. `inside` and
// `outside` count the ground pixels the projection puts more than a footprint inside and
// outside that edge: the pixels `far` judges.
struct Projection {
  int shadowed = 0, lit = 0, far = 0, inside = 0, outside = 0;
};

void checkProjection(const RenderResult& r, const glm::vec3& lightPos, Projection& out) {
  int& shadowed = out.shadowed;
  int& lit = out.lit;
  int& far = out.far;
  const float top = 1.01f;
  const float half = 0.5f * (lightPos.y - 0.0f) / (lightPos.y - top);  // projection scale
  const Image& pos = r.positions;
  for (int y = 1; y + 1 < pos.height(); ++y)
    for (int x = 1; x + 1 < pos.width(); ++x) {
      if (pos.at(x, y, 3) == 0.0f || std::abs(pos.at(x, y, 1)) > 1e-4f) continue;  // ground only
      glm::vec3 p(pos.at(x, y, 0), 0.0f, pos.at(x, y, 2));
      glm::vec3 q(pos.at(x + 1, y, 0), 0.0f, pos.at(x + 1, y, 2));
      float footprint = glm::length(q - p) * 1.5f;
      // Ground point as seen from the light, in the occluder-top's projected square.
      glm::vec2 rel = glm::vec2(p.x - lightPos.x, p.z - lightPos.z);
      bool expected = std::abs(rel.x) < half && std::abs(rel.y) < half;
      bool actual = r.shadow.at(x, y, 0) < 0.5f;
      (actual ? shadowed : lit)++;
      float edge = expected ? std::min(half - std::abs(rel.x), half - std::abs(rel.y))
                            : std::max(std::abs(rel.x) - half, std::abs(rel.y) - half);  // distance to the edge
      if (edge > footprint) ++(expected ? out.inside : out.outside);
      if (expected == actual) continue;
      if (edge > footprint) ++far;
    }
}

scene::Scene occluderScene(scene::LightType type) {
  scene::Scene s;
  s.meshes.push_back(groundPlane(6.0f));
  s.meshes.push_back(squareOccluder(1.0f, 1.0f));
  scene::Light l = downRectLight(1.0f, 3.0f);
  l.type = type;
  s.lights.push_back(l);
  s.camera = topDownCamera(5.0f, 1.2f);
  return s;
}

}  // namespace

TEST(HardShadow, PointLightShadowIsTheOccludersProjection) {
  scene::Scene s = occluderScene(scene::LightType::kPoint);
  shadow::ShadowSettings st;
  st.method = shadow::Method::kLam;  // a point light gets a hard shadow map whatever the method
  st.lamSize = 2048;
  RenderResult r = renderMethod(s, st, 256, 256);
  Projection p;
  checkProjection(r, s.lights[0].position, p);
  EXPECT_GT(p.shadowed, 1000);
  EXPECT_GT(p.lit, 1000);
  EXPECT_GT(p.inside, 1000);   // judged well inside the projected square: dark
  EXPECT_GT(p.outside, 1000);  // judged well outside it: lit
  EXPECT_EQ(p.far, 0) << writeDiagnostic("hard_point", r.shadow);
}

TEST(HardShadow, HardMethodUsesTheAreaLightsCentre) {
  scene::Scene s = occluderScene(scene::LightType::kRect);
  shadow::ShadowSettings st;
  st.method = shadow::Method::kHard;
  st.lamSize = 2048;
  RenderResult r = renderMethod(s, st, 256, 256);
  Projection p;
  checkProjection(r, s.lights[0].position, p);
  EXPECT_GT(p.shadowed, 1000);
  EXPECT_GT(p.lit, 1000);
  EXPECT_GT(p.inside, 1000);
  EXPECT_GT(p.outside, 1000);
  EXPECT_EQ(p.far, 0) << writeDiagnostic("hard_rect", r.shadow);
  // Hard shadows are binary.
  Image factor = r.shadow.channel(0);
  for (float v : factor.data()) ASSERT_TRUE(v == 0.0f || v == 1.0f);
}

TEST(HardShadow, NoShadowsMethodIsOneInFrontOfTheLight) {
  scene::Scene s = occluderScene(scene::LightType::kRect);
  shadow::ShadowSettings st;
  st.method = shadow::Method::kNone;
  RenderResult r = renderMethod(s, st, 64, 64);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      if (r.shadow.at(x, y, 1) > 0.0f) {
        ASSERT_EQ(r.shadow.at(x, y, 0), 1.0f);
      }
}

TEST(HardShadow, LightWithShadowsOffCastsNone) {
  scene::Scene s = occluderScene(scene::LightType::kPoint);
  s.lights[0].shadows = false;
  shadow::ShadowSettings st;
  st.method = shadow::Method::kHard;
  ensureContext();
  render::Renderer r(s);
  r.setSettings(st);
  r.renderFrame(s.camera, 64, 64);
  Image sh = r.readShadow();
  for (int i = 0; i < 64 * 64; ++i)
    if (sh.data()[2 * i + 1] > 0.0f) {
      ASSERT_EQ(sh.data()[2 * i], 1.0f);
    }
  for (const std::string& pass : r.passLog()) EXPECT_NE(pass, "hard_maps");
}

}  // namespace penumbra::test
