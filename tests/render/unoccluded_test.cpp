// An unoccluded plane lit at any angle and any scale gives ATT = 1 exactly (no acne), and
// ATT = 0 behind the light's plane, for every GPU method.
#include <gtest/gtest.h>

#include "render_fixture.h"
#include "shadow/plan.h"

namespace penumbra::test {

struct UnoccludedCase {
  shadow::Method method;
  float elevationDeg;
  float scale;
};

class Unoccluded : public ::testing::TestWithParam<UnoccludedCase> {};

TEST_P(Unoccluded, PlaneIsExactlyOne) {
  const UnoccludedCase c = GetParam();
  const float s = c.scale;
  scene::Scene sc = planeUnderTiltedLight(c.elevationDeg, s);
  const scene::Light& l = sc.lights[0];
  shadow::ShadowSettings st;
  st.method = c.method;
  st.lightSamples = 16;
  st.lamSize = 256;
  ASSERT_NE(shadow::makePlan(sc, st).lights[0].pass, shadow::ShadowPass::kNone);  // the box below makes it cast
  RenderResult r = renderMethod(sc, st, 96, 96);
  int front = 0, behind = 0, bad = 0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x) {
      if (r.positions.at(x, y, 3) == 0.0f) continue;
      glm::vec3 p(r.positions.at(x, y, 0), r.positions.at(x, y, 1), r.positions.at(x, y, 2));
      float side = glm::dot(p - l.position, l.direction) / s;
      float v = r.shadow.at(x, y, 0);
      ASSERT_TRUE(std::isfinite(v));
      if (side > 1e-3f) {
        ++front;
        bad += v != 1.0f;
      } else if (side < -1e-3f) {
        ++behind;
        bad += v != 0.0f;
      }
    }
  EXPECT_GT(front, 1000);
  EXPECT_EQ(bad, 0) << writeDiagnostic(std::string("unoccluded_") + shadow::methodName(c.method), r.shadow);
}

std::vector<UnoccludedCase> unoccludedCases() {
  std::vector<UnoccludedCase> out;
  for (shadow::Method m : {shadow::Method::kHard, shadow::Method::kPcss, shadow::Method::kLam, shadow::Method::kAccum})
    for (float elev : {8.0f, 30.0f, 75.0f})
      for (float scale : {1e-3f, 1.0f, 1e3f, 1e4f}) out.push_back({m, elev, scale});
  return out;
}

INSTANTIATE_TEST_SUITE_P(AllMethods, Unoccluded, ::testing::ValuesIn(unoccludedCases()),
                         [](const ::testing::TestParamInfo<UnoccludedCase>& i) {
                           char buf[96];
                           std::snprintf(buf, sizeof buf, "%s_elev%d_scale%g", shadow::methodName(i.param.method),
                                         static_cast<int>(i.param.elevationDeg), i.param.scale);
                           std::string n(buf);
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace penumbra::test

namespace penumbra::test {

// The shaded colour itself: with method none, albedo 1 and no ambient, a pixel's red channel
// is E / pi for a light of radiance 1, so pi * R must equal the CPU's exact unoccluded
// irradiance factor (scene::unoccludedIrradianceFactor, Lambert's formula in float on the CPU)
// at the G-buffer's point, for rect and disk lights from grazing to head-on.
struct ShadingCase {
  scene::LightType type;
  float elevationDeg;
};

class ShadedIrradiance : public ::testing::TestWithParam<ShadingCase> {};

TEST_P(ShadedIrradiance, MatchesLambertsFormulaOnTheCpu) {
  const ShadingCase c = GetParam();
  scene::Scene sc = planeUnderTiltedLight(c.elevationDeg, 1.0f);
  scene::Light& l = sc.lights[0];
  if (c.type == scene::LightType::kDisk) {
    l.type = scene::LightType::kDisk;
    l.radius = 0.4f;
  }
  shadow::ShadowSettings st;
  st.method = shadow::Method::kNone;
  RenderResult r = renderMethod(sc, st, 96, 96);
  int tested = 0;
  double worst = 0.0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x) {
      if (r.positions.at(x, y, 3) == 0.0f) continue;
      glm::vec3 p(r.positions.at(x, y, 0), r.positions.at(x, y, 1), r.positions.at(x, y, 2));
      if (glm::dot(p - l.position, l.direction) <= 1e-3f) continue;  // behind the light: no light
      const double cpu = scene::unoccludedIrradianceFactor(l, p, glm::vec3(0, 1, 0));
      const double gpu = kPi * r.color.at(x, y, 0);
      const double rel = std::abs(gpu - cpu) / std::max(cpu, 1e-6);
      worst = std::max(worst, rel);
      ++tested;
    }
  EXPECT_GT(tested, 1000);
  EXPECT_LE(worst, 1e-4) << "largest relative difference of pi R from the CPU's E";
  RecordProperty("worst_relative", std::to_string(worst));
  std::printf("[shading] worst relative difference %g\n", worst);
}

INSTANTIATE_TEST_SUITE_P(LightsAndAngles, ShadedIrradiance,
                         ::testing::Values(ShadingCase{scene::LightType::kRect, 8.0f},
                                           ShadingCase{scene::LightType::kRect, 30.0f},
                                           ShadingCase{scene::LightType::kRect, 90.0f},
                                           ShadingCase{scene::LightType::kDisk, 8.0f},
                                           ShadingCase{scene::LightType::kDisk, 90.0f}),
                         [](const ::testing::TestParamInfo<ShadingCase>& i) {
                           return std::string(i.param.type == scene::LightType::kRect ? "Rect" : "Disk") +
                                  std::to_string(static_cast<int>(i.param.elevationDeg)) + "Deg";
                         });

}  // namespace penumbra::test
