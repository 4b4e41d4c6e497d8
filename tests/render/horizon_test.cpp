// A light straddling the receiver's horizon: every method shades an unoccluded floor with the
// light's exact irradiance, where ATT alone (which counts the part below the horizon as
// blocked, while the irradiance already leaves it out) would shade it with E times that part,
// and the sampled methods' ATT is the exact fraction of the light above the horizon.
#include <gtest/gtest.h>

#include "hard_cases_common.h"
#include "scene/light.h"
#include "scene/scene_file.h"
#include "shadow/exact_attenuation.h"

namespace penumbra::test {

namespace {

// A 4 m floor under one light 4 degrees up, 3 m away, tilted to face the origin and rolled
// about its axis by `rollDeg`: a 0.8 m rect or a 0.4 m-radius disk, either cutting every floor point's horizon (y = 0), with about 82%
// of its area above it (scene::areaFractionAboveHorizon). No ambient; a caster hidden below
// the floor.
scene::Scene floorUnderStraddlingLight(scene::LightType type, float rollDeg = 0.0f) {
  scene::Scene sc;
  sc.meshes.push_back(groundPlane(4.0f));
  scene::Light l = downRectLight(0.8f, 0.0f);
  l.type = type;
  l.radius = 0.4f;
  const float e = radians(4.0f);
  l.position = glm::vec3(3.0f * std::cos(e), 3.0f * std::sin(e), 0.3f);
  l.direction = glm::normalize(-l.position);
  l.up = glm::vec3(0.0f, 1.0f, 0.0f);
  EXPECT_TRUE(l.orthonormalize());
  // Rolled about its axis: no edge parallel to the floor (shade.frag's two-uniform form);
  // unrolled, one edge is (its one-uniform form).
  const float roll = radians(rollDeg);
  l.up = std::cos(roll) * l.upOrtho() + std::sin(roll) * l.right();
  EXPECT_TRUE(l.orthonormalize());
  sc.lights.push_back(l);
  sc.ambient = glm::vec3(0.0f);
  sc.camera = topDownCamera(6.0f, 2.0f);
  addCasterBelow(sc);  // so every method runs its shadow pass (no "nothing to shadow" shortcut)
  return sc;
}

}  // namespace

// Per method and light type, the floor's colour over method none's (which is the exact
// irradiance times albedo / pi: ShadePassLightTypes), over the floor pixels the light reaches.
// The sampled methods' factor is the visible share of their samples (or cells) above the
// horizon: 1 on an unoccluded floor, whatever share of the 256 samples lies above it (the
// colour once came out 0.994-1.000 of E by that share's stratification). The
// irradiance-weighted LAM estimates the ratio to E itself, and hard and PCSS test the light's
// centre, which is above the horizon. So the colour is E to float rounding, and the sampled
// methods' ATT is the exact fraction of the light's area above each pixel's horizon (the
// fraction of their samples above it missed it by up to 2%).
TEST(StraddlingLight, EveryMethodShadesAnUnoccludedFloorWithItsIrradiance) {
  const struct {
    scene::LightType type;
    float rollDeg;
    const char* name;
  } lights[] = {{scene::LightType::kRect, 0.0f, "rect"}, {scene::LightType::kRect, 35.0f, "rect rolled 35 deg"},
                {scene::LightType::kDisk, 0.0f, "disk"}};
  for (const auto& light : lights) {
    const scene::Scene sc = floorUnderStraddlingLight(light.type, light.rollDeg);
    const double above = scene::areaFractionAboveHorizon(sc.lights[0], glm::dvec3(0.0), glm::dvec3(0, 1, 0));
    ASSERT_GT(above, 0.7);
    ASSERT_LT(above, 0.9);
    const hc::Frame none = hc::renderAny(sc, hc::settingsFor(shadow::Method::kNone), 64, 64);
    std::vector<std::pair<std::string, shadow::ShadowSettings>> runs;
    for (shadow::Method m : hc::allMethods()) runs.emplace_back(hc::name(m), hc::accurateSettings(m, 16));
    runs.emplace_back("lam weighted", hc::accurateSettings(shadow::Method::kLam, 16));
    runs.back().second.weighting = shadow::LamWeighting::kIrradiance;  // its ratio leaves the horizon out already
    for (auto& run : runs) run.second.lamSize = 256;  // an unoccluded floor: the views' resolution does not matter
    for (const auto& [method, settings] : runs) {
      const hc::Frame f = hc::renderAny(sc, settings, 64, 64);
      const bool sampled = method == "lam" || method == "accum" || method == "raytrace" || method == "cbrt";
      double sum = 0.0, worst = 0.0, worstAtt = 0.0;
      int n = 0;
      for (int y = 0; y < 64; ++y)
        for (int x = 0; x < 64; ++x) {
          const float ref = none.color.at(x, y, 0);
          if (none.positions.at(x, y, 3) == 0.0f || !(ref > 1e-4f)) continue;
          const double ratio = f.color.at(x, y, 0) / ref;
          sum += ratio;
          worst = std::max(worst, std::abs(ratio - 1.0));
          ++n;
          if (!sampled) continue;
          const glm::dvec3 p(f.positions.at(x, y, 0), f.positions.at(x, y, 1), f.positions.at(x, y, 2));
          const double exact = scene::areaFractionAboveHorizon(sc.lights[0], p, glm::dvec3(0, 1, 0));
          worstAtt = std::max(worstAtt, std::abs(f.att.at(x, y, 0) - exact));
        }
      const std::string lightName = light.name;
      ASSERT_GT(n, 2000) << method << " " << lightName;
      std::printf("[horizon] %s %s: mean colour / E %.6f, worst %.6f; worst |ATT - area above| %.6f (area above %.3f)\n",
                  method.c_str(), lightName.c_str(), sum / n, worst, worstAtt, above);
      EXPECT_NEAR(sum / n, 1.0, 1e-4) << method << " " << lightName
                                      << writeDiagnostic("straddling_" + method + "_" + lightName, f.color);
      EXPECT_LE(worst, 1e-3) << method << " " << lightName;
      EXPECT_LE(worstAtt, 1e-4) << method << " " << lightName << writeDiagnostic("straddling_att_" + method + "_" + lightName, f.att);
    }
  }
}

// Occluded where the horizon cuts the light: a 0.8 m panel standing 0.17 m below the floor (not
// on a boundary of its samples' strata, so the share of them above the floor is not its area's),
// facing along it, and a 0.3 m square 0.5 m in front of it, parallel to it and wholly above the
// floor. From a floor point the square's shadow on the panel lies above the point's horizon
// (the floor's plane), so the exact ATT is the fraction of the panel above the floor less the
// square's projection clipped to the panel: areaFractionAboveHorizon + exactAttenuationParallel
// - 1, both exact. This is where the ratio estimator's sampling decides: the visible share of
// the samples above the horizon, times the exact area above it.
TEST(StraddlingLight, AnOccluderParallelToTheLightLeavesTheExactShareAboveTheHorizon) {
  const scene::Scene sc = scene::parseSceneFile(R"({"models": [{"shape": "plane", "size": [6, 6]},
      {"shape": "plane", "size": [0.3, 0.3], "rotation_deg": [0, 0, 90], "translation": [-0.5, 0.3, 0]}],
    "lights": [{"type": "rect", "position": [-1, 0.23, 0], "direction": [1, 0, 0], "up": [0, 1, 0], "size": [0.8, 0.8]}],
    "ambient": [0, 0, 0], "camera": {"position": [0.8, 2.5, 1.5], "target": [0.4, 0, 0], "fov_y_deg": 50}})",
                                                "straddling_occluder.json");
  const scene::Light& light = sc.lights[0];
  const std::vector<glm::vec3> square = {{-0.5f, 0.15f, -0.15f}, {-0.5f, 0.45f, -0.15f}, {-0.5f, 0.45f, 0.15f}, {-0.5f, 0.15f, 0.15f}};
  for (shadow::Method m : {shadow::Method::kLam, shadow::Method::kAccum, shadow::Method::kRaytrace, shadow::Method::kCbrt}) {
    const hc::Frame f = hc::renderAny(sc, hc::accurateSettings(m, 16), 160, 120);
    Image exact(160, 120, {"Y", "A"});
    double sum = 0.0, sumPenumbra = 0.0;
    int n = 0, penumbra = 0;
    for (int y = 0; y < 120; ++y)
      for (int x = 0; x < 160; ++x) {
        const glm::vec3 p(f.positions.at(x, y, 0), f.positions.at(x, y, 1), f.positions.at(x, y, 2));
        // Floor points past the square (not under it: the test's formula needs it between),
        // away from the floor's far edge.
        if (f.positions.at(x, y, 3) == 0.0f || std::abs(p.y) > 1e-4f || p.x < -0.4f || std::abs(p.z) > 2.5f) continue;
        const double e = scene::areaFractionAboveHorizon(light, glm::dvec3(p), glm::dvec3(0, 1, 0)) +
                         shadow::exactAttenuationParallel(light, square, p) - 1.0;
        exact.at(x, y, 0) = static_cast<float>(e);
        exact.at(x, y, 1) = 1.0f;
        const double d = std::abs(f.att.at(x, y, 0) - e);
        sum += d;
        ++n;
        if (e < 0.78) {  // the square's shadow (unoccluded, 0.7875 of the panel is above the floor)
          sumPenumbra += d;
          ++penumbra;
        }
      }
    std::printf("[horizon] occluded, %s: mean |ATT - exact| %.5f over %d px, in the square's shadow %.5f over %d px\n",
                hc::name(m), sum / n, n, sumPenumbra / penumbra, penumbra);
    ASSERT_GT(n, 5000);
    ASSERT_GT(penumbra, 1000);
    // HardExact's bound for the soft methods against the same exact reference.
    EXPECT_LE(sum / n, 0.01) << hc::name(m) << writeDiagnostic(std::string("straddling_occluded_") + hc::name(m), f.att);
    EXPECT_LE(sumPenumbra / penumbra, 0.01) << hc::name(m);
  }
}

}  // namespace penumbra::test
