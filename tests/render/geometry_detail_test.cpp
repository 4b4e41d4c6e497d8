// Levels of detail in the G-buffer (Renderer::setGeometryDetail, the previewer while moving):
// the engine drawn within half a pixel of its meshes has far fewer triangles and the same
// picture to within the LAM's own error, and at rest the frame is the full meshes' again.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "hard_cases_common.h"
#include "render/renderer.h"
#include "scene/scene_file.h"

namespace penumbra::test {
namespace {

struct Shot {
  Image att, positions, normals;
  size_t drawn = 0;
  uint32_t fallback = 0;
};

float maxAbsDiff(const Image& a, const Image& b) {
  float worst = 0.0f;
  for (int y = 0; y < a.height(); ++y)
    for (int x = 0; x < a.width(); ++x)
      for (int c = 0; c < a.channelCount(); ++c) worst = std::max(worst, std::abs(a.at(x, y, c) - b.at(x, y, c)));
  return worst;
}

Shot shoot(render::Renderer& r, const scene::Camera& camera, int w, int h) {
  r.renderFrame(camera, w, h);
  return {r.readShadow(), r.readPositions(), r.readNormals(), r.trianglesDrawn(), r.lamFallbackPixels()};
}

TEST(GeometryDetail, AtHalfAPixelTheEngineHasFewerTrianglesAndTheSameShadowsAndAtRestItsOwn) {
  ensureContext();
  const scene::Scene s = scene::loadSceneFile(std::string(PENUMBRA_SOURCE_DIR) + "/scenes/default.json");
  render::Renderer r(s);
  shadow::ShadowSettings set = hc::settingsFor(shadow::Method::kLam);
  set.lightSamples = 16;
  r.setSettings(set);
  constexpr int kW = 320, kH = 180;  // the previewer's frame while orbiting at 1280 x 720
  const Shot full = shoot(r, s.camera, kW, kH);
  EXPECT_EQ(full.drawn, r.triangleCount());

  r.setGeometryDetail(0.5f);
  const Shot coarse = shoot(r, s.camera, kW, kH);
  std::printf("[detail] %zu -> %zu triangles; LAM fallback pixels %u -> %u\n", full.drawn, coarse.drawn,
              full.fallback, coarse.fallback);
  EXPECT_LT(coarse.drawn * 2, full.drawn) << "the engine's meshes are finer than half a pixel here";

  // Coverage moves only at silhouettes; the shadows on what both frames see agree to within
  // 0.00036: a tenth of the LAM's mean error against `raytrace` on this scene before the ratio
  // estimator (0.0036), 0.18 of it since (0.0020, README). The shadow is the shade pass's
  // factor, the visible fraction of the light's part above each pixel's horizon, recovered here
  // as ATT over the exact area above that horizon (where it is over 5% of the light): ATT
  // itself moves with the coarse surfaces' normals, as the area above their horizons does.
  int coverageChanged = 0, both = 0, factorPixels = 0;
  double attDiff = 0.0, factorDiff = 0.0;
  for (int y = 0; y < kH; ++y)
    for (int x = 0; x < kW; ++x) {
      const bool a = hc::covered(full.positions, x, y), b = hc::covered(coarse.positions, x, y);
      coverageChanged += a != b;
      if (a && b) {
        ++both;
        attDiff += std::abs(full.att.at(x, y, 0) - coarse.att.at(x, y, 0));
        auto factor = [&](const Shot& sh) {
          const glm::dvec3 p(sh.positions.at(x, y, 0), sh.positions.at(x, y, 1), sh.positions.at(x, y, 2));
          const glm::dvec3 g(sh.normals.at(x, y, 3), sh.normals.at(x, y, 4), sh.normals.at(x, y, 5));
          const double area = scene::areaFractionAboveHorizon(s.lights[0], p, g);
          return area > 0.05 ? sh.att.at(x, y, 0) / area : -1.0;
        };
        const double ff = factor(full), fc = factor(coarse);
        if (ff >= 0.0 && fc >= 0.0) {
          ++factorPixels;
          factorDiff += std::abs(ff - fc);
        }
      }
    }
  const double factorMean = factorDiff / factorPixels;
  std::printf("[detail] coverage changed on %d of %d pixels; shadow factor mean |difference| %.6f over %d pixels "
              "(ATT %.6f over %d)\n",
              coverageChanged, kW * kH, factorMean, factorPixels, attDiff / both, both);
  EXPECT_LT(coverageChanged, kW * kH / 200) << "more than 0.5% of the pixels changed coverage";
  EXPECT_GT(factorPixels, both / 2);
  EXPECT_LT(factorMean, 0.00036) << writeDiagnostic("detail_coarse_att", coarse.att);
  EXPECT_LE(coarse.fallback, full.fallback + full.fallback / 10 + 10) << "the LAM matched the coarse surfaces";

  // Finer pixels (the same view at 1280 x 720) allow less: more triangles.
  const Shot fine = shoot(r, s.camera, 4 * kW, 4 * kH);
  EXPECT_GT(fine.drawn, coarse.drawn);
  EXPECT_LE(fine.drawn, full.drawn);

  // At rest, the full meshes again, bit for bit the first frame.
  r.setGeometryDetail(0.0f);
  const Shot rest = shoot(r, s.camera, kW, kH);
  EXPECT_EQ(rest.drawn, full.drawn);
  EXPECT_EQ(maxAbsDiff(rest.att, full.att), 0.0f);
  EXPECT_EQ(maxAbsDiff(rest.positions, full.positions), 0.0f);
}

}  // namespace
}  // namespace penumbra::test
