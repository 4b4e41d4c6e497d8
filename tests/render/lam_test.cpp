// LAM accuracy: against the exact answer for a planar occluder parallel to a rect light,
// against accumulated shadow maps with the same samples, and its stability properties.
#include <gtest/gtest.h>

#include "render_fixture.h"
#include "scene/load.h"
#include "scene/shapes.h"
#include "shadow/exact_attenuation.h"

namespace penumbra::test {

namespace {

// Ground plane, a planar 1 x 1 m occluder at y = 1, a 1 x 1 m rect light at y = 3 (all
// parallel), seen from above and to the side.
scene::Scene parallelScene(float lightSide = 1.0f) {
  scene::Scene s;
  s.meshes.push_back(groundPlane(6.0f));
  s.meshes.push_back(scene::makePlane(1.0f, 1.0f, glm::translate(glm::mat4(1.0f), glm::vec3(0, 1, 0))));
  s.lights.push_back(downRectLight(lightSide, 3.0f));
  s.camera.position = {1.8f, 4.2f, 2.6f};
  s.camera.target = {0.0f, 0.0f, 0.0f};
  s.camera.fovY = radians(40.0f);
  return s;
}

const std::vector<glm::vec3> kOccluderQuad = {{-0.5f, 1, -0.5f}, {0.5f, 1, -0.5f}, {0.5f, 1, 0.5f}, {-0.5f, 1, 0.5f}};

// True when the 3 x 3 neighbourhood of (x, y) sees one surface (no silhouette): all covered,
// and every neighbour's position within `tol` metres of the plane through the pixel's.
bool awayFromSilhouette(const Image& pos, int x, int y) {
  if (x < 1 || y < 1 || x + 1 >= pos.width() || y + 1 >= pos.height()) return false;
  float h = pos.at(x, y, 1);
  for (int dy = -1; dy <= 1; ++dy)
    for (int dx = -1; dx <= 1; ++dx)
      if (pos.at(x + dx, y + dy, 3) == 0.0f || std::abs(pos.at(x + dx, y + dy, 1) - h) > 1e-3f) return false;
  return true;
}

struct ErrorStats {
  double mean = 0.0, penumbraMean = 0.0;
  int count = 0, penumbraCount = 0;
};

ErrorStats errorAgainstExact(const RenderResult& r, const scene::Light& light) {
  ErrorStats e;
  for (int y = 0; y < r.positions.height(); ++y)
    for (int x = 0; x < r.positions.width(); ++x) {
      if (!awayFromSilhouette(r.positions, x, y)) continue;
      glm::vec3 p(r.positions.at(x, y, 0), r.positions.at(x, y, 1), r.positions.at(x, y, 2));
      float exact = shadow::exactAttenuationParallel(light, kOccluderQuad, p);
      double err = std::abs(r.shadow.at(x, y, 0) - exact);
      e.mean += err;
      ++e.count;
      if (exact > 0.002f && exact < 0.998f) {
        e.penumbraMean += err;
        ++e.penumbraCount;
      }
    }
  e.mean /= std::max(e.count, 1);
  e.penumbraMean /= std::max(e.penumbraCount, 1);
  return e;
}

shadow::ShadowSettings lamSettings(int n, int size) {
  shadow::ShadowSettings s;
  s.method = shadow::Method::kLam;
  s.lightSamples = n;
  s.lamSize = size;
  return s;
}

}  // namespace

TEST(Lam, MatchesExactAttenuationForAParallelOccluder) {
  scene::Scene s = parallelScene();
  RenderResult r = renderMethod(s, lamSettings(256, 512), 160, 120);
  ErrorStats e = errorAgainstExact(r, s.lights[0]);
  EXPECT_GT(e.count, 10000);
  EXPECT_GT(e.penumbraCount, 1000);
  EXPECT_LE(e.mean, 0.01) << writeDiagnostic("lam_exact", r.shadow);
  EXPECT_LE(e.penumbraMean, 0.03) << writeDiagnostic("lam_exact", r.shadow);
}

TEST(Lam, AgreesWithAccumulatedShadowMapsWithTheSameSamples) {
  scene::Scene s = parallelScene(2.0f);
  s.meshes.push_back(scene::makeBox({0.4f, 0.4f, 0.4f}, glm::translate(glm::mat4(1.0f), {1.0f, 0.2f, -0.6f})));
  shadow::ShadowSettings st = lamSettings(64, 512);
  RenderResult lam = renderMethod(s, st, 160, 120);
  st.method = shadow::Method::kAccum;
  RenderResult acc = renderMethod(s, st, 160, 120);
  double sum = 0.0;
  int n = 0;
  for (int i = 0; i < 160 * 120; ++i) {
    if (lam.shadow.data()[2 * i + 1] == 0.0f) continue;
    sum += std::abs(lam.shadow.data()[2 * i] - acc.shadow.data()[2 * i]);
    ++n;
  }
  EXPECT_LE(sum / n, 0.01) << writeDiagnostic("lam_vs_accum_lam", lam.shadow) << " "
                           << writeDiagnostic("lam_vs_accum_accum", acc.shadow);
}

TEST(Lam, OutputsAreFiniteInUnitRangeAndDeterministic) {
  scene::Scene s = parallelScene(2.0f);
  RenderResult a = renderMethod(s, lamSettings(32, 256), 96, 72);
  RenderResult b = renderMethod(s, lamSettings(32, 256), 96, 72);
  for (size_t i = 0; i < a.shadow.data().size(); ++i) {
    float v = a.shadow.data()[i];
    ASSERT_TRUE(std::isfinite(v));
    ASSERT_GE(v, 0.0f);
    ASSERT_LE(v, 1.0f);
    ASSERT_EQ(v, b.shadow.data()[i]);
  }
}

TEST(Lam, OneSampleIsTheCentresHardShadow) {
  scene::Scene s = parallelScene(2.0f);
  RenderResult lam = renderMethod(s, lamSettings(1, 1024), 128, 96);
  shadow::ShadowSettings hard = lamSettings(1, 1024);
  hard.method = shadow::Method::kHard;
  RenderResult h = renderMethod(s, hard, 128, 96);
  int differ = 0, n = 0;
  for (int i = 0; i < 128 * 96; ++i) {
    if (lam.shadow.data()[2 * i + 1] == 0.0f) continue;
    ++n;
    differ += std::abs(lam.shadow.data()[2 * i] - h.shadow.data()[2 * i]) > 0.5f;
  }
  // Only the filtered edge may differ.
  EXPECT_LT(differ, n / 100) << writeDiagnostic("lam_n1", lam.shadow);
}

TEST(Lam, CameraMoveRerunsNoPrecomputeButChangingNDoes) {
  scene::Scene s = parallelScene();
  ensureContext();
  render::Renderer r(s);
  r.setSettings(lamSettings(16, 256));
  r.renderFrame(s.camera, 64, 48);
  ASSERT_EQ(r.lam()->stats().viewsDone, 16);
  const render::Lam* before = r.lam();
  r.clearPassLog();
  scene::Camera moved = s.camera;
  moved.position += glm::vec3(0.5f, 0.0f, -0.3f);
  r.renderFrame(moved, 64, 48);
  EXPECT_EQ(r.lam(), before);
  for (const std::string& p : r.passLog()) EXPECT_NE(p, "lam_precompute");
  r.setSettings(lamSettings(32, 256));
  r.renderFrame(moved, 64, 48);
  EXPECT_EQ(r.lam()->stats().viewsDone, 32);
  EXPECT_NE(std::find(r.passLog().begin(), r.passLog().end(), "lam_precompute"), r.passLog().end());
}

TEST(Lam, ProgressiveBuildConvergesToTheFullBuild) {
  scene::Scene s = parallelScene(2.0f);
  ensureContext();
  render::Renderer full(s);
  full.setSettings(lamSettings(64, 256));
  full.renderFrame(s.camera, 96, 72);
  Image reference = full.readShadow();

  render::Renderer prog(s);
  prog.setSettings(lamSettings(64, 256));
  int steps = 0;
  while (!prog.precompute(16)) {
    ++steps;
    prog.renderFrame(s.camera, 96, 72);  // a partial result, normalized by the views so far
    Image partial = prog.readShadow();
    for (float v : partial.data()) ASSERT_TRUE(std::isfinite(v) && v >= 0.0f && v <= 1.0f) << "value " << v;
  }
  EXPECT_EQ(steps, 3);
  prog.renderFrame(s.camera, 96, 72);
  Image done = prog.readShadow();
  for (size_t i = 0; i < done.data().size(); ++i) ASSERT_NEAR(done.data()[i], reference.data()[i], 1e-6f);
}

TEST(Lam, DepthBeyondMaxLayersDegradesGracefully) {
  // Six stacked planes under the light: with 2 layers, the LAM keeps the two nearest; the
  // deeper surfaces match no layer and read as fully shadowed, which they nearly are.
  scene::Scene s;
  s.meshes.push_back(groundPlane(6.0f));
  for (int k = 1; k <= 5; ++k)
    s.meshes.push_back(scene::makePlane(1.0f - 0.1f * k, 1.0f - 0.1f * k,
                                        glm::translate(glm::mat4(1.0f), glm::vec3(0, 0.3f * k, 0))));
  s.lights.push_back(downRectLight(1.0f, 3.0f));
  s.camera = topDownCamera(5.0f, 2.0f);
  shadow::ShadowSettings st = lamSettings(16, 256);
  st.maxLayers = 2;
  RenderResult r = renderMethod(s, st, 96, 96);
  for (float v : r.shadow.data()) ASSERT_TRUE(std::isfinite(v) && v >= 0.0f && v <= 1.0f);
  // The topmost plane (y = 1.5) is unoccluded: exactly 1 wherever it is seen.
  int top = 0;
  for (int y = 0; y < 96; ++y)
    for (int x = 0; x < 96; ++x)
      if (r.positions.at(x, y, 3) > 0.0f && std::abs(r.positions.at(x, y, 1) - 1.5f) < 1e-4f) {
        ++top;
        EXPECT_EQ(r.shadow.at(x, y, 0), 1.0f);
      }
  EXPECT_GT(top, 100);
}

}  // namespace penumbra::test

namespace penumbra::test {

namespace {

// The cosine-weighted visible fraction E / E_unoccluded at p on the floor (normal +y) under a
// downward rect light, past the planar occluder kOccluderQuad: midpoint rule over the light,
// visibility by intersecting each segment with the occluder's plane (independent of the
// renderer and of exactAttenuationParallel).
double referenceIrradianceRatio(const scene::Light& light, const glm::vec3& p, int grid) {
  double visible = 0.0, total = 0.0;
  for (int j = 0; j < grid; ++j)
    for (int i = 0; i < grid; ++i) {
      glm::vec3 l = light.pointAt({(i + 0.5f) / grid, (j + 0.5f) / grid});
      glm::vec3 d = l - p;
      double r2 = glm::dot(d, d);
      double w = std::max(0.0f, d.y) * std::max(0.0f, d.y) / (r2 * r2);  // cos_i cos_l / r^2
      total += w;
      float t = (1.0f - p.y) / d.y;  // where the segment crosses y = 1
      glm::vec3 x = p + t * d;
      bool blocked = t > 0.0f && t < 1.0f && std::abs(x.x) < 0.5f && std::abs(x.z) < 0.5f;
      if (!blocked) visible += w;
    }
  return total > 0.0 ? visible / total : 0.0;
}

}  // namespace

TEST(Lam, IrradianceWeightingMatchesTheCosineWeightedVisibleFraction) {
  // A 2 m light 1 m above a 1 m occluder: cos_i cos_l / r^2 varies strongly over the light,
  // so the unweighted ATT (the paper's separable approximation) differs from E / E_unoccluded.
  scene::Scene s = parallelScene(2.0f);
  s.lights[0].position.y = 2.0f;
  shadow::ShadowSettings st = lamSettings(256, 512);
  RenderResult uniform = renderMethod(s, st, 120, 90);
  st.weighting = shadow::LamWeighting::kIrradiance;
  RenderResult weighted = renderMethod(s, st, 120, 90);
  double errUniform = 0.0, errWeighted = 0.0;
  int n = 0;
  for (int y = 0; y < 90; y += 2)
    for (int x = 0; x < 120; x += 2) {
      if (!awayFromSilhouette(uniform.positions, x, y) || std::abs(uniform.positions.at(x, y, 1)) > 1e-4f) continue;
      glm::vec3 p(uniform.positions.at(x, y, 0), 0.0f, uniform.positions.at(x, y, 2));
      double ref = referenceIrradianceRatio(s.lights[0], p, 96);
      if (ref < 0.02 || ref > 0.98) continue;  // penumbra only
      errUniform += std::abs(uniform.shadow.at(x, y, 0) - ref);
      errWeighted += std::abs(weighted.shadow.at(x, y, 0) - ref);
      ++n;
    }
  ASSERT_GT(n, 200);
  errUniform /= n;
  errWeighted /= n;
  std::printf("penumbra mean |error| vs E/E0: uniform ATT %.4f, irradiance-weighted %.4f (%d px)\n", errUniform,
              errWeighted, n);
  EXPECT_LE(errWeighted, 0.01) << writeDiagnostic("lam_weighted", weighted.shadow);
  EXPECT_LT(errWeighted, 0.5 * errUniform);
}

}  // namespace penumbra::test

namespace penumbra::test {

// The LAM lookup's fallback runs only where no layer matches, and the renderer counts those
// pixels. scenes/boxes.json from straight above: a 1 m slab at 1 m under a light at 3 m. With
// 4 layers every visible point (the slab's top, the floor) is in the LAM: no fallback. With one
// layer the floor the slab covers from the light's centre (|x|, |z| < 0.75 m by similar
// triangles) has no entry: exactly the visible floor pixels inside that square fall back.
TEST(LamFallback, CountsExactlyThePixelsNoLayerHolds) {
  scene::Scene s = scene::loadScene(std::string(PENUMBRA_SOURCE_DIR) + "/scenes/boxes.json");
  s.camera.position = {0.0f, 6.0f, 0.0f};
  s.camera.target = {0.0f, 0.0f, 0.0f};
  s.camera.up = {0.0f, 0.0f, -1.0f};
  s.camera.fovY = 2.0f * std::atan(1.5f / 6.0f);
  constexpr int kSize = 160;
  ensureContext();
  for (int layers : {4, 1}) {
    shadow::ShadowSettings st;
    st.method = shadow::Method::kLam;
    st.lightSamples = 16;
    st.maxLayers = layers;
    render::Renderer r(s);
    r.setSettings(st);
    r.renderFrame(s.camera, kSize, kSize);
    const uint32_t counted = r.lamFallbackPixels();
    const Image pos = r.readPositions();
    int inside = 0, band = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        if (pos.at(x, y, 3) == 0.0f || std::abs(pos.at(x, y, 1)) > 1e-3f) continue;  // the floor only
        const float m = std::max(std::abs(pos.at(x, y, 0)), std::abs(pos.at(x, y, 2)));
        inside += m < 0.74f;
        band += m >= 0.74f && m < 0.77f;  // the slab's edges project to 0.746..0.754
      }
    ASSERT_GT(inside, 1000);
    if (layers == 4) {
      EXPECT_LE(counted, static_cast<uint32_t>(band)) << "layers 4: fallbacks away from the edges";
    } else {
      EXPECT_GE(counted, static_cast<uint32_t>(inside)) << "layers 1";
      EXPECT_LE(counted, static_cast<uint32_t>(inside + band)) << "layers 1";
    }
  }
}

}  // namespace penumbra::test

namespace penumbra::test {

// Outside every face the LAM's factor is the fraction of its resident sample points above the
// receiver's horizon (lamHorizon): one plane test where the light's centre is farther from the
// tangent plane than the points reach along the light's axes, the count elsewhere. A floor
// under a 1 m rect light tilted 60 degrees from it, its lower edge `gap` metres above the floor
// (on it, the floor would cast: shadow/shadow_region.h), with only a caster below the floor: nothing visible is shadowed and the whole light
// is above every floor point's horizon, so the factor is exactly 1 on the floor in front of the
// light (behind its plane, where it emits nothing, the factor is 0). The centre is >= 0.434 m from
// the floor's plane, the resident points (inside the light, not on its edge) reach less far
// towards it, so the plane test answers. (A receiver the light straddles casts, so a face
// covers it: the count is for faces' edges.)
TEST(LamHorizon, OutsideEveryFaceTheWholeLightAboveTheFloorLightsIt) {
  constexpr int kSize = 96;
  ensureContext();
  for (float gap : {1e-3f, 0.05f}) {
    scene::Scene s;
    s.meshes.push_back(groundPlane(8.0f));
    addCasterBelow(s);
    scene::Light l = downRectLight(1.0f, 0.0f);
    l.direction = glm::vec3(0.0f, -0.5f, std::sqrt(0.75f));
    l.up = glm::vec3(0.0f, std::sqrt(0.75f), 0.5f);
    ASSERT_TRUE(l.orthonormalize());
    l.position.y = 0.5f * (std::abs(l.right().y) + std::abs(l.upOrtho().y)) + gap;
    s.lights.push_back(l);
    s.camera = topDownCamera(6.0f, 3.5f);
    shadow::ShadowSettings st;
    st.method = shadow::Method::kLam;
    st.lightSamples = 16;
    render::Renderer r(s);
    r.setSettings(st);
    r.renderFrame(s.camera, kSize, kSize);
    const Image shadow = r.readShadow(), pos = r.readPositions();
    int floor = 0, wrong = 0;
    for (int y = 0; y < kSize; ++y)
      for (int x = 0; x < kSize; ++x) {
        const glm::vec3 p(pos.at(x, y, 0), pos.at(x, y, 1), pos.at(x, y, 2));
        if (pos.at(x, y, 3) == 0.0f || glm::dot(l.direction, p - l.position) < 0.01f) continue;  // lit side only
        ++floor;
        wrong += shadow.at(x, y, 0) != 1.0f;
      }
    ASSERT_GT(floor, kSize * kSize / 3) << "gap " << gap;
    EXPECT_EQ(wrong, 0) << "gap " << gap << ": " << writeDiagnostic("lam_horizon_outside_faces", shadow);
  }
}

}  // namespace penumbra::test
