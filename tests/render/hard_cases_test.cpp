// Hard cases for every shadow method: lam, accum, hard, pcss (GPU) and raytrace, cbrt (CPU,
// from the renderer's G-buffer). Every comparison is against an analytic answer
// (shadow::exactAttenuationParallel, ATT = 1 / 0 by construction) or an independent reference
// (raytrace through the geometry, accumulated shadow maps, the hard shadow), never against
// numbers taken from a method's own earlier output. Each case prints its measured numbers
// ("[hard_cases] ...") and writes diagnostic images on failure.
#include <gtest/gtest.h>

#include <cstdarg>
#include <cstring>

#include "hard_cases_common.h"
#include "shadow/plan.h"
#include "scene/load.h"
#include "scene/scene_file.h"
#include "scene/shapes.h"
#include "shadow/exact_attenuation.h"

namespace penumbra::test {

using hc::Frame;
using shadow::Method;

namespace {

constexpr int kW = 96, kH = 72;

bool isSoft(Method m) { return m != Method::kHard && m != Method::kPcss; }

std::string fmt(const char* f, ...) __attribute__((format(printf, 1, 2)));
std::string fmt(const char* f, ...) {
  char buf[512];
  va_list a;
  va_start(a, f);
  std::vsnprintf(buf, sizeof buf, f, a);
  va_end(a);
  return buf;
}

std::string methodParamName(const ::testing::TestParamInfo<Method>& i) { return hc::name(i.param); }

// Transform whose +y column is the light's direction and x, z its right and up: a makePlane
// under it is parallel to the light.
glm::mat4 parallelToLight(const scene::Light& l, const glm::vec3& centre) {
  glm::mat4 m(1.0f);
  m[0] = glm::vec4(l.right(), 0.0f);
  m[1] = glm::vec4(l.direction, 0.0f);
  m[2] = glm::vec4(l.upOrtho(), 0.0f);
  m[3] = glm::vec4(centre, 1.0f);
  return m;
}

std::vector<glm::vec3> planeCorners(float w, float d, const glm::mat4& m) {
  std::vector<glm::vec3> out;
  for (glm::vec2 c : {glm::vec2(-0.5f, -0.5f), glm::vec2(0.5f, -0.5f), glm::vec2(0.5f, 0.5f), glm::vec2(-0.5f, 0.5f)})
    out.emplace_back(m * glm::vec4(c.x * w, 0.0f, c.y * d, 1.0f));
  return out;
}

// A planar occluder parallel to a rect light over a plane, with the occluder's corners for
// exactAttenuationParallel.
struct ExactSetup {
  scene::Scene scene;
  std::vector<glm::vec3> quad;
};

// Ground 6 x 6 m at y = 0, a 1 x 1 m planar occluder at y = 1, a 1 x 1 m light at y = 3, seen
// from above and to the side; every length times `scale`.
ExactSetup parallelSetup(float scale) {
  ExactSetup e;
  e.scene.meshes.push_back(groundPlane(6.0f, scale));
  glm::mat4 m = glm::scale(glm::translate(glm::mat4(1.0f), glm::vec3(0, scale, 0)), glm::vec3(scale));
  e.scene.meshes.push_back(scene::makePlane(1.0f, 1.0f, m));
  e.quad = planeCorners(1.0f, 1.0f, m);
  e.scene.lights.push_back(downRectLight(1.0f, 3.0f, scale));
  e.scene.camera.position = glm::vec3(1.8f, 4.2f, 2.6f) * scale;
  e.scene.camera.target = glm::vec3(0.0f);
  e.scene.camera.fovY = radians(40.0f);
  return e;
}

// A rect light of side `lightSide` at distance D from the origin and `elevDeg` above the
// ground's horizon (in the xz plane, from -x), aimed at the origin; a square planar occluder
// of side `occSide` parallel to it at `frac` of the way to the origin; ground 8 x 8 m; camera
// straight above camCentre.
ExactSetup grazingSetup(float elevDeg, float D, float lightSide, float frac, float occSide, glm::vec3 camCentre,
                        float camHalf) {
  ExactSetup e;
  e.scene.meshes.push_back(groundPlane(8.0f));
  float el = radians(elevDeg);
  scene::Light l;
  l.type = scene::LightType::kRect;
  l.position = D * glm::vec3(-std::cos(el), std::sin(el), 0.0f);
  l.direction = glm::normalize(-l.position);
  l.up = glm::vec3(0, 1, 0);
  l.size = glm::vec2(lightSide);
  EXPECT_TRUE(l.orthonormalize());
  e.scene.lights.push_back(l);
  glm::mat4 m = parallelToLight(l, (1.0f - frac) * l.position);
  e.scene.meshes.push_back(scene::makePlane(occSide, occSide, m));
  e.quad = planeCorners(occSide, occSide, m);
  e.scene.camera = hc::cameraAbove(camCentre, 3.0f, camHalf);
  return e;
}

struct ExactStats {
  double mean = 0.0, penumbraMean = 0.0;
  int count = 0, penumbraCount = 0;
  int hardMismatch = 0, hardCount = 0;  // umbra / fully lit pixels where ATT disagrees by > 0.5
  int umbraCount = 0, umbraMismatch = 0;  // exact 0, and of those ATT >= 0.5
  int litCount = 0, litMismatch = 0;      // exact 1, and of those ATT <= 0.5
  double unshadowedMean = 0.0;  // mean |1 - exact|: the error of ignoring the shadow altogether
  int deepPenumbra = 0, deepPenumbraSoft = 0;  // exact in [0.2, 0.8]; of those, ATT in (0.02, 0.98)
};

ExactStats againstExact(const Frame& f, const ExactSetup& e, const std::function<bool(int, int)>& use,
                        Image* exactOut) {
  ExactStats s;
  const scene::Light& light = e.scene.lights[0];
  *exactOut = hc::imageOf(f.positions, [&](int x, int y) {
    return shadow::exactAttenuationParallel(light, e.quad, hc::positionAt(f.positions, x, y));
  });
  for (int y = 0; y < f.att.height(); ++y)
    for (int x = 0; x < f.att.width(); ++x) {
      if (!use(x, y)) continue;
      float exact = exactOut->at(x, y, 0);
      double err = std::abs(double(f.att.at(x, y, 0)) - exact);
      s.mean += err;
      s.unshadowedMean += 1.0 - exact;
      ++s.count;
      if (exact >= 0.2f && exact <= 0.8f) {
        ++s.deepPenumbra;
        float v = f.att.at(x, y, 0);
        s.deepPenumbraSoft += v > 0.02f && v < 0.98f;
      }
      if (exact > 0.002f && exact < 0.998f) {
        s.penumbraMean += err;
        ++s.penumbraCount;
      }
      if (exact == 0.0f || exact == 1.0f) {
        ++s.hardCount;
        s.hardMismatch += err > 0.5;
        ++(exact == 0.0f ? s.umbraCount : s.litCount);
        (exact == 0.0f ? s.umbraMismatch : s.litMismatch) += err > 0.5;
      }
    }
  s.mean /= std::max(s.count, 1);
  s.unshadowedMean /= std::max(s.count, 1);
  s.penumbraMean /= std::max(s.penumbraCount, 1);
  return s;
}

// The exact case's settings: N = 256 for lam and accum, K = 16 for raytrace and cbrt.
shadow::ShadowSettings exactSettings(Method m) {
  shadow::ShadowSettings s = hc::settingsFor(m);
  s.lightSamples = 256;
  s.lightCells = 16;
  return s;
}

void expectValid(const Frame& f, const std::string& what) {
  std::string why;
  int bad = hc::countInvalid(f.att, &why);
  EXPECT_EQ(bad, 0) << what << ": outputs not finite in [0, 1]: " << why << " "
                    << hc::diagnose(what + "_invalid", f.att);
}

// Where the light centre's hard shadow of the planar quad falls, by similar triangles: the
// segment from the centre c to p crosses the quad's plane at q = c + (p - c) dc / (dc - dp)
// (dc, dp: signed distances of c and p to that plane), and (s, t) are q's coordinates along the
// quad's two edges in units of their lengths. kInside: q lies in the quad shrunk by `margin`
// on every side (p must be dark); kOutside: p is in front of the light and the segment misses
// the quad grown by `margin` or does not reach its plane (p must be lit); kNear: the band
// around the projected edge, points on the quad's own plane and behind the light (not judged).
enum class CentreShadow { kInside, kOutside, kNear };

CentreShadow centreShadow(const scene::Light& light, const std::vector<glm::vec3>& quad, const glm::vec3& point,
                          double margin) {
  const glm::dvec3 c(light.position), p(point), q0(quad[0]);
  const glm::dvec3 e1 = glm::dvec3(quad[1]) - q0, e2 = glm::dvec3(quad[3]) - q0;
  const glm::dvec3 n = glm::normalize(glm::cross(e1, e2));
  if (glm::dot(p - c, glm::dvec3(light.direction)) <= 0.0) return CentreShadow::kNear;
  const double dc = glm::dot(c - q0, n), dp = glm::dot(p - q0, n);
  if (std::abs(dp) < 1e-3 * glm::length(e1)) return CentreShadow::kNear;  // the occluder itself
  if ((dc > 0.0) == (dp > 0.0)) return CentreShadow::kOutside;           // both on the light's side
  const glm::dvec3 q = c + (p - c) * (dc / (dc - dp));
  const double s = glm::dot(q - q0, e1) / glm::dot(e1, e1), t = glm::dot(q - q0, e2) / glm::dot(e2, e2);
  if (s > margin && s < 1.0 - margin && t > margin && t < 1.0 - margin) return CentreShadow::kInside;
  if (s < -margin || s > 1.0 + margin || t < -margin || t > 1.0 + margin) return CentreShadow::kOutside;
  return CentreShadow::kNear;
}

// The hard method's shadow is the light centre's: against centreShadow with a margin of 5% of
// the occluder's side (for the light-view texels at the shadow's edge; measured, no pixel
// disagrees down to 3% on these scenes), every pixel well inside the projected quad is 0 and
// every pixel well outside it is 1, and there are many of both: a missing or inverted shadow,
// or one shifted or scaled by more than the margin, fails.
void expectCentresHardShadow(const Frame& f, const ExactSetup& e, const std::function<bool(int, int)>& use,
                             const std::string& tag, const Image& exact) {
  const scene::Light& light = e.scene.lights[0];
  int inside = 0, outside = 0, insideLit = 0, outsideDark = 0;
  for (int y = 0; y < f.att.height(); ++y)
    for (int x = 0; x < f.att.width(); ++x) {
      if (!use(x, y)) continue;
      const float v = f.att.at(x, y, 0);
      switch (centreShadow(light, e.quad, hc::positionAt(f.positions, x, y), 0.05)) {
        case CentreShadow::kInside:
          ++inside;
          insideLit += v != 0.0f;
          break;
        case CentreShadow::kOutside:
          ++outside;
          outsideDark += v != 1.0f;
          break;
        case CentreShadow::kNear: break;
      }
    }
  hc::report(tag + "_centre", fmt("well inside the centre's projection %d px, %d not 0; well outside %d px, %d not 1",
                                  inside, insideLit, outside, outsideDark));
  EXPECT_GT(inside, 40) << tag << ": too few pixels in the projected shadow to judge it";
  EXPECT_GT(outside, 400) << tag;
  EXPECT_EQ(insideLit, 0) << tag << ": lit inside the centre's shadow " << hc::diagnose(tag + "_centre", f.att, exact);
  EXPECT_EQ(outsideDark, 0) << tag << ": dark outside the centre's shadow "
                            << hc::diagnose(tag + "_centre", f.att, exact);
}

// Loose sanity bound on the mean error of hard and pcss against the exact answer: strictly
// less than the error of ignoring the shadow (ATT = 1 everywhere, mean |1 - exact|). They are
// approximations: a missing shadow scores exactly that, an inverted one more, but the centre's
// hard shadow under a 2-D penumbra (an occluder whose shadow from p covers only part of the
// light, as on the grazing scenes) legitimately comes close to it. The precise checks follow:
// hard is the centre's shadow (expectCentresHardShadow) and exact in the umbra and the fully
// lit region; pcss is soft, and right in the umbra and the fully lit region too.
double approxBound(const ExactStats& s) { return s.unshadowedMean; }

void expectApproxProperties(Method m, const ExactStats& s, const std::string& tag, const Image& att,
                            const Image& exact) {
  EXPECT_LT(s.mean, approxBound(s)) << tag << " " << hc::diagnose(tag, att, exact);
  // The centre's hard shadow edge lies inside the penumbra, and a parallel planar blocker is
  // PCSS's model case: in the umbra (exact 0) and the fully lit region (exact 1) both are right
  // but for texel quantization at most (ATT within 0.5 of the exact answer), each region
  // counted on its own so that neither can hide the other.
  EXPECT_GT(s.litCount, 400) << tag;
  EXPECT_LE(s.litMismatch, s.litCount / 200) << tag << " " << hc::diagnose(tag + "_lit", att, exact);
  EXPECT_LE(s.umbraMismatch, s.umbraCount / 200) << tag << " " << hc::diagnose(tag + "_umbra", att, exact);
  EXPECT_LE(s.hardMismatch, s.hardCount / 200) << tag << " " << hc::diagnose(tag + "_umbra_lit", att, exact);
  if (m == Method::kPcss) {
    // A single planar blocker parallel to the light is PCSS's own model case (its blocker
    // depth estimate is exact): it must be soft, most of the deep penumbra (exact ATT in
    // [0.2, 0.8]) gets an intermediate value in (0.02, 0.98), not the binary hard answer.
    EXPECT_GT(s.deepPenumbraSoft, s.deepPenumbra / 2) << tag << ": pcss is not soft "
                                                      << hc::diagnose(tag + "_soft", att, exact);
  }
}

}  // namespace

// ---------------------------------------------------------------------------------------
// Exact answer: a planar square occluder parallel to a rect light over a plane.

class HardExact : public ::testing::TestWithParam<Method> {};

TEST_P(HardExact, ParallelOccluderMatchesExactAttenuation) {
  const Method m = GetParam();
  ExactSetup e = parallelSetup(1.0f);
  Frame f = hc::renderAny(e.scene, exactSettings(m), kW, kH);
  expectValid(f, std::string("exact_") + hc::name(m));
  Image exact;
  const auto use = [&](int x, int y) { return hc::awayFromSilhouette(f.positions, x, y, 1e-3f); };
  ExactStats s = againstExact(f, e, use, &exact);
  hc::report(std::string("exact_") + hc::name(m),
             fmt("mean |ATT - exact| = %.5f over %d px (ignoring the shadow: %.5f), penumbra mean = %.5f over %d "
                 "px, umbra mismatches %d of %d, lit mismatches %d of %d, deep-penumbra px with intermediate "
                 "ATT %d of %d",
                 s.mean, s.count, s.unshadowedMean, s.penumbraMean, s.penumbraCount, s.umbraMismatch, s.umbraCount,
                 s.litMismatch, s.litCount, s.deepPenumbraSoft, s.deepPenumbra));
  EXPECT_GT(s.count, 3000);
  EXPECT_GT(s.penumbraCount, 300);
  if (isSoft(m)) {
    EXPECT_LE(s.mean, 0.01) << hc::diagnose(std::string("exact_") + hc::name(m), f.att, exact);
  } else {
    expectApproxProperties(m, s, std::string("exact_") + hc::name(m), f.att, exact);
    if (m == Method::kHard) expectCentresHardShadow(f, e, use, std::string("exact_") + hc::name(m), exact);
  }
}

INSTANTIATE_TEST_SUITE_P(AllMethods, HardExact, ::testing::ValuesIn(hc::allMethods()), methodParamName);

// ---------------------------------------------------------------------------------------
// Scale: the same scene in units scaled by 1e-3 .. 1e4 gives the same ATT image.

class HardScale : public ::testing::TestWithParam<Method> {};

TEST_P(HardScale, SameImageAtEveryScale) {
  const Method m = GetParam();
  ExactSetup base = parallelSetup(1.0f);
  Frame ref = hc::renderAny(base.scene, hc::settingsFor(m), kW, kH);
  expectValid(ref, std::string("scale_") + hc::name(m) + "_1");
  for (float scale : {1e-3f, 1e3f, 1e4f}) {
    ExactSetup e = parallelSetup(scale);
    Frame f = hc::renderAny(e.scene, hc::settingsFor(m), kW, kH);
    std::string tag = fmt("scale_%s_%g", hc::name(m), scale);
    expectValid(f, tag);
    hc::Diff d = hc::diffImages(f.att, ref.att, {}, 0.1f);
    hc::report(tag, fmt("mean |ATT(scale) - ATT(1)| = %.6f, max %.4f, %d of %d px differ by > 0.1", d.mean, d.max,
                        d.over, d.pixels));
    EXPECT_GT(d.pixels, kW * kH / 2);
    EXPECT_LE(d.mean, 0.005) << tag << " " << hc::diagnose(tag, f.att, ref.att);
  }
}

INSTANTIATE_TEST_SUITE_P(AllMethods, HardScale, ::testing::ValuesIn(hc::allMethods()), methodParamName);

// ---------------------------------------------------------------------------------------
// Grazing lights: 10 degrees and 1 degree above the receiver's plane, against the exact answer
// on the ground (the occluder is parallel to the tilted light, so the formula applies).
// Tolerance for the soft methods: 0.02 (twice the head-on case's), since light-view texels
// on the ground stretch like 1 / sin(elevation); hard and pcss: the loose sanity bound.

struct GrazingCase {
  Method method;
  int elevDeg;
};

class HardGrazing : public ::testing::TestWithParam<GrazingCase> {};

ExactSetup grazingFor(int elev) {
  if (elev >= 10) return grazingSetup(10.0f, 3.0f, 0.5f, 0.7f, 0.15f, {0.4f, 0.0f, 0.0f}, 0.5f);
  return grazingSetup(1.0f, 6.0f, 0.12f, 0.5f, 0.08f, {0.5f, 0.0f, 0.0f}, 0.4f);
}

TEST_P(HardGrazing, MatchesExactAttenuationOnTheGround) {
  const GrazingCase c = GetParam();
  ExactSetup e = grazingFor(c.elevDeg);
  Frame f = hc::renderAny(e.scene, exactSettings(c.method), kW, kH);
  std::string tag = fmt("grazing%d_%s", c.elevDeg, hc::name(c.method));
  expectValid(f, tag);
  Image exact;
  const auto use = [&](int x, int y) { return hc::onPlaneInterior(f.positions, x, y, 0.0f, 1e-4f); };
  ExactStats s = againstExact(f, e, use, &exact);
  hc::report(tag, fmt("mean |ATT - exact| = %.5f over %d ground px (ignoring the shadow: %.5f), penumbra mean = "
                      "%.5f over %d px, umbra mismatches %d of %d, lit mismatches %d of %d, deep-penumbra px with "
                      "intermediate ATT %d of %d",
                      s.mean, s.count, s.unshadowedMean, s.penumbraMean, s.penumbraCount, s.umbraMismatch,
                      s.umbraCount, s.litMismatch, s.litCount, s.deepPenumbraSoft, s.deepPenumbra));
  EXPECT_GT(s.count, kW * kH / 2);
  EXPECT_GT(s.penumbraCount, 200);
  if (isSoft(c.method))
    EXPECT_LE(s.mean, 0.02) << hc::diagnose(tag, f.att, exact);
  else
    expectApproxProperties(c.method, s, tag, f.att, exact);
  if (c.method == Method::kHard) expectCentresHardShadow(f, e, use, tag, exact);
}

std::vector<GrazingCase> grazingCases() {
  std::vector<GrazingCase> out;
  for (Method m : hc::allMethods())
    for (int e : {10, 1}) out.push_back({m, e});
  return out;
}

INSTANTIATE_TEST_SUITE_P(AllMethods, HardGrazing, ::testing::ValuesIn(grazingCases()),
                         [](const ::testing::TestParamInfo<GrazingCase>& i) {
                           return std::string(hc::name(i.param.method)) + "_elev" + std::to_string(i.param.elevDeg);
                         });

// A light 1 degree above an unoccluded plane (the whole light above the plane's horizon):
// ATT = 1 exactly everywhere, for every method (no acne at the most grazing angle).
class HardGrazingUnoccluded : public ::testing::TestWithParam<Method> {};

TEST_P(HardGrazingUnoccluded, PlaneIsExactlyOneAtOneDegree) {
  const Method m = GetParam();
  for (float scale : {1.0f, 1e4f}) {
    scene::Scene sc;
    sc.meshes.push_back(groundPlane(4.0f, scale));
    scene::Light l = downRectLight(0.08f, 0.0f, scale);  // bottom edge 1.2 cm above the plane
    float e = radians(1.0f);
    l.position = scale * glm::vec3(3.0f * std::cos(e), 3.0f * std::sin(e), 0.5f);
    l.direction = glm::normalize(-l.position);
    l.up = glm::vec3(0.0f, 1.0f, 0.0f);
    ASSERT_TRUE(l.orthonormalize());
    sc.lights.push_back(l);
    sc.camera = topDownCamera(6.0f, 2.2f, scale);
    addCasterBelow(sc, scale);  // so the method's pass runs: the plane is a caster
    ASSERT_NE(shadow::makePlan(sc, hc::settingsFor(m)).lights[0].pass, shadow::ShadowPass::kNone);
    Frame f = hc::renderAny(sc, hc::settingsFor(m), kW, kH);
    std::string tag = fmt("grazing1_unoccluded_%s_%g", hc::name(m), scale);
    expectValid(f, tag);
    int front = 0, bad = 0;
    float worst = 1.0f;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        if (!hc::covered(f.positions, x, y)) continue;
        ++front;
        float v = f.att.at(x, y, 0);
        bad += v != 1.0f;
        worst = std::min(worst, v);
      }
    hc::report(tag, fmt("%d of %d px not exactly 1 (min %.6f)", bad, front, worst));
    EXPECT_GT(front, 1000);
    EXPECT_EQ(bad, 0) << hc::diagnose(tag, f.att);
  }
}

INSTANTIATE_TEST_SUITE_P(AllMethods, HardGrazingUnoccluded, ::testing::ValuesIn(hc::allMethods()), methodParamName);

// ---------------------------------------------------------------------------------------
// Receivers behind the light: a tilted light inside the scene, an occluder in front of it;
// every point behind the light's (one-sided) plane is exactly 0.

class HardBehind : public ::testing::TestWithParam<Method> {};

TEST_P(HardBehind, PointsBehindTheLightAreExactlyZero) {
  const Method m = GetParam();
  scene::Scene sc;
  sc.meshes.push_back(groundPlane(6.0f));
  sc.meshes.push_back(scene::makeBox({0.3f, 0.3f, 0.3f}, glm::translate(glm::mat4(1.0f), {1.0f, 0.3f, 0.2f})));
  scene::Light l = downRectLight(0.6f, 1.0f);
  l.direction = glm::normalize(glm::vec3(std::cos(radians(30.0f)), -std::sin(radians(30.0f)), 0.0f));
  l.up = glm::vec3(0, 1, 0);
  ASSERT_TRUE(l.orthonormalize());
  sc.lights.push_back(l);
  sc.camera = topDownCamera(5.0f, 2.0f);
  Frame f = hc::renderAny(sc, hc::settingsFor(m), kW, kH);
  std::string tag = std::string("behind_") + hc::name(m);
  expectValid(f, tag);
  int behind = 0, bad = 0, front = 0, lit = 0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      if (!hc::covered(f.positions, x, y)) continue;
      float side = glm::dot(hc::positionAt(f.positions, x, y) - l.position, l.direction);
      float v = f.att.at(x, y, 0);
      if (side < -1e-3f) {
        ++behind;
        bad += v != 0.0f;
      } else if (side > 1e-3f) {
        ++front;
        lit += v > 0.5f;
      }
    }
  hc::report(tag, fmt("%d of %d px behind the light not exactly 0; %d of %d in front lit > 0.5", bad, behind, lit,
                      front));
  EXPECT_GT(behind, 1000);
  EXPECT_GT(lit, 1000);  // the light does light what is in front of it
  EXPECT_EQ(bad, 0) << hc::diagnose(tag, f.att);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, HardBehind, ::testing::ValuesIn(hc::allMethods()), methodParamName);

// ---------------------------------------------------------------------------------------
// An occluder resting on its receiver: a 0.5 m box on the plane, a 1 x 1 m light 2 m above,
// nearly centred over it. Against raytrace K = 16 (mean <= 0.02), and the contact is dark:
// plane points within 1 cm outside the footprint see at most ~48% of the light (the box's
// walls hide the part of the light beyond their planes), so ATT < 0.6 there.

namespace {

scene::Scene boxOnPlane() {
  scene::Scene sc;
  sc.meshes.push_back(groundPlane(6.0f));
  sc.meshes.push_back(scene::makeBox({0.5f, 0.5f, 0.5f}, glm::translate(glm::mat4(1.0f), {0.0f, 0.25f, 0.0f})));
  scene::Light l = downRectLight(1.0f, 2.0f);
  l.position = {0.1f, 2.0f, -0.05f};
  sc.lights.push_back(l);
  sc.camera.position = {1.6f, 2.2f, 1.4f};
  sc.camera.target = {0.0f, 0.1f, 0.0f};
  sc.camera.fovY = radians(45.0f);
  return sc;
}

// Close-up of the +x wall's base (and the +x, +z corner), about 5 mm per pixel.
scene::Camera contactCamera() {
  scene::Camera c;
  c.position = {1.0f, 0.6f, 0.45f};
  c.target = {0.25f, 0.0f, 0.1f};
  c.fovY = radians(20.0f);
  return c;
}

// Distance (metres) from a plane point to the box's 0.5 x 0.5 footprint, 0 inside.
float footprintDistance(const glm::vec3& p) {
  float dx = std::max(std::abs(p.x) - 0.25f, 0.0f), dz = std::max(std::abs(p.z) - 0.25f, 0.0f);
  return std::sqrt(dx * dx + dz * dz);
}

}  // namespace

class HardContact : public ::testing::TestWithParam<Method> {};

TEST_P(HardContact, BoxOnPlaneMatchesRaytraceAndTheContactIsDark) {
  const Method m = GetParam();
  scene::Scene sc = boxOnPlane();
  shadow::ShadowSettings rs = hc::settingsFor(Method::kRaytrace);
  rs.lightCells = 16;
  if (m != Method::kRaytrace) {
    Frame ref = hc::renderAny(sc, rs, kW, kH);
    Frame f = hc::renderAny(sc, hc::settingsFor(m), kW, kH);
    std::string tag = std::string("contact_") + hc::name(m);
    expectValid(f, tag);
    hc::Diff d = hc::diffImages(f.att, ref.att, {}, 0.25f);
    hc::report(tag, fmt("mean |ATT - raytrace K=16| = %.5f over %d px (max %.3f, %d px > 0.25)", d.mean, d.pixels,
                        d.max, d.over));
    EXPECT_GT(d.pixels, kW * kH / 2);
    EXPECT_LE(d.mean, 0.02) << hc::diagnose(tag, f.att, ref.att);
  }
  // The contact region, close up.
  sc.camera = contactCamera();
  shadow::ShadowSettings s = m == Method::kRaytrace ? rs : hc::settingsFor(m);
  Frame f = hc::renderAny(sc, s, kW, kH);
  std::string tag = std::string("contact_close_") + hc::name(m);
  expectValid(f, tag);
  int n = 0, bright = 0;
  float worst = 0.0f;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      if (!hc::covered(f.positions, x, y)) continue;
      glm::vec3 p = hc::positionAt(f.positions, x, y);
      if (std::abs(p.y) > 1e-4f) continue;  // the plane only
      float dist = footprintDistance(p);
      if (dist <= 0.0f || dist > 0.01f) continue;
      ++n;
      float v = f.att.at(x, y, 0);
      worst = std::max(worst, v);
      bright += !(v < 0.6f);
    }
  hc::report(tag, fmt("%d of %d plane px within 1 cm of the footprint have ATT >= 0.6 (max %.4f)", bright, n, worst));
  EXPECT_GT(n, 20);
  EXPECT_EQ(bright, 0) << hc::diagnose(tag, f.att);
}

INSTANTIATE_TEST_SUITE_P(SoftMethods, HardContact,
                         ::testing::Values(Method::kLam, Method::kAccum, Method::kCbrt, Method::kRaytrace),
                         methodParamName);

// ---------------------------------------------------------------------------------------
// Coincident surfaces: two coplanar overlapping quads (the second rotated in the plane, so
// their triangles interpolate depth differently) under an unoccluded light: exactly 1 on
// every pixel of them, no z-fighting shadows.

struct CoincidentCase {
  Method method;
  int elevDeg;
};

class HardCoincident : public ::testing::TestWithParam<CoincidentCase> {};

TEST_P(HardCoincident, CoplanarQuadsAreExactlyOne) {
  const CoincidentCase c = GetParam();
  scene::Scene sc;
  sc.meshes.push_back(groundPlane(3.0f));
  glm::mat4 m = glm::rotate(glm::translate(glm::mat4(1.0f), {0.3f, 0.0f, -0.2f}), radians(30.0f), {0, 1, 0});
  sc.meshes.push_back(scene::makePlane(1.6f, 1.2f, m));
  scene::Light l = downRectLight(0.6f, 0.0f);
  float e = radians(float(c.elevDeg));
  l.position = glm::vec3(3.0f * std::cos(e), 3.0f * std::sin(e), 0.4f);
  l.direction = glm::normalize(-l.position);
  l.up = c.elevDeg == 90 ? glm::vec3(0, 0, -1) : glm::vec3(0, 1, 0);
  ASSERT_TRUE(l.orthonormalize());
  sc.lights.push_back(l);
  sc.camera = topDownCamera(5.0f, 1.6f);
  Frame f = hc::renderAny(sc, hc::settingsFor(c.method), kW, kH);
  std::string tag = fmt("coincident_%s_elev%d", hc::name(c.method), c.elevDeg);
  expectValid(f, tag);
  int n = 0, bad = 0;
  float worst = 1.0f;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      if (!hc::covered(f.positions, x, y)) continue;
      ++n;
      float v = f.att.at(x, y, 0);
      bad += v != 1.0f;
      worst = std::min(worst, v);
    }
  hc::report(tag, fmt("%d of %d px not exactly 1 (min %.6f)", bad, n, worst));
  EXPECT_GT(n, kW * kH / 2);
  EXPECT_EQ(bad, 0) << hc::diagnose(tag, f.att);
}

std::vector<CoincidentCase> coincidentCases() {
  std::vector<CoincidentCase> out;
  for (Method m : hc::allMethods())
    for (int e : {90, 20}) out.push_back({m, e});
  return out;
}

INSTANTIATE_TEST_SUITE_P(AllMethods, HardCoincident, ::testing::ValuesIn(coincidentCases()),
                         [](const ::testing::TestParamInfo<CoincidentCase>& i) {
                           return std::string(hc::name(i.param.method)) + "_elev" + std::to_string(i.param.elevDeg);
                         });

// ---------------------------------------------------------------------------------------
// Depth complexity beyond the LAM's layers: 8 stacked planes (the ground and 7 shrinking
// squares above it, all visible from above); maxLayers 2 and 4 against accum with the same N.
// Documented degradation: surfaces past the last layers read as shadowed; the mean error over
// the image must stay <= 0.05 and every output finite in [0, 1].

class HardDepthComplexity : public ::testing::TestWithParam<int> {};

TEST_P(HardDepthComplexity, LamWithFewLayersStaysCloseToAccum) {
  const int layers = GetParam();
  scene::Scene sc;
  sc.meshes.push_back(groundPlane(6.0f));
  for (int k = 1; k <= 7; ++k)
    sc.meshes.push_back(scene::makePlane(1.6f - 0.2f * k, 1.6f - 0.2f * k,
                                         glm::translate(glm::mat4(1.0f), glm::vec3(0, 0.2f * k, 0))));
  sc.lights.push_back(downRectLight(1.0f, 3.0f));
  sc.camera = topDownCamera(5.0f, 1.0f);
  shadow::ShadowSettings st = hc::settingsFor(Method::kLam);
  st.maxLayers = layers;
  Frame lam = hc::renderAny(sc, st, kW, kH);
  st.method = Method::kAccum;
  Frame acc = hc::renderAny(sc, st, kW, kH);
  std::string tag = fmt("layers%d", layers);
  expectValid(lam, tag + "_lam");
  expectValid(acc, tag + "_accum");
  hc::Diff d = hc::diffImages(lam.att, acc.att, {}, 0.1f);
  // Per plane (by height), the mean error: where the degradation sits.
  std::string perPlane;
  for (int k = 0; k <= 7; ++k) {
    float h = 0.2f * k;
    hc::Diff dk = hc::diffImages(lam.att, acc.att,
                                 [&](int x, int y) { return std::abs(lam.positions.at(x, y, 1) - h) < 1e-3f; });
    perPlane += fmt(" y=%.1f:%.4f(%dpx)", h, dk.mean, dk.pixels);
  }
  hc::report(tag, fmt("mean |lam - accum| = %.5f over %d px, %d px > 0.1, max %.3f; per plane%s", d.mean, d.pixels,
                      d.over, d.max, perPlane.c_str()));
  EXPECT_GT(d.pixels, kW * kH / 2);
  EXPECT_LE(d.mean, 0.05) << hc::diagnose(tag, lam.att, acc.att);
}

INSTANTIATE_TEST_SUITE_P(MaxLayers, HardDepthComplexity, ::testing::Values(2, 4));

// ---------------------------------------------------------------------------------------
// Thin occluders: a tilted leaf (0.3 x 0.002 x 0.2 m box) and a wire (1 cm x 1 cm x 1.5 m
// box), against raytrace K = 16: mean <= 0.02; the wire's shadow exists (ground pixels below
// it with ATT < 0.9: it hides ~27% of the light from there).

struct ThinCase {
  Method method;
  bool wire;
};

class HardThin : public ::testing::TestWithParam<ThinCase> {};

TEST_P(HardThin, ThinOccludersMatchRaytrace) {
  const ThinCase c = GetParam();
  scene::Scene sc;
  sc.meshes.push_back(groundPlane(4.0f));
  if (c.wire) {
    sc.meshes.push_back(scene::makeBox({0.01f, 0.01f, 1.5f}, glm::translate(glm::mat4(1.0f), {0.0f, 0.25f, 0.0f})));
  } else {
    glm::mat4 m = glm::translate(glm::mat4(1.0f), {0.0f, 0.5f, 0.0f});
    m = glm::rotate(m, radians(20.0f), {0, 0, 1});
    m = glm::rotate(m, radians(30.0f), {1, 0, 0});
    sc.meshes.push_back(scene::makeBox({0.3f, 0.002f, 0.2f}, m));
  }
  sc.lights.push_back(downRectLight(0.3f, 2.0f));
  sc.camera = topDownCamera(3.0f, 0.8f);
  shadow::ShadowSettings rs = hc::settingsFor(Method::kRaytrace);
  rs.lightCells = 16;
  Frame ref = hc::renderAny(sc, rs, kW, kH);
  Frame f = c.method == Method::kRaytrace ? ref : hc::renderAny(sc, hc::settingsFor(c.method), kW, kH);
  std::string tag = fmt("%s_%s", c.wire ? "wire" : "leaf", hc::name(c.method));
  expectValid(f, tag);
  if (c.method != Method::kRaytrace) {
    hc::Diff d = hc::diffImages(f.att, ref.att, {}, 0.25f);
    hc::Diff ds = hc::diffImages(f.att, ref.att, [&](int x, int y) { return ref.att.at(x, y, 0) < 0.999f; });
    hc::report(tag, fmt("mean |ATT - raytrace K=16| = %.5f over %d px (max %.3f, %d px > 0.25); over the %d shadowed "
                        "px: %.4f",
                        d.mean, d.pixels, d.max, d.over, ds.pixels, ds.mean));
    EXPECT_LE(d.mean, 0.02) << hc::diagnose(tag, f.att, ref.att);
  }
  if (c.wire) {
    int below = 0, dark = 0;
    float darkest = 1.0f;
    for (int y = 0; y < kH; ++y)
      for (int x = 0; x < kW; ++x) {
        if (!hc::covered(f.positions, x, y)) continue;
        glm::vec3 p = hc::positionAt(f.positions, x, y);
        if (std::abs(p.y) > 1e-4f || std::abs(p.x) > 0.05f || std::abs(p.z) > 0.7f) continue;
        ++below;
        float v = f.att.at(x, y, 0);
        dark += v < 0.9f;
        darkest = std::min(darkest, v);
      }
    hc::report(tag + "_shadow", fmt("%d of %d ground px below the wire have ATT < 0.9 (min %.4f)", dark, below,
                                    darkest));
    EXPECT_GT(below, 50);
    EXPECT_GT(dark, 10) << "the wire casts no shadow " << hc::diagnose(tag + "_shadow", f.att, ref.att);
  }
}

std::vector<ThinCase> thinCases() {
  std::vector<ThinCase> out;
  for (Method m : {Method::kLam, Method::kAccum, Method::kCbrt, Method::kRaytrace})
    for (bool w : {false, true}) out.push_back({m, w});
  return out;
}

INSTANTIATE_TEST_SUITE_P(SoftMethods, HardThin, ::testing::ValuesIn(thinCases()),
                         [](const ::testing::TestParamInfo<ThinCase>& i) {
                           return std::string(hc::name(i.param.method)) + (i.param.wire ? "_wire" : "_leaf");
                         });

// A 3 mm wire 1 m over a 1 km ground (docs/findings/wire_1km.json): at 512^2 its light views'
// texels are 9 mm wide at the wire, so one view rasterizes it or not by where its texel
// centres fall. Under the 5 cm light the LAM and accumulation resolve it by the jitter of
// their N = 64 light points; the plan once cut N to ceil(w)^2 = 9 for penumbrae w = 2.8 texels
// wide, and the shadow came out in bands of ninths: 0.0555 (lam) and 0.0556 (accum) off
// raytrace over the shadowed pixels, against 0.0069 and 0.0078 with the 64 samples (320 x 180).
TEST(HardThin, AWireThinnerThanATexelKeepsItsShadowAtTheSamplesSet) {
  const scene::Scene s = scene::loadScene(std::string(PENUMBRA_SOURCE_DIR) + "/docs/findings/wire_1km.json");
  constexpr int w = 320, h = 180;
  shadow::ShadowSettings rs = hc::settingsFor(Method::kRaytrace);
  rs.lightCells = 16;
  const Frame ref = hc::renderAny(s, rs, w, h);
  auto shadowed = [&](int x, int y) { return ref.att.at(x, y, 0) < 0.999f; };
  for (Method m : {Method::kLam, Method::kAccum}) {
    const shadow::ShadowSettings st = hc::settingsFor(m);  // N = 64, 512^2: the defaults
    ASSERT_EQ(shadow::makePlan(s, st).lights[0].samples, 64);
    const Frame f = hc::renderAny(s, st, w, h);
    const std::string tag = fmt("wire_1km_%s", hc::name(m));
    expectValid(f, tag);
    const hc::Diff d = hc::diffImages(f.att, ref.att, shadowed);
    hc::report(tag, fmt("mean |ATT - raytrace K=16| over the %d shadowed px: %.4f", d.pixels, d.mean));
    EXPECT_GT(d.pixels, 300) << "the wire casts no shadow in the reference";
    EXPECT_LE(d.mean, 0.02) << tag << hc::diagnose(tag, f.att, ref.att);
  }
}

// A 3 mm wire, diagonal in plan, under a point light 2 m above it, seen from 0.4 m: raytrace and
// cbrt trace a light with hard shadows by one ray per pixel to its centre (the plan's
// centreRay), so every ground pixel's ATT is the exact visibility of the point past the wire's
// box, computed here in double precision (pixels whose ray passes within 10 um of the box's
// surface are skipped). They once looked such a light up in the `hard` method's shadow map,
// whose texels (about 4 mm at the wire) put 482 of these pixels on the wrong side (reported, not held:
// that is the map's resolution).
TEST(HardThin, UnderAPointLightTheOfflineMethodsTraceAWireThinnerThanATexel) {
  const double t = 0.003;  // the wire's thickness, metres
  const scene::Scene s = scene::parseSceneFile(R"({"models": [{"shape": "plane", "size": [1000, 1000]},
      {"shape": "box", "size": [3, 0.003, 0.003], "rotation_deg": [0, 45, 0], "translation": [0, 1, 0]}],
    "lights": [{"type": "point", "position": [0, 3, 0], "intensity": 30}],
    "camera": {"position": [0, 0.3, 0.3], "target": [0, 0, 0], "fov_y_deg": 45}})", "wire_point.json");
  // The box in its own frame: turned 45 degrees about y, so that its bounds from the light are
  // square and a texel spans the wire's width at 512^2.
  const glm::dmat4 toBox = glm::inverse(glm::rotate(glm::translate(glm::dmat4(1.0), {0.0, 1.0, 0.0}),
                                                    glm::radians(45.0), glm::dvec3(0.0, 1.0, 0.0)));
  const glm::dvec3 light = glm::dvec3(toBox * glm::dvec4(0.0, 3.0, 0.0, 1.0)), lo(-1.5, -t / 2, -t / 2), hi(1.5, t / 2, t / 2);
  // Whether the segment from p to the light crosses the box grown by g on every side.
  auto blocked = [&](const glm::dvec3& world, double g) {
    const glm::dvec3 p = glm::dvec3(toBox * glm::dvec4(world, 1.0)), centre = light;
    double t0 = 0.0, t1 = 1.0;
    for (int a = 0; a < 3; ++a) {
      const double d = centre[a] - p[a], l = lo[a] - g - p[a], u = hi[a] + g - p[a];
      if (d == 0.0) {
        if (l > 0.0 || u < 0.0) return false;
        continue;
      }
      t0 = std::max(t0, std::min(l / d, u / d));
      t1 = std::min(t1, std::max(l / d, u / d));
    }
    return t0 < t1;
  };
  constexpr int w = 320, h = 181;
  for (Method m : {Method::kRaytrace, Method::kCbrt, Method::kHard}) {
    const shadow::ShadowSettings st = hc::settingsFor(m);
    const shadow::LightPlan lp = shadow::makePlan(s, st).lights[0];
    if (m != Method::kHard) {
      EXPECT_TRUE(lp.centreRay) << lp.why;
    }
    const Frame f = hc::renderAny(s, st, w, h);
    const std::string tag = fmt("wire_point_%s", hc::name(m));
    expectValid(f, tag);
    int ground = 0, dark = 0, wrong = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (!hc::covered(f.positions, x, y)) continue;
        const glm::dvec3 p(hc::positionAt(f.positions, x, y));
        if (std::abs(p.y) > 1e-4) continue;  // not the ground
        const bool in = blocked(p, -1e-5), out = blocked(p, 1e-5);
        if (in != out) continue;  // within 10 um of the box's surface
        ++ground;
        dark += in;
        wrong += std::abs(f.att.at(x, y, 0) - (in ? 0.0f : 1.0f)) > 1e-6f;
      }
    hc::report(tag, fmt("%d ground px, %d in the wire's shadow, %d off the exact visibility", ground, dark, wrong));
    EXPECT_GT(ground, w * h / 2);
    EXPECT_GT(dark, 300) << "no pixel under the wire";
    if (m != Method::kHard) {
      EXPECT_EQ(wrong, 0) << tag;
    }
  }
}

// The `hard` method's shadow maps against the exact hard shadow: raytrace with the light in mode
// hard traces one ray per pixel to its centre (Embree, the scene's own triangles), so on real
// scenes (the engine, a room's hemicube faces, 20 km out, a light 2 degrees up, a 100 m light)
// the maps may differ from it only where a texel straddles a shadow's edge. Measured at
// 320 x 181 (mismatched pixels, |ATT difference| > 0.5, of the covered): 0.39% on default,
// 0.10% on graze_close_2, 0.17% on huge_light_close, 0.07% on room, 0.02-0.11% elsewhere.
TEST(HardMap, OnRealScenesItDiffersFromTheTracedCentreOnlyAtTexelEdges) {
  constexpr int w = 320, h = 181;
  for (const std::string name : {"scenes/boxes", "scenes/contact", "scenes/default", "scenes/room", "scenes/textured",
                                 "scenes/hard/cube-20km-out", "docs/findings/graze_close_2",
                                 "docs/findings/huge_light_close"}) {
    const scene::Scene s = scene::loadScene(std::string(PENUMBRA_SOURCE_DIR) + "/" + name + ".json");
    shadow::ShadowSettings exact = hc::settingsFor(Method::kRaytrace), map = hc::settingsFor(Method::kHard);
    exact.lightModes[0] = map.lightModes[0] = scene::ShadowMode::kHard;
    ASSERT_TRUE(shadow::makePlan(s, exact).lights[0].centreRay) << name;
    const Frame ref = hc::renderAny(s, exact, w, h), f = hc::renderAny(s, map, w, h);
    expectValid(f, name);
    int covered = 0, off = 0, dark = 0;
    for (int y = 0; y < h; ++y)
      for (int x = 0; x < w; ++x) {
        if (!hc::covered(ref.positions, x, y)) continue;
        ++covered;
        dark += ref.att.at(x, y, 0) < 0.5f;
        off += std::abs(f.att.at(x, y, 0) - ref.att.at(x, y, 0)) > 0.5f;
      }
    const double fraction = double(off) / covered;
    hc::report("hard_map", fmt("%s: %d of %d covered px off the traced centre (%.2f%%), %d in its shadow", name.c_str(),
                               off, covered, 100.0 * fraction, dark));
    EXPECT_GT(dark, 100) << name;
    EXPECT_LE(fraction, 0.006) << name << hc::diagnose("hard_map_" + name.substr(name.rfind('/') + 1), f.att, ref.att);
  }
}

// ---------------------------------------------------------------------------------------
// Degenerate lights. A zero-size rect light (size {0, 0}, built in C++: files reject it) is a
// point: every method gives exactly the hard shadow (mismatch: |ATT - hard| > 1e-3, allowed on
// < 0.5% of the pixels, at shadow edges). lightSamples N = 1 is the light's centre: lam and
// accum give the centre's hard shadow under a full-size light.

namespace {

constexpr float kMismatch = 1e-3f;

scene::Scene degenerateScene(float lightSide) {
  scene::Scene sc;
  sc.meshes.push_back(groundPlane(6.0f));
  sc.meshes.push_back(squareOccluder(0.6f, 1.0f));
  sc.meshes.push_back(scene::makeBox({0.3f, 0.3f, 0.3f}, glm::translate(glm::mat4(1.0f), {0.9f, 0.15f, -0.4f})));
  scene::Light l = downRectLight(lightSide, 3.0f);
  l.position = {0.2f, 3.0f, 0.1f};
  l.size = glm::vec2(lightSide);
  sc.lights.push_back(l);
  // Oblique, so the occluder does not hide its own shadow.
  sc.camera.position = {1.2f, 4.0f, 2.2f};
  sc.camera.target = {0.0f, 0.0f, 0.0f};
  sc.camera.fovY = radians(40.0f);
  return sc;
}

}  // namespace

class HardZeroSizeLight : public ::testing::TestWithParam<Method> {};

TEST_P(HardZeroSizeLight, IsExactlyTheHardShadow) {
  const Method m = GetParam();
  scene::Scene sc = degenerateScene(0.0f);
  ASSERT_EQ(sc.lights[0].size, glm::vec2(0.0f));
  Frame hard = hc::renderAny(sc, hc::settingsFor(Method::kHard), kW, kH);
  Frame f = hc::renderAny(sc, hc::settingsFor(m), kW, kH);
  std::string tag = std::string("zero_size_") + hc::name(m);
  expectValid(hard, tag + "_hard");
  expectValid(f, tag);
  hc::Diff d = hc::diffImages(f.att, hard.att, {}, kMismatch);
  int shadowed = 0;
  for (int i = 0; i < kW * kH; ++i) shadowed += hard.att.data()[2 * i + 1] > 0.0f && hard.att.data()[2 * i] < 0.5f;
  hc::report(tag, fmt("%d of %d px differ from hard by > %g (%.3f%%), mean %.5f; hard shadow covers %d px", d.over,
                      d.pixels, kMismatch, 100.0 * d.over / std::max(d.pixels, 1), d.mean, shadowed));
  EXPECT_GT(shadowed, 200);
  EXPECT_LT(d.over, 0.005 * d.pixels) << hc::diagnose(tag, f.att, hard.att);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, HardZeroSizeLight,
                         ::testing::Values(Method::kLam, Method::kAccum, Method::kPcss, Method::kRaytrace,
                                           Method::kCbrt),
                         methodParamName);

class HardOneSample : public ::testing::TestWithParam<Method> {};

TEST_P(HardOneSample, IsTheCentresHardShadow) {
  const Method m = GetParam();
  scene::Scene sc = degenerateScene(1.0f);
  Frame hard = hc::renderAny(sc, hc::settingsFor(Method::kHard), kW, kH);
  shadow::ShadowSettings st = hc::settingsFor(m);
  st.lightSamples = 1;
  Frame f = hc::renderAny(sc, st, kW, kH);
  std::string tag = std::string("one_sample_") + hc::name(m);
  expectValid(f, tag);
  hc::Diff d = hc::diffImages(f.att, hard.att, {}, kMismatch);
  hc::report(tag, fmt("%d of %d px differ from hard by > %g (%.3f%%), mean %.5f", d.over, d.pixels, kMismatch,
                      100.0 * d.over / std::max(d.pixels, 1), d.mean));
  EXPECT_LT(d.over, 0.005 * d.pixels) << hc::diagnose(tag, f.att, hard.att);
}

INSTANTIATE_TEST_SUITE_P(SampledMethods, HardOneSample, ::testing::Values(Method::kLam, Method::kAccum),
                         methodParamName);

// ---------------------------------------------------------------------------------------
// Determinism: the same scene, settings and seed render bit-identical twice.

class HardDeterminism : public ::testing::TestWithParam<Method> {};

TEST_P(HardDeterminism, TwoRendersAreBitIdentical) {
  const Method m = GetParam();
  scene::Scene sc = boxOnPlane();
  shadow::ShadowSettings st = hc::settingsFor(m);
  st.seed = 7;
  Frame a = hc::renderAny(sc, st, kW, kH);
  Frame b = hc::renderAny(sc, st, kW, kH);
  std::string tag = std::string("determinism_") + hc::name(m);
  expectValid(a, tag);
  ASSERT_EQ(a.att.data().size(), b.att.data().size());
  int differ = 0;
  for (size_t i = 0; i < a.att.data().size(); ++i)
    differ += std::memcmp(&a.att.data()[i], &b.att.data()[i], sizeof(float)) != 0;
  hc::report(tag, fmt("%d of %zu values differ between two renders", differ, a.att.data().size()));
  EXPECT_EQ(differ, 0) << hc::diagnose(tag, a.att, b.att);
}

INSTANTIATE_TEST_SUITE_P(AllMethods, HardDeterminism, ::testing::ValuesIn(hc::allMethods()), methodParamName);

}  // namespace penumbra::test
