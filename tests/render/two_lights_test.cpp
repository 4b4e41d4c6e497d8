// Several area lights: scenes/two_lights.json (the contact scene's disk light and a 1.5 x 0.6 m
// rect light from the side, their shadows overlapping). Every method's attenuation for each
// light against the independent double-precision tracer (tests/raytrace/double_tracer.h), the
// colour against the sum of each light's term computed on the CPU, and the renderer's
// per-light plan: a light brought into view by a camera move is precomputed once, five LAMs
// build progressively within the memory budget, and the plan's memory estimate is the LAM's.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <sstream>

#include "../raytrace/double_tracer.h"
#include "gpu/bindings.h"
#include "hard_cases_common.h"
#include "raytrace/embree_scene.h"
#include "raytrace/light_cells.h"
#include "render/renderer.h"
#include "scene/load.h"
#include "scene/shapes.h"
#include "shadow/plan.h"
#include "shadow/settings_schema.h"

namespace penumbra::test {
namespace {

constexpr int kW = 320, kH = 240, kK = 32;
using shadow::Method;

scene::Scene twoLights() { return scene::loadScene(std::string(PENUMBRA_SOURCE_DIR) + "/scenes/two_lights.json"); }

shadow::ShadowSettings settings(Method m) { return hc::accurateSettings(m, kK); }

// Light l's exact attenuation at the scene's receivers: the double tracer at K x K points.
Image exactAttenuation(const scene::Scene& s, const raytrace::Receivers& recv, int l) {
  raytrace::LightCells cells(s.lights[l], kK, 1);
  return raytrace::testing::referenceAttenuation(raytrace::testing::DoubleTracer(s), s.lights[l], recv,
                                                 cells.points());
}

// The limits each method meets for light 0 alone in the open scenes of this suite (README,
// "Accuracy"): the same for every light here.
double meanLimit(Method m) {
  switch (m) {
    case Method::kRaytrace:
    case Method::kCbrt: return 0.003;
    case Method::kLam:
    case Method::kAccum: return 0.006;
    case Method::kPcss: return 0.03;
    case Method::kHard: return 0.05;
    case Method::kNone: break;
  }
  return 0.0;
}

// Lambert's formula in double: the projected solid angle of the light's outline clipped to
// p's horizon, integral of cos_i cos_l / r^2 dA (scene/light.h's convention). 0 behind the
// light's plane.
double lambertDouble(const scene::Light& light, const glm::dvec3& p, const glm::dvec3& n) {
  if (glm::dot(p - glm::dvec3(light.position), glm::dvec3(light.direction)) <= 0.0) return 0.0;
  std::vector<glm::dvec3> poly, clipped;
  for (const glm::vec3& v : light.outline()) poly.push_back(glm::dvec3(v) - p);
  for (size_t i = 0; i < poly.size(); ++i) {
    const glm::dvec3 a = poly[i], b = poly[(i + 1) % poly.size()];
    const double sa = glm::dot(n, a), sb = glm::dot(n, b);
    if (sa >= 0.0) clipped.push_back(a);
    if ((sa >= 0.0) != (sb >= 0.0)) clipped.push_back(a + (b - a) * (sa / (sa - sb)));
  }
  double sum = 0.0;
  for (size_t i = 0; i < clipped.size(); ++i) {
    const glm::dvec3 a = glm::normalize(clipped[i]), b = glm::normalize(clipped[(i + 1) % clipped.size()]);
    const glm::dvec3 g = glm::cross(a, b);
    const double len = glm::length(g);
    if (len > 0.0) sum += std::acos(std::clamp(glm::dot(a, b), -1.0, 1.0)) * glm::dot(n, g / len);
  }
  return std::abs(0.5 * sum);
}

}  // namespace

// One test, so each light's exact image (the slow part) is traced once.
TEST(TwoLights, EveryMethodMatchesTheExactAttenuationOfEachLight) {
  const scene::Scene s = twoLights();
  ASSERT_EQ(s.lights.size(), 2u);
  const raytrace::EmbreeScene embree(s);
  const raytrace::Receivers recv = hc::cpuReceivers(s, hc::renderAny(s, hc::settingsFor(Method::kNone), kW, kH), embree);
  for (int l = 0; l < 2; ++l) {
    const Image exact = exactAttenuation(s, recv, l);
    int penumbra = 0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) penumbra += exact.at(x, y, 1) > 0.0f && exact.at(x, y, 0) > 0.02f && exact.at(x, y, 0) < 0.98f;
    EXPECT_GT(penumbra, kW * kH / 50) << "light " << l << " casts soft shadows in view";
    for (Method m : hc::allMethods()) {
      const hc::Frame f = hc::renderAny(s, settings(m), kW, kH, l);
      std::string why;
      EXPECT_EQ(hc::countInvalid(f.att, &why), 0) << hc::name(m) << " light " << l << ": " << why;
      const hc::Diff d = hc::diffImages(f.att, exact);
      const hc::Diff pen = hc::diffImages(f.att, exact, [&](int x, int y) {
        const float v = exact.at(x, y, 0);
        return v > 0.02f && v < 0.98f;
      });
      std::ostringstream line;
      line << hc::name(m) << " light " << l << ": mean " << d.mean << ", penumbra " << pen.mean;
      hc::report("two_lights", line.str());
      EXPECT_LE(d.mean, meanLimit(m)) << line.str()
                                      << hc::diagnose("two_lights_" + std::string(hc::name(m)) + "_" + std::to_string(l),
                                                      f.att, exact);
    }
  }
}

// The colour is ambient plus each light's Lambert term times its own shadow factor: on the
// floor (albedo 0.8), against Lambert's formula in double on the CPU times the factor the
// renderer used for that light, within 1/255. For the LAM (one additive shade pass per light)
// and raytrace (a traced factor per light).
TEST(TwoLights, TheColourIsTheSumOfEachLightsTerm) {
  const scene::Scene s = twoLights();
  constexpr float kAlbedo = 0.8f;
  for (Method m : {Method::kLam, Method::kRaytrace, Method::kPcss}) {
    shadow::ShadowSettings st = hc::settingsFor(m);
    st.lightCells = 8;
    const hc::Frame f0 = hc::renderAny(s, st, kW, kH, 0);
    const hc::Frame f1 = hc::renderAny(s, st, kW, kH, 1);
    int tested = 0, shadowed = 0;
    double worst = 0.0;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        if (!hc::onPlaneInterior(f0.positions, x, y, 0.0f, 1e-4f)) continue;
        const glm::vec3 p = hc::positionAt(f0.positions, x, y);
        const double att[2] = {f0.att.at(x, y, 0), f1.att.at(x, y, 0)};
        shadowed += att[0] < 0.99 || att[1] < 0.99;
        for (int c = 0; c < 3; ++c) {
          double expected = kAlbedo * s.ambient[c];
          for (int l = 0; l < 2; ++l) {
            const scene::Light& L = s.lights[l];
            const double e = lambertDouble(L, glm::dvec3(p), {0, 1, 0});
            expected += kAlbedo / M_PI * L.color[c] * L.intensity * e * att[l];
          }
          worst = std::max(worst, std::abs(f0.color.at(x, y, c) - expected));
        }
        ++tested;
      }
    std::ostringstream line;
    line << hc::name(m) << ": " << tested << " floor px (" << shadowed << " shadowed), worst |colour - CPU sum| "
         << worst;
    hc::report("two_lights_colour", line.str());
    EXPECT_GT(tested, kW * kH / 4) << line.str();
    EXPECT_GT(shadowed, tested / 20) << line.str();
    EXPECT_LE(worst, 1.0 / 255.0) << line.str();
  }
}

// A camera move that brings a light's shadow region into view adds its LAM and builds it
// once; turning away and back keeps it.
TEST(MultiLight, ACameraMoveBringsALightIntoViewAndBuildsItsLamOnce) {
  scene::Scene s;
  s.meshes.push_back(scene::makePlane(24.0f, 24.0f));
  s.meshes.push_back(scene::makeBox({1, 1, 1}, glm::translate(glm::mat4(1.0f), {0, 0.5f, 0})));
  s.meshes.push_back(scene::makeBox({1, 1, 1}, glm::translate(glm::mat4(1.0f), {8, 0.5f, 0})));
  scene::Light down;
  down.position = {0, 4, 0};
  scene::Light east;  // facing east at the second box: the first is behind its plane
  east.position = {6, 1, 0};
  east.direction = {1, 0, 0};
  east.up = {0, 1, 0};
  east.size = {0.5f, 0.5f};
  s.lights = {down, east};
  scene::Camera west, eastward;
  west.position = {0, 2, 6};
  west.target = {-1, 0.5f, 0};
  eastward.position = {3, 2, 6};
  eastward.target = {9, 0.5f, 0};
  shadow::ShadowSettings st = hc::settingsFor(Method::kLam);
  st.lightSamples = 16;
  st.lamSize = 128;
  ensureContext();
  render::Renderer r(s);
  r.setSettings(st);
  r.setView(west, 160, 120);
  r.precompute();
  EXPECT_EQ(r.plan().lights[1].pass, shadow::ShadowPass::kNone) << r.plan().lights[1].why;
  EXPECT_EQ(r.lam(1), nullptr);
  ASSERT_NE(r.lam(0), nullptr);
  r.renderFrame(eastward, 160, 120);
  ASSERT_EQ(r.plan().lights[1].pass, shadow::ShadowPass::kLam) << r.plan().lights[1].why;
  const render::Lam* built = r.lam(1);
  ASSERT_NE(built, nullptr);
  EXPECT_EQ(built->stats().viewsDone, 1);  // never shown empty
  EXPECT_FALSE(r.precomputeComplete());
  EXPECT_TRUE(r.precompute());
  EXPECT_TRUE(built->complete());
  r.clearPassLog();
  r.renderFrame(west, 160, 120);
  EXPECT_EQ(r.lam(1), nullptr);
  r.renderFrame(eastward, 160, 120);
  EXPECT_EQ(r.lam(1), built);  // the same LAM, not rebuilt
  for (const std::string& p : r.passLog()) EXPECT_NE(p, "lam_precompute");
  // Light 1's shadow is in the eastward frame: some pixels are dark.
  const Image att = (r.setShadowOutputLight(1), r.renderFrame(eastward, 160, 120), r.readShadow());
  int dark = 0;
  for (int y = 0; y < 120; ++y)
    for (int x = 0; x < 160; ++x) dark += att.at(x, y, 1) > 0.0f && att.at(x, y, 0) < 0.5f;
  EXPECT_GT(dark, 50);
}

// Past MAX_HARD_VIEWS hard-map faces the shade pass reads the views from a storage buffer
// (HARD_VIEWS_SSBO), below it from a uniform block. 100 point lights over a box: each light's
// shadow factor there against the same light alone in the scene (the uniform block's path),
// which has the same shadow map, so the same image, to the bit.
TEST(MultiLight, PastTheUniformBlocksHardViewsEachLightKeepsItsOwnShadow) {
  auto base = [] {
    scene::Scene s;
    s.meshes.push_back(scene::makePlane(8.0f, 8.0f));
    s.meshes.push_back(scene::makeBox({1, 1, 1}, glm::translate(glm::mat4(1.0f), {0, 0.5f, 0})));
    s.camera = hc::cameraAbove({0, 0, 0}, 6.0f, 3.5f);
    return s;
  };
  scene::Scene many = base();
  for (int i = 0; i < 100; ++i) {
    scene::Light l;
    l.type = scene::LightType::kPoint;
    l.position = {-2.7f + 0.6f * (i % 10), 3.0f + 0.05f * (i / 10), -2.7f + 0.6f * (i / 10)};
    many.lights.push_back(l);
  }
  shadow::ShadowSettings st = hc::settingsFor(Method::kHard);
  st.lamSize = 128;
  {
    ensureContext();
    render::Renderer r(many);
    r.setSettings(st);
    r.setView(many.camera, 64, 48);
    r.precompute();
    size_t faces = 0;
    for (const shadow::LightPlan& lp : r.plan().lights) {
      ASSERT_EQ(lp.pass, shadow::ShadowPass::kHardMap) << lp.why;
      faces += lp.faces.size();
    }
    ASSERT_GT(faces, size_t(MAX_HARD_VIEWS)) << "the storage buffer's path";
  }
  for (int l : {0, 37, 99}) {
    scene::Scene one = base();
    one.lights = {many.lights[l]};
    const Image a = hc::renderAny(many, st, 64, 48, l).att, b = hc::renderAny(one, st, 64, 48, 0).att;
    int differ = 0, dark = 0;
    for (int y = 0; y < 48; ++y)
      for (int x = 0; x < 64; ++x) {
        differ += a.at(x, y, 0) != b.at(x, y, 0) || a.at(x, y, 1) != b.at(x, y, 1);
        dark += b.at(x, y, 1) > 0.0f && b.at(x, y, 0) == 0.0f;
      }
    EXPECT_EQ(differ, 0) << "light " << l;
    EXPECT_GT(dark, 20) << "light " << l << ": the box's shadow is in view";
  }
}

// Five area lights: five LAMs within the default budget, built progressively a batch at a
// time with at most one LAM part-built at any moment (the nearest to done goes first).
TEST(MultiLight, FiveLampsBuildProgressivelyNearestToDoneFirst) {
  scene::Scene s = twoLights();
  s.lights.resize(1);
  for (int k = 1; k < 5; ++k) {
    scene::Light l = s.lights[0];
    l.position = {std::cos(1.3f * k) * 1.5f, 2.0f + 0.1f * k, std::sin(1.3f * k) * 1.5f};
    l.intensity = 10.0f * k;
    s.lights.push_back(l);
  }
  shadow::ShadowSettings st = hc::settingsFor(Method::kLam);
  st.lightSamples = 64;
  st.lamSize = 256;
  ensureContext();
  render::Renderer r(s);
  r.setSettings(st);
  r.setView(s.camera, 160, 120);
  int calls = 0;
  while (!r.precompute(32)) {
    ++calls;
    int partial = 0;
    for (int l = 0; l < 5; ++l) {
      const render::Lam* lam = r.lam(l);
      ASSERT_NE(lam, nullptr) << "light " << l << ": " << r.plan().lights[l].why;
      partial += lam->stats().viewsDone > 0 && !lam->complete();
    }
    EXPECT_LE(partial, 1) << "after call " << calls;
    ASSERT_LT(calls, 1000);
  }
  size_t views = 0;
  for (int l = 0; l < 5; ++l) views += r.lam(l)->stats().viewsTotal;
  EXPECT_EQ(calls, static_cast<int>((views + 31) / 32) - 1);
  EXPECT_LE(r.plan().lamBytes, r.plan().lamBudgetBytes);
  r.renderFrame(s.camera, 160, 120);
  EXPECT_TRUE(r.readColor().allFinite());
}

// The plan's estimate of a LAM's memory is what the LAM allocates, for one face and for a
// room's five.
TEST(MultiLight, ThePlansLamMemoryIsTheLams) {
  for (const char* name : {"two_lights", "room"}) {
    const scene::Scene s = scene::loadScene(std::string(PENUMBRA_SOURCE_DIR) + "/scenes/" + name + ".json");
    shadow::ShadowSettings st = hc::settingsFor(Method::kLam);
    st.lamSize = 128;
    ensureContext();
    render::Renderer r(s);
    r.setSettings(st);
    r.precompute(0);
    for (size_t l = 0; l < s.lights.size(); ++l) {
      const render::Lam* lam = r.lam(static_cast<int>(l));
      ASSERT_NE(lam, nullptr) << name << " light " << l;
      const render::LamStats& ls = lam->stats();
      EXPECT_EQ(ls.bytes + ls.scratchBytes + ls.fallbackBytes, r.plan().lights[l].lamBytes) << name << " light " << l;
    }
  }
}

// The renderer invalidates its precompute exactly when a row of the settings table that says
// so changes (every row tried, the per-light rows on light 1), and never for a CPU-only row or
// a camera move.
TEST(MultiLight, EveryPrecomputeSettingInvalidatesAndNoOtherDoes) {
  const scene::Scene s = twoLights();
  ensureContext();
  render::Renderer r(s);
  shadow::ShadowSettings base = hc::settingsFor(Method::kLam);
  base.lightSamples = 4;
  base.lamSize = 64;
  r.setSettings(base);
  r.precompute();
  for (const shadow::SettingSpec& spec : shadow::shadowSettingSpecs()) {
    r.setSettings(base);
    r.precompute();
    ASSERT_TRUE(r.precomputeValid());
    shadow::ShadowSettings changed = base;
    const std::string now = spec.get(base);
    std::string v;
    switch (spec.kind) {
      case shadow::SettingSpec::Kind::kInteger: v = now == "16" ? "17" : "16"; break;
      case shadow::SettingSpec::Kind::kNumber: v = "0.01"; break;
      case shadow::SettingSpec::Kind::kBoolean: v = now == "true" ? "false" : "true"; break;
      case shadow::SettingSpec::Kind::kChoice: v = spec.choices[0] == now ? spec.choices[1] : spec.choices[0]; break;
    }
    if (std::string(spec.name) == "method") v = "accum";  // another GPU method
    shadow::setShadowSetting(changed, spec.name, v);
    r.setSettings(changed);
    EXPECT_EQ(r.precomputeValid(), !spec.precompute) << spec.name << " = " << v;
  }
  for (const shadow::LightSettingSpec& spec : shadow::lightSettingSpecs())
    for (const std::string& v : spec.value.choices) {
      if (v == spec.get(base, 1)) continue;
      r.setSettings(base);
      r.precompute();
      shadow::ShadowSettings changed = base;
      shadow::setLightSetting(changed, 1, spec, v);
      r.setSettings(changed);
      EXPECT_EQ(r.precomputeValid(), !spec.value.precompute) << "light.1." << spec.value.name << " = " << v;
    }
  r.setSettings(base);
  r.precompute();
  scene::Camera moved = s.camera;
  moved.position += glm::vec3(0.3f, 0.1f, -0.2f);
  r.renderFrame(moved, 64, 48);
  EXPECT_TRUE(r.precomputeValid());
}


namespace {
// Light l's shadow factor (Y, A) as `r` renders it from the scene's camera.
Image shadowOf(render::Renderer& r, const scene::Camera& camera, int l) {
  r.setShadowOutputLight(l);
  r.renderFrame(camera, 160, 120);
  return r.readShadow();
}
}  // namespace

// Moving one light restarts that light's precompute only: the other light's LAM (or hard map)
// is the same object, not re-voted or re-rendered, and both lights' shadows then match a
// renderer built with the moved light from scratch.
TEST(MultiLight, MovingOneLightRebuildsOnlyItsOwnPrecompute) {
  scene::Scene s = twoLights();
  ASSERT_EQ(s.lights.size(), 2u);
  shadow::ShadowSettings st = hc::settingsFor(Method::kLam);
  st.lightSamples = 16;
  st.lamSize = 128;
  for (int moved : {0, 1}) {
    for (bool otherHard : {false, true}) {
      SCOPED_TRACE("moved light " + std::to_string(moved) + (otherHard ? ", the other hard" : ""));
      const int other = 1 - moved;
      shadow::ShadowSettings cfg = st;
      if (otherHard) cfg.lightModes[other] = scene::ShadowMode::kHard;
      ensureContext();
      render::Renderer r(s);
      r.setSettings(cfg);
      r.setView(s.camera, 160, 120);
      ASSERT_TRUE(r.precompute());
      ASSERT_EQ(r.plan().lights[moved].pass, shadow::ShadowPass::kLam) << r.plan().lights[moved].why;
      const shadow::ShadowPass otherPass = otherHard ? shadow::ShadowPass::kHardMap : shadow::ShadowPass::kLam;
      ASSERT_EQ(r.plan().lights[other].pass, otherPass) << r.plan().lights[other].why;
      const render::Lam* otherLam = r.lam(other);
      const int otherViews = otherLam ? otherLam->stats().viewsDone : 0;
      const int starts = r.precomputeStarts();

      scene::Light l = s.lights[moved];
      l.position += glm::vec3(0.25f, 0.05f, -0.2f);
      r.clearPassLog();
      r.setLight(moved, l);
      EXPECT_TRUE(r.precomputeValid()) << "moving one light invalidated every light";
      EXPECT_EQ(r.precomputeStarts(), starts + 1);
      ASSERT_NE(r.lam(moved), nullptr);
      EXPECT_EQ(r.lam(moved)->stats().viewsDone, 1);  // restarted, never shown empty
      EXPECT_EQ(r.lam(other), otherLam);
      if (otherLam) {
        EXPECT_EQ(otherLam->stats().viewsDone, otherViews) << "the other LAM was re-voted";
      }
      EXPECT_TRUE(r.precompute());
      if (otherLam) {
        EXPECT_EQ(otherLam->stats().viewsDone, otherViews) << "the other LAM was re-voted";
      }
      for (const std::string& p : r.passLog()) EXPECT_NE(p, "hard_maps") << "the other light's hard map was re-rendered";

      scene::Scene fresh = s;
      fresh.lights[moved] = l;
      render::Renderer ref(fresh);
      ref.setSettings(cfg);
      ref.setView(s.camera, 160, 120);
      ASSERT_TRUE(ref.precompute());
      for (int k : {moved, other}) {
        const Image a = shadowOf(r, s.camera, k), b = shadowOf(ref, s.camera, k);
        double sum = 0.0, worst = 0.0;
        for (int y = 0; y < 120; ++y)
          for (int x = 0; x < 160; ++x) {
            const double d = std::abs(double(a.at(x, y, 0)) - double(b.at(x, y, 0)));
            sum += d;
            worst = std::max(worst, d);
          }
        EXPECT_LT(sum / (160 * 120), 1e-4) << "light " << k << " (max " << worst << ")";
      }
    }
  }
}

}  // namespace penumbra::test
