// Tests for shadow/plan and shadow/shadow_region: only the passes a scene calls for.
#include "shadow/plan.h"

#include <gtest/gtest.h>

#include "scene/shapes.h"
#include "shadow/light_view.h"
#include "shadow/shadow_region.h"

namespace penumbra::shadow {

namespace {

scene::Scene floorAndBox(scene::LightType type, float lightSize = 1.0f) {
  scene::Scene s;
  s.meshes.push_back(scene::makePlane(20.0f, 20.0f));
  s.meshes.push_back(scene::makeBox({1, 1, 1}, glm::translate(glm::mat4(1.0f), {0, 0.5f, 0})));
  scene::Light l;
  l.type = type;
  l.position = {0, 4, 0};
  l.direction = {0, -1, 0};
  l.up = {0, 0, -1};
  l.size = {lightSize, lightSize};
  s.lights.push_back(l);
  return s;
}

}  // namespace

TEST(Plan, AreaLightGetsALam) {
  RenderPlan p = makePlan(floorAndBox(scene::LightType::kRect), ShadowSettings{});
  ASSERT_EQ(p.lights.size(), 1u);
  EXPECT_EQ(p.lights[0].pass, ShadowPass::kLam);
  EXPECT_TRUE(p.runsLamPrecompute());
  EXPECT_EQ(p.samples, 64);
}

TEST(Plan, PointLightGetsOneShadowMapAndNoLam) {
  RenderPlan p = makePlan(floorAndBox(scene::LightType::kPoint), ShadowSettings{});
  EXPECT_EQ(p.lights[0].pass, ShadowPass::kHardMap);
  EXPECT_FALSE(p.runsLamPrecompute());
}

TEST(Plan, ShadowsFalseGetsNoPass) {
  scene::Scene s = floorAndBox(scene::LightType::kRect);
  s.lights[0].shadows = false;
  RenderPlan p = makePlan(s, ShadowSettings{});
  EXPECT_EQ(p.lights[0].pass, ShadowPass::kNone);
  EXPECT_FALSE(p.runsLamPrecompute());
}

TEST(Plan, SecondAreaLightGetsAShadowMap) {
  scene::Scene s = floorAndBox(scene::LightType::kRect);
  s.lights.push_back(s.lights[0]);
  RenderPlan p = makePlan(s, ShadowSettings{});
  EXPECT_EQ(p.lights[1].pass, ShadowPass::kHardMap);
}

TEST(Plan, TinyLightNeedsFewerSamplesUnlessKept) {
  // A 1 mm light 3.5 m above a 1 m box: its penumbrae are far below one texel.
  scene::Scene s = floorAndBox(scene::LightType::kRect, 1e-3f);
  ShadowSettings st;
  st.lightSamples = 256;
  RenderPlan p = makePlan(s, st);
  EXPECT_LT(p.penumbraTexels, 1.0f);
  EXPECT_EQ(p.samples, 1);
  EXPECT_FALSE(p.samplesWhy.empty());
  st.keepSamples = true;
  EXPECT_EQ(makePlan(s, st).samples, 256);
  // A 1 m light's penumbrae span many texels: all 256 samples are kept.
  EXPECT_EQ(makePlan(floorAndBox(scene::LightType::kRect, 1.0f), ShadowSettings{.lightSamples = 256}).samples, 256);
}

TEST(ShadowRegion, FloorOutsideTheCastersShadowIsLeftOut) {
  scene::Scene s = floorAndBox(scene::LightType::kRect);
  Bounds3 r = shadowRegion(s, s.lights[0]);
  // The box (1 m, top at 1 m) under a 1 m light at 4 m shadows at most a few metres of floor,
  // not the whole 20 m floor.
  EXPECT_LT(r.extent().x, 4.0f);
  EXPECT_LT(r.extent().z, 4.0f);
  // The region holds the box and the floor beneath it (y = 0).
  EXPECT_LE(r.lo.y, 0.0f);
  EXPECT_GE(r.hi.y, 1.0f - 1e-6f);
  // Every point of the box's exact shadow footprint lies inside: rays from the light's
  // corners through the box's top corners reach the floor within the region.
  for (glm::vec3 l : s.lights[0].outline())
    for (glm::vec3 c : {glm::vec3(0.5f, 1, 0.5f), glm::vec3(-0.5f, 1, 0.5f), glm::vec3(0.5f, 1, -0.5f)}) {
      glm::vec3 hit = l + (c - l) * (l.y / (l.y - c.y));
      EXPECT_GE(hit.x, r.lo.x - 1e-4f);
      EXPECT_LE(hit.x, r.hi.x + 1e-4f);
      EXPECT_GE(hit.z, r.lo.z - 1e-4f);
      EXPECT_LE(hit.z, r.hi.z + 1e-4f);
    }
}

TEST(ShadowRegion, NoCasterMeansTheWholeScene) {
  scene::Scene s;
  s.meshes.push_back(scene::makePlane(10.0f, 10.0f));
  s.lights.push_back(floorAndBox(scene::LightType::kRect).lights[0]);
  Bounds3 r = shadowRegion(s, s.lights[0]);
  EXPECT_NEAR(r.extent().x, 10.0f, 1e-5f);
}

TEST(LightViews, SampleViewsShareDepthRangeAndWindowSize) {
  scene::Scene s = floorAndBox(scene::LightType::kRect);
  std::vector<glm::vec3> eyes = scene::lightSamples(s.lights[0], 16, 3);
  std::vector<LightView> v = fitLightViews(s.lights[0], eyes, s.bounds(), 256);
  for (const LightView& x : v) {
    EXPECT_EQ(x.nearPlane, v[0].nearPlane);
    EXPECT_EQ(x.farPlane, v[0].farPlane);
    EXPECT_EQ(x.proj[0][0], v[0].proj[0][0]);
    EXPECT_EQ(x.proj[1][1], v[0].proj[1][1]);
    // Every bounds corner in front of the light projects inside each view's window.
    for (int c = 0; c < 8; ++c) {
      Bounds3 b = s.bounds();
      glm::vec3 p((c & 1) ? b.hi.x : b.lo.x, (c & 2) ? b.hi.y : b.lo.y, (c & 4) ? b.hi.z : b.lo.z);
      if (p.y >= 3.99f) continue;
      glm::vec4 clip = x.viewProj * glm::vec4(p, 1.0f);
      EXPECT_LE(std::abs(clip.x / clip.w), 1.0f + 1e-4f);
      EXPECT_LE(std::abs(clip.y / clip.w), 1.0f + 1e-4f);
      float z = clip.z / clip.w;
      EXPECT_GE(z, 0.0f);
      EXPECT_LE(z, 1.0f);
    }
  }
}

}  // namespace penumbra::shadow
