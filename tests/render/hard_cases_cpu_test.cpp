// The CPU methods (raytrace, cbrt) on the unoccluded-plane case that unoccluded_test.cpp runs
// for the GPU methods: an unoccluded plane lit at any angle and any scale gives ATT = 1
// exactly in front of the light and 0 exactly behind its plane.
#include <gtest/gtest.h>

#include <cstdio>

#include "hard_cases_common.h"

namespace penumbra::test {

namespace {

struct CpuUnoccludedCase {
  shadow::Method method;
  float elevationDeg;
  float scale;
};

}  // namespace

class HardCpuUnoccluded : public ::testing::TestWithParam<CpuUnoccludedCase> {};

TEST_P(HardCpuUnoccluded, PlaneIsExactlyOneAndZeroBehind) {
  const CpuUnoccludedCase c = GetParam();
  const float s = c.scale;
  scene::Scene sc = planeUnderTiltedLight(c.elevationDeg, s);
  const scene::Light& l = sc.lights[0];
  hc::Frame f = hc::renderAny(sc, hc::settingsFor(c.method), 96, 96);
  std::string why;
  EXPECT_EQ(hc::countInvalid(f.att, &why), 0) << why;
  int front = 0, behind = 0, badFront = 0, badBehind = 0;
  float worst = 1.0f;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x) {
      if (!hc::covered(f.positions, x, y)) continue;
      glm::vec3 p = hc::positionAt(f.positions, x, y);
      float side = glm::dot(p - l.position, l.direction) / s;
      float v = f.att.at(x, y, 0);
      if (side > 1e-3f) {
        ++front;
        badFront += v != 1.0f;
        worst = std::min(worst, v);
      } else if (side < -1e-3f) {
        ++behind;
        badBehind += v != 0.0f;
      }
    }
  char tag[96], line[256];
  std::snprintf(tag, sizeof tag, "cpu_unoccluded_%s_elev%d_scale%g", hc::name(c.method),
                static_cast<int>(c.elevationDeg), c.scale);
  std::snprintf(line, sizeof line, "front %d px, %d not exactly 1 (min %.6f); behind %d px, %d not exactly 0", front,
                badFront, worst, behind, badBehind);
  hc::report(tag, line);
  EXPECT_GT(front, 1000);
  EXPECT_EQ(badFront + badBehind, 0) << hc::diagnose(tag, f.att);
}

namespace {

std::vector<CpuUnoccludedCase> cpuUnoccludedCases() {
  std::vector<CpuUnoccludedCase> out;
  for (shadow::Method m : {shadow::Method::kRaytrace, shadow::Method::kCbrt})
    for (float elev : {8.0f, 30.0f, 75.0f})
      for (float scale : {1e-3f, 1.0f, 1e3f, 1e4f}) out.push_back({m, elev, scale});
  return out;
}

}  // namespace

INSTANTIATE_TEST_SUITE_P(CpuMethods, HardCpuUnoccluded, ::testing::ValuesIn(cpuUnoccludedCases()),
                         [](const ::testing::TestParamInfo<CpuUnoccludedCase>& i) {
                           char buf[96];
                           std::snprintf(buf, sizeof buf, "%s_elev%d_scale%g", hc::name(i.param.method),
                                         static_cast<int>(i.param.elevationDeg), i.param.scale);
                           std::string n(buf);
                           for (char& ch : n)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return n;
                         });

}  // namespace penumbra::test
