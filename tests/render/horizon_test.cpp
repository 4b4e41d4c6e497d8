// A light straddling the receiver's horizon: every method shades an unoccluded floor with the
// light's exact irradiance, where ATT alone (which counts the part below the horizon as
// blocked, while the irradiance already leaves it out) would shade it with E times that part,
// and the sampled methods' ATT is the exact fraction of the light above the horizon.
#include <gtest/gtest.h>

#include "hard_cases_common.h"
#include "scene/light.h"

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

}  // namespace penumbra::test
