// An unoccluded plane lit at any angle and any scale gives ATT = 1 exactly (no acne), and
// ATT = 0 behind the light's plane, for every GPU method.
#include <gtest/gtest.h>

#include "../scene/disk_integral.h"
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

namespace penumbra::test {

// The shader's disk irradiance against the double-precision quadrature over the true disk
// (tests/scene/disk_integral.h), not against the CPU's code: pi R within 1e-4 relative of the
// integral at every sampled floor pixel. At 8 and 90 degrees the disk (radius 0.4 m, 3 m from
// the origin) is entirely above the floor's horizon (the closed form, shaders/common.glsl
// diskIrradiance); at 4 degrees it straddles the horizon at every floor point (the exact
// segment, diskSegmentIrradiance), at 0.8 to 5.2 m (2 R to 13 R) from the disk's plane, and,
// with the disk moved to 1.2 m from the origin (its plane then crosses the floor in view),
// from 0 to 3.4 m (the nearest sampled pixel 0.017 R), at scales 1e-3, 1 and 1e4 (measured:
// 3.9e-5 of E at worst, 1.7e-6 of the whole disk's |V|; the clipped 32-gon it replaces was
// 1.6e-3 of E off; the segment with GLSL's own atan, Mesa's polynomial 2e-5 off near 0, 1.1e-3).
struct DiskShadingCase {
  float elevationDeg, distance, scale;
};

class ShadedDiskIrradiance : public ::testing::TestWithParam<DiskShadingCase> {};

TEST_P(ShadedDiskIrradiance, MatchesAnIntegralOverTheTrueDisk) {
  const DiskShadingCase c = GetParam();
  scene::Scene sc = planeUnderTiltedLight(c.elevationDeg, c.scale);
  scene::Light& l = sc.lights[0];
  l.type = scene::LightType::kDisk;
  l.radius = 0.4f * c.scale;
  const float e = radians(c.elevationDeg);
  l.position = c.scale * glm::vec3(c.distance * std::cos(e), c.distance * std::sin(e), 0.5f);
  l.direction = glm::normalize(-l.position);
  l.up = glm::vec3(0.0f, 1.0f, 0.0f);
  ASSERT_TRUE(l.orthonormalize());
  shadow::ShadowSettings st;
  st.method = shadow::Method::kNone;
  RenderResult r = renderMethod(sc, st, 96, 96);
  const glm::dvec3 n(0.0, 1.0, 0.0);
  int tested = 0, straddling = 0, near = 0;
  double worst = 0.0, worstOfV = 0.0, hMin = 1e300;
  for (int y = 1; y < 96; y += 3)
    for (int x = 1; x < 96; x += 3) {
      if (r.positions.at(x, y, 3) == 0.0f) continue;
      const glm::dvec3 p(r.positions.at(x, y, 0), r.positions.at(x, y, 1), r.positions.at(x, y, 2));
      const double h = glm::dot(p - glm::dvec3(l.position), glm::dvec3(l.direction));
      if (!(h > 0.0)) continue;  // behind the light: no light
      const double ref = diskIrradianceIntegral(l, p, n);
      if (!(ref > 0.0)) continue;
      const double gpu = kPi * r.color.at(x, y, 0);
      const bool straddles = scene::diskHorizon(l, p, n) == scene::DiskHorizon::kStraddles;
      const double v = glm::length(scene::diskIrradianceVector(l, p));
      EXPECT_NEAR(gpu, ref, 1e-4 * ref) << "pixel " << x << " " << y << ", " << h / l.radius << " R off the disk's plane";
      worst = std::max(worst, std::abs(gpu - ref) / ref);
      worstOfV = std::max(worstOfV, std::abs(gpu - ref) / v);
      hMin = std::min(hMin, h / l.radius);
      straddling += straddles;
      near += h < 0.1 * l.radius;
      ++tested;
    }
  EXPECT_GT(tested, 300);
  if (c.elevationDeg < 5.0f) {
    EXPECT_EQ(straddling, tested);  // the segment, everywhere
  } else {
    EXPECT_EQ(straddling, 0);  // the closed form, everywhere
  }
  if (c.distance < 2.0f) {
    EXPECT_GT(near, 5);  // some within 0.1 R of the disk's plane
  }
  std::printf("[shading] disk at %g degrees, %g m, scale %g: worst difference from the integral %.3g of E, %.3g of "
              "|V| (%d pixels, %d straddling, %d within 0.1 R of its plane, nearest %.3g R)\n",
              c.elevationDeg, c.distance, c.scale, worst, worstOfV, tested, straddling, near, hMin);
}

INSTANTIATE_TEST_SUITE_P(Elevations, ShadedDiskIrradiance,
                         ::testing::Values(DiskShadingCase{4.0f, 3.0f, 1.0f}, DiskShadingCase{8.0f, 3.0f, 1.0f},
                                           DiskShadingCase{90.0f, 3.0f, 1.0f}, DiskShadingCase{4.0f, 1.2f, 1e-3f},
                                           DiskShadingCase{4.0f, 1.2f, 1.0f}, DiskShadingCase{4.0f, 1.2f, 1e4f}),
                         [](const ::testing::TestParamInfo<DiskShadingCase>& i) {
                           char buf[64];
                           std::snprintf(buf, sizeof buf, "Disk%dDeg_%dcm_scale%g", static_cast<int>(i.param.elevationDeg),
                                         static_cast<int>(std::lround(100.0f * i.param.distance)), i.param.scale);
                           std::string name(buf);
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

}  // namespace penumbra::test
