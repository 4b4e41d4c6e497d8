// Tests for shadow/plan and shadow/shadow_region: only the passes a scene calls for, and the
// region against the quadratic test it replaced.
#include "shadow/plan.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <random>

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
  EXPECT_EQ(p.lights[0].samples, 64);
}

TEST(Plan, TheGbufferLineSaysWhichMeshesAreSingleSided) {
  scene::Scene s = floorAndBox(scene::LightType::kRect);
  const ShadowSettings st;
  EXPECT_EQ(formatPlan(makePlan(s, st), s, st).find("back faces culled"), std::string::npos);
  s.meshes[1].doubleSided = false;
  EXPECT_NE(formatPlan(makePlan(s, st), s, st).find("; back faces culled on 1 of 2 meshes (single-sided)\n"),
            std::string::npos);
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

TEST(Plan, EveryAreaLightGetsTheSoftMethod) {
  scene::Scene s = floorAndBox(scene::LightType::kRect);
  s.lights.push_back(s.lights[0]);
  s.lights[1].position = {3, 4, 0};
  for (Method m : {Method::kLam, Method::kAccum, Method::kPcss, Method::kCbrt}) {
    ShadowSettings st;
    st.method = m;
    RenderPlan p = makePlan(s, st);
    EXPECT_EQ(p.lights[1].pass, p.lights[0].pass) << methodName(m);
    EXPECT_NE(p.lights[1].pass, ShadowPass::kHardMap) << methodName(m);
  }
}

TEST(Plan, ModesOverrideTheSceneFileAndTheSettingsOverrideBoth) {
  scene::Scene s = floorAndBox(scene::LightType::kRect);
  s.lights.push_back(s.lights[0]);
  s.lights[1].shadowMode = scene::ShadowMode::kHard;
  ShadowSettings st;
  EXPECT_EQ(makePlan(s, st).lights[1].pass, ShadowPass::kHardMap);
  st.lightModes[1] = scene::ShadowMode::kOff;
  st.lightModes[0] = scene::ShadowMode::kHard;
  RenderPlan p = makePlan(s, st);
  EXPECT_EQ(p.lights[1].pass, ShadowPass::kNone);
  EXPECT_EQ(p.lights[0].pass, ShadowPass::kHardMap);
}

// A camera 6 m south of the box, looking at it.
PlanView viewOf(const scene::Scene& s, glm::vec3 eye, glm::vec3 target, int height = 480) {
  scene::Camera c;
  c.position = eye;
  c.target = target;
  glm::mat4 vp = c.projection(4.0f / 3.0f, 0.1f, 100.0f) * c.view();
  (void)s;
  return planView(c, height * 4 / 3, height, vp);
}

TEST(Plan, ALightWhoseRegionIsOutOfViewGetsNoPass) {
  scene::Scene s = floorAndBox(scene::LightType::kRect);
  // A second light 8 m east, facing east, onto a box 2 m beyond it: the first box is behind
  // its plane, so its region is the second box and its shadow, east of x = 9.5.
  s.meshes.push_back(scene::makeBox({1, 1, 1}, glm::translate(glm::mat4(1.0f), {8, 0.5f, 0})));
  s.lights.push_back(s.lights[0]);
  s.lights[1].position = {6, 1, 0};
  s.lights[1].direction = {1, 0, 0};
  s.lights[1].up = {0, 1, 0};
  s.lights[1].size = {0.5f, 0.5f};
  ASSERT_GT(shadowRegion(s, s.lights[1]).lo.x, 6.0f);
  // The camera looks west at the first box.
  PlanView v = viewOf(s, {0, 2, 6}, {-1, 0.5f, 0});
  RenderPlan p = makePlan(s, ShadowSettings{}, &v);
  EXPECT_EQ(p.lights[0].pass, ShadowPass::kLam);
  EXPECT_EQ(p.lights[1].pass, ShadowPass::kNone) << p.lights[1].why;
  EXPECT_NE(p.lights[1].why.find("outside the camera's view"), std::string::npos);
  EXPECT_FALSE(p.lights[1].lamBytes);
  // Turned east, it has one.
  PlanView east = viewOf(s, {3, 2, 6}, {9, 0.5f, 0});
  EXPECT_EQ(makePlan(s, ShadowSettings{}, &east).lights[1].pass, ShadowPass::kLam);
}

TEST(Plan, ALightWithNothingToShadowGetsNoPass) {
  scene::Scene s;
  s.meshes.push_back(scene::makePlane(10.0f, 10.0f));
  s.lights.push_back(floorAndBox(scene::LightType::kRect).lights[0]);
  RenderPlan p = makePlan(s, ShadowSettings{});
  EXPECT_EQ(p.lights[0].pass, ShadowPass::kNone);
  EXPECT_NE(p.lights[0].why.find("casts a shadow"), std::string::npos);
  EXPECT_FALSE(p.runsLamPrecompute());
}

TEST(Plan, ASubPixelPenumbraGetsAHardMapUnlessTheModeIsSoft) {
  // A 1 cm light 3.5 m over a 1 m box, seen from 60 m at 240 px: the widest penumbra,
  // 1 cm x (4 - 0) / 3 ~ 1.3 cm at 60 m, is about 0.07 px.
  scene::Scene s = floorAndBox(scene::LightType::kRect, 0.01f);
  PlanView far = viewOf(s, {0, 20, 60}, {0, 0.5f, 0}, 240);
  RenderPlan p = makePlan(s, ShadowSettings{}, &far);
  EXPECT_EQ(p.lights[0].pass, ShadowPass::kHardMap) << p.lights[0].why;
  EXPECT_LT(p.lights[0].penumbraPixels, 1.0f);
  // The same from 5 m at 1080 px is several pixels: soft.
  PlanView near = viewOf(s, {0, 2, 5}, {0, 0.5f, 0}, 1080);
  EXPECT_EQ(makePlan(s, ShadowSettings{}, &near).lights[0].pass, ShadowPass::kLam);
  ShadowSettings soft;
  soft.lightModes[0] = scene::ShadowMode::kSoft;
  EXPECT_EQ(makePlan(s, soft, &far).lights[0].pass, ShadowPass::kLam);
}

// Under raytrace and cbrt, every light whose shadows the plan calls hard (a point light, mode
// hard, a penumbra under a pixel) is traced by one ray per pixel to its centre, not looked up
// in a shadow map: the offline methods are the references, and a map's texels miss casters
// thinner than a texel. Its K x K cells are the soft case's.
TEST(Plan, HardShadowsUnderTheOfflineMethodsAreTracedByOneRayToTheCentre) {
  scene::Scene tiny = floorAndBox(scene::LightType::kRect, 0.01f);
  const PlanView far = viewOf(tiny, {0, 20, 60}, {0, 0.5f, 0}, 240);
  ShadowSettings hardMode;
  hardMode.lightModes[0] = scene::ShadowMode::kHard;
  const scene::Scene point = floorAndBox(scene::LightType::kPoint), soft = floorAndBox(scene::LightType::kRect);
  for (Method m : {Method::kRaytrace, Method::kCbrt}) {
    ShadowSettings st;
    st.method = m;
    hardMode.method = m;
    for (const LightPlan& lp : {makePlan(tiny, st, &far).lights[0], makePlan(point, st).lights[0],
                                makePlan(soft, hardMode).lights[0]}) {
      EXPECT_EQ(lp.pass, ShadowPass::kCpu) << methodName(m) << ": " << lp.why;
      EXPECT_TRUE(lp.centreRay) << methodName(m) << ": " << lp.why;
      EXPECT_NE(lp.why.find("one ray per pixel to the light's centre"), std::string::npos) << lp.why;
      EXPECT_TRUE(lp.faces.empty()) << "no shadow map, no depth images";
    }
    const LightPlan area = makePlan(soft, st).lights[0];
    EXPECT_EQ(area.pass, ShadowPass::kCpu);
    EXPECT_FALSE(area.centreRay) << area.why;
  }
  // The GPU methods keep the map.
  EXPECT_EQ(makePlan(tiny, ShadowSettings{}, &far).lights[0].pass, ShadowPass::kHardMap);
  EXPECT_FALSE(makePlan(tiny, ShadowSettings{}, &far).lights[0].centreRay);
}

TEST(Plan, TheBudgetLowersTheLeastImportantLightFirst) {
  scene::Scene s = floorAndBox(scene::LightType::kRect);
  s.lights.push_back(s.lights[0]);
  s.lights.push_back(s.lights[0]);
  s.lights[0].intensity = 4.0f;  // the key light
  s.lights[1].intensity = 1.0f;  // the dimmest: lowered first
  s.lights[2].intensity = 2.0f;
  ShadowSettings st;
  st.lamSize = 1024;
  const size_t one = lamMemoryBytes(1024, st.maxLayers, 1, st.lightSamples);
  // Room for two full LAMs and a bit: exactly one must give way, the dimmest.
  st.lamBudgetMiB = static_cast<int>((2 * one + one / 2) >> 20);
  RenderPlan p = makePlan(s, st);
  EXPECT_EQ(p.lights[0].resolution, 1024);
  EXPECT_EQ(p.lights[2].resolution, 1024);
  EXPECT_EQ(p.lights[1].resolution, 512);
  EXPECT_FALSE(p.lights[1].resolutionWhy.empty());
  EXPECT_LE(p.lamBytes, p.lamBudgetBytes);
  EXPECT_FALSE(p.budgetWhy.empty());
  // A budget too small for anything lowers every LAM to 64^2 and says so.
  st.lamBudgetMiB = 1;
  RenderPlan tiny = makePlan(s, st);
  for (const LightPlan& lp : tiny.lights) EXPECT_EQ(lp.resolution, 64);
  EXPECT_NE(tiny.budgetWhy.find("even at 64"), std::string::npos);
}

// The LAM and accumulation keep the N samples set, however narrow the light's penumbrae in
// texels: the light points' jitter is what resolves a caster thinner than a texel
// (HardThin.AWireThinnerThanATexelKeepsItsShadowAtTheSamplesSet). A 1 mm light 3.5 m above a
// 1 m box, whose penumbrae are far below one texel, once got 1 sample.
TEST(Plan, KeepsTheSamplesSetUnderATinyLight) {
  for (float side : {1e-3f, 0.05f, 1.0f})
    for (Method m : {Method::kLam, Method::kAccum}) {
      ShadowSettings st;
      st.method = m;
      st.lightSamples = 256;
      const LightPlan lp = makePlan(floorAndBox(scene::LightType::kRect, side), st).lights[0];
      EXPECT_EQ(lp.samples, 256) << side << " m, " << methodName(m);
      EXPECT_EQ(lp.pass, m == Method::kLam ? ShadowPass::kLam : ShadowPass::kAccum);
    }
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

// Small casters in a big scene (shadow_region.h: tolerances of each mesh's own size, never of
// the scene's): a 1 cm die on a 10 km ground and a 1 cm coin 1 cm above it both cast, and the
// ground does not; a floor tilted 0.01 degrees that a box pokes through by 20 micrometres adds
// only that sliver of the box, and the region stays the box's.
TEST(ShadowRegion, SmallCastersOnABigGroundCastAndAPiercedFloorAddsOnlyTheSliver) {
  scene::Light light = floorAndBox(scene::LightType::kRect).lights[0];
  light.position = {0.0f, 0.05f, 0.0f};
  light.size = {0.01f, 0.01f};
  for (bool coin : {false, true}) {
    scene::Scene s;
    s.meshes.push_back(scene::makePlane(1e4f, 1e4f));
    s.meshes.push_back(coin ? scene::makePlane(0.01f, 0.01f, glm::translate(glm::mat4(1.0f), {0, 0.01f, 0}))
                            : scene::makeBox({0.01f, 0.01f, 0.01f}, glm::translate(glm::mat4(1.0f), {0, 0.005f, 0})));
    s.lights.push_back(light);
    const LightRegion r = lightRegion(s, light);
    EXPECT_TRUE(r.casters) << (coin ? "coin" : "die");
    EXPECT_LT(r.bounds.extent().x, 1.0f) << (coin ? "coin" : "die") << ": the ground was taken for a caster";
  }
  scene::Scene s;
  s.meshes.push_back(scene::makePlane(10.0f, 10.0f, glm::rotate(glm::mat4(1.0f), glm::radians(0.01f), glm::vec3(1, 0, 1))));
  s.meshes.push_back(scene::makeBox({0.2f, 0.2f, 0.2f}, glm::translate(glm::mat4(1.0f), {0, 0.1f, 0})));
  s.lights.push_back(floorAndBox(scene::LightType::kRect).lights[0]);
  const Bounds3 r = shadowRegion(s, s.lights[0]);
  EXPECT_LT(r.extent().x, 5.0f) << "the tilted floor's whole footprint is in the region";
}

// A panel standing on the floor, part of it below the floor's plane: the floor casts (it hides
// that part from all above it), and the plan says so where it explains the hemicube. Raised
// clear of the floor, the same panel leaves the floor a receiver and gets no such line.
TEST(ShadowRegion, ALightThroughTheFloorMakesItACasterAndThePlanSaysWhy) {
  for (float height : {0.1f, 0.5f}) {
    scene::Scene s = floorAndBox(scene::LightType::kRect, 0.6f);
    s.lights[0].position = {-2.0f, height, 0.0f};
    s.lights[0].direction = {1, 0, 0};
    s.lights[0].up = {0, 1, 0};
    ASSERT_TRUE(s.lights[0].orthonormalize());
    const LightRegion r = lightRegion(s, s.lights[0]);
    const RenderPlan p = makePlan(s, ShadowSettings{});
    ASSERT_EQ(p.lights.size(), 1u);
    const bool named = p.lights[0].facesWhy.find("planar mesh 0 casts: the light reaches through its plane") != std::string::npos;
    if (height < 0.3f) {
      EXPECT_EQ(r.crossedPlanes, std::vector<size_t>{0});
      EXPECT_TRUE(named) << p.lights[0].facesWhy;
    } else {
      EXPECT_TRUE(r.crossedPlanes.empty());
      EXPECT_FALSE(named) << p.lights[0].facesWhy;
    }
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

namespace penumbra::shadow {

namespace {

// The region as first written: every planar mesh tested against every other mesh (quadratic),
// with the same footprints (footprint, tested in tests/raytrace/region_coverage_test.cpp).
// The reference the tree-based shadowRegion must match exactly.
Bounds3 quadraticRegion(const scene::Scene& scene, const scene::Light& light) {
  const Bounds3 all = scene.bounds();
  // Planar and one-sided within 1e-5 of the mesh's own size plus 1e-6 of the magnitudes
  // involved (shadow_region.h).
  auto mag = [](const Bounds3& b) {
    float m = 0.0f;
    for (int a = 0; a < 3; ++a) m = std::max({m, std::abs(b.lo[a]), std::abs(b.hi[a])});
    return m;
  };
  Bounds3 lightBox;
  lightBox.extend(light.position);
  const float rel = 1e-6f, ownRel = 1e-5f, sceneMag = mag(all), lightMag = mag(lightBox);
  std::vector<Bounds3> bounds;
  for (const scene::Mesh& m : scene.meshes) {
    Bounds3 b;
    for (const glm::vec3& p : m.positions) b.extend(p);
    bounds.push_back(b);
  }
  const std::vector<glm::vec3> lightPts = light.hull(16);
  Bounds3 region;
  bool anyCaster = false;
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    if (bounds[i].empty()) continue;
    const scene::Mesh& m = scene.meshes[i];
    const float size = ownRel * bounds[i].diagonal(), tol = size + rel * mag(bounds[i]);
    const float lightTol = size + rel * (mag(bounds[i]) + lightMag), otherTol = rel * (mag(bounds[i]) + sceneMag);
    // Wholly behind a one-sided area light's plane: no light, no shadow.
    float ahead = -kInfinity;
    for (int c = 0; c < 8; ++c)
      ahead = std::max(ahead, glm::dot(light.direction, bounds[i].corner(c)) - glm::dot(light.direction, light.position));
    if (light.isArea() && ahead <= lightTol) continue;
    const Bounds3 shadow = footprint(bounds[i], light.bounds(), all);
    bool planar = false;
    glm::vec3 n, a;
    float d = 0.0f, deviation = 0.0f;
    for (size_t t = 0; t + 2 < m.indices.size() && !planar; t += 3) {
      a = m.positions[m.indices[t]];
      glm::vec3 cr = glm::cross(m.positions[m.indices[t + 1]] - a, m.positions[m.indices[t + 2]] - a);
      if (!(glm::length(cr) > 0.0f)) continue;
      n = cr / glm::length(cr);
      d = glm::dot(n, a);
      for (const glm::vec3& p : m.positions) deviation = std::max(deviation, std::abs(glm::dot(n, p) - d));
      planar = deviation <= tol;
      break;
    }
    if (planar) {
      // The light's side: beyond the vertices' measured deviation plus rounding.
      const float sideTol = deviation + rel * (mag(bounds[i]) + lightMag);
      const float sc = glm::dot(n, light.position) - d, reach = light.extentAlong(n);
      const int lightSide = sc - reach > sideTol ? 1 : sc + reach < -sideTol ? -1 : 0;
      if (lightSide != 0) {
        // Past the plane, within the footprint: every other mesh reaching past it, clipped.
        const glm::vec3 nf = -static_cast<float>(lightSide) * n;
        const float df = -static_cast<float>(lightSide) * d;
        Bounds3 shadowed;
        for (size_t j = 0; j < scene.meshes.size(); ++j) {
          if (j == i || bounds[j].empty()) continue;
          float e = -kInfinity;
          for (int c = 0; c < 8; ++c) e = std::max(e, glm::dot(nf, bounds[j].corner(c)) - df);
          const Bounds3 part = bounds[j].intersected(shadow);
          if (e <= otherTol || part.empty()) continue;
          for (const glm::vec3& p : clipBox(part, {{nf, a}})) shadowed.extend(p);
        }
        if (shadowed.empty()) continue;
        anyCaster = true;
        region.extend(shadowed);
        for (const glm::vec3& r : clipBox(shadowed, {{nf, a}})) {
          const float sr = glm::dot(nf, r - a);
          for (const glm::vec3& l : lightPts) {
            const float sl = glm::dot(nf, l - a);
            if (sl < sr) region.extend(l + (r - l) * (sl / (sl - sr)));
          }
        }
        continue;
      }
    }
    anyCaster = true;
    region.extend(shadow);
  }
  if (!anyCaster) return all;
  return region.intersected(all);
}

glm::mat4 placed(const glm::vec3& t, float tiltDeg = 0.0f, const glm::vec3& axis = {1, 0, 0}) {
  return glm::rotate(glm::translate(glm::mat4(1.0f), t), glm::radians(tiltDeg), axis);
}

}  // namespace

TEST(ShadowRegion, MatchesTheQuadraticTestOnMixedScenes) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int trial = 0; trial < 60; ++trial) {
    scene::Scene s = floorAndBox(trial % 2 ? scene::LightType::kRect : scene::LightType::kPoint);
    s.lights[0].position = {2.0f * u(rng), 4.0f + u(rng), 2.0f * u(rng)};
    int meshes = 5 + trial;
    for (int k = 0; k < meshes; ++k) {
      glm::vec3 at(6.0f * u(rng), 1.5f + 1.5f * u(rng), 6.0f * u(rng));
      switch (k % 5) {
        case 0: s.meshes.push_back(scene::makePlane(1.0f, 1.0f, placed({at.x, 0.0f, at.z}))); break;  // floor tile
        case 3: s.meshes.push_back(scene::makeBox(glm::vec3(0.3f), placed({at.x, 0.1f * u(rng), at.z}))); break;  // sunk
        case 1: s.meshes.push_back(scene::makePlane(1.0f, 1.0f, placed(at))); break;                 // level shelf
        case 2: s.meshes.push_back(scene::makePlane(1.0f, 1.0f, placed(at, 40.0f * u(rng)))); break;  // tilted
        default: s.meshes.push_back(scene::makeBox(glm::vec3(0.3f), placed(at))); break;
      }
    }
    if (trial % 3 == 0) s.meshes.erase(s.meshes.begin() + 1);  // sometimes no box: tiles and shelves only
    Bounds3 want = quadraticRegion(s, s.lights[0]), got = shadowRegion(s, s.lights[0]);
    EXPECT_EQ(got.lo, want.lo) << "trial " << trial;
    EXPECT_EQ(got.hi, want.hi) << "trial " << trial;
  }
}

// 100k floor tiles (one quad, instanced) and 20k stacked shelves: the quadratic test took
// minutes here; the region must come in well under a few seconds and still leave the floor out.
TEST(ShadowRegion, ManyPlanarMeshesAreFast) {
  scene::Scene s = floorAndBox(scene::LightType::kRect);
  s.meshes.erase(s.meshes.begin());  // the tiles are the floor
  for (int i = 0; i < 100'000; ++i)
    s.meshes.push_back(scene::makePlane(0.1f, 0.1f, placed({-15.8f + 0.1f * (i % 317), 0.0f, -15.8f + 0.1f * (i / 317)})));
  // A hang guard, not a benchmark: seconds on the optimized build (the quadratic version took
  // minutes); the unoptimized sanitizer build runs about 5x slower.
#if defined(__SANITIZE_ADDRESS__)
  const double limit = 15.0;
#else
  const double limit = 3.0;
#endif
  auto start = std::chrono::steady_clock::now();
  Bounds3 r = shadowRegion(s, s.lights[0]);
  double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, limit);
  EXPECT_LT(r.extent().x, 4.0f);  // the tiles are receivers only: the region is the box's shadow
  EXPECT_LT(r.extent().z, 4.0f);

  scene::Scene stack = floorAndBox(scene::LightType::kRect);
  for (int i = 0; i < 20'000; ++i)
    stack.meshes.push_back(scene::makePlane(1.0f, 1.0f, placed({0.0f, 1.5f + 1e-4f * i, 0.0f})));
  start = std::chrono::steady_clock::now();
  Bounds3 t = shadowRegion(stack, stack.lights[0]);
  seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  EXPECT_LT(seconds, limit);
  EXPECT_GE(t.hi.y, 1.5f + 1e-4f * 19'999 - 1e-4f);  // shelves below others cast: the top one is in
}

}  // namespace penumbra::shadow
