// Numerical stability of the ray tracers: small detail in a big world, scenes far from the
// origin, offsets that do not matter, convergence in K, and curved meshes at grazing light
// against an independent double-precision tracer written here.
#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "raytrace/cbrt.h"
#include "raytrace/primary_hits.h"
#include "raytrace/reference.h"
#include "scene/scene_file.h"
#include "scene/shapes.h"
#include "double_tracer.h"
#include "raytrace/light_cells.h"
#include "test_scenes.h"

namespace penumbra::raytrace {
namespace {

constexpr int kW = 160, kH = 120;

struct Loaded {
  scene::Scene scene;
  std::unique_ptr<EmbreeScene> embree;
  Receivers receivers;
};
Loaded load(const std::string& json, int w = kW, int h = kH) {
  Loaded l;
  l.scene = scene::parseSceneFile(json, "stability.json");
  l.embree = std::make_unique<EmbreeScene>(l.scene);
  l.receivers = primaryHits(*l.embree, l.scene.camera, w, h);
  return l;
}

VisibilityResult raytrace(const Loaded& l, int cells, float offsetScale = 1.0f) {
  ReferenceSettings rs;
  rs.cells = cells;
  rs.offsetScale = offsetScale;
  return traceReference(*l.embree, l.scene.lights[0], l.receivers, rs);
}

VisibilityResult cbrt(const Loaded& l, TracerKind tracer) {
  CbrtSettings cs;
  cs.tracer = tracer;
  return traceCbrt(*l.embree, l.scene, l.scene.lights[0], l.receivers, cs);
}

void report(const char* what, const testing::ImageError& e) {
  std::printf("%-48s mean %.5f p99 %.4f max %.4f (%d px)\n", what, e.mean, e.p99, e.max, e.pixels);
}

// The three tracers on a scene, against the same tracers on the cube near the origin on a
// 10 m ground.
struct Runs {
  VisibilityResult ref, cbrtImage, cbrtEmbree;
};
Runs runAll(const Loaded& l) { return {raytrace(l, 16), cbrt(l, TracerKind::kImage), cbrt(l, TracerKind::kEmbree)}; }

void expectSameAsBaseline(const std::string& name, const Runs& r, const Runs& base) {
  testing::ImageError e = testing::compareY(r.ref.attenuation, base.ref.attenuation);
  report((name + " raytrace").c_str(), e);
  EXPECT_LE(e.mean, 0.003) << testing::writeDiagnostic(name + "_raytrace", r.ref.attenuation, base.ref.attenuation);
  EXPECT_GT(e.pixels, kW * kH / 2);
  for (auto [tag, a, b] : {std::tuple{"cbrt image", &r.cbrtImage, &base.cbrtImage},
                           std::tuple{"cbrt embree", &r.cbrtEmbree, &base.cbrtEmbree}}) {
    testing::ImageError c = testing::compareY(a->attenuation, b->attenuation);
    report((name + " " + tag).c_str(), c);
    EXPECT_LE(c.mean, 0.005) << testing::writeDiagnostic(name + "_" + tag, a->attenuation, b->attenuation);
  }
}

const Runs& baseline() {
  static const Runs runs = runAll(load(testing::cubeOnGroundJson(10.0, glm::dvec3(0.0))));
  return runs;
}

TEST(Stability, SmallDetailOnABigGround) {
  // The cube's contact shadow and penumbra do not change when its ground is 1000x or 10,000x
  // its size (the old offset, 1e-4 of the scene's diagonal, was 28 cm on a 2 km ground).
  for (double ground : {1e3, 1e4}) {
    Runs r = runAll(load(testing::cubeOnGroundJson(ground, glm::dvec3(0.0))));
    expectSameAsBaseline("ground " + std::to_string(static_cast<int>(ground)) + " m", r, baseline());
  }
}

TEST(Stability, FarFromTheOrigin) {
  // The same scene 1, 10 and 100 km out (by amounts that are not whole metres, so the local
  // origin does not cancel them exactly).
  for (double far : {1e3, 1e4, 1e5}) {
    const glm::dvec3 offset(far + 0.37, 0.0, far - 0.61);
    Loaded l = load(testing::cubeOnGroundJson(10.0, offset));
    if (far > scene::kLocalOriginDistance) {
      EXPECT_GT(glm::length(l.scene.origin), 0.9 * far);  // stored relative to a local origin
    }
    Runs r = runAll(l);
    expectSameAsBaseline("offset " + std::to_string(static_cast<int>(far)) + " m", r, baseline());
    // Shaft culling answered the ground's lit tiles out there as well (as near the origin).
    EXPECT_GT(r.cbrtEmbree.stats.unblockedPixels, baseline().cbrtEmbree.stats.unblockedPixels / 2) << far;
  }
  EXPECT_GT(baseline().cbrtEmbree.stats.unblockedPixels, 0);
}

TEST(Stability, UnoccludedPlaneFarFromTheOriginIsExactlyLit) {
  // No acne anywhere: a lone plane under the light (30 m away, so every pixel is in front of
  // it), at the origin and 100 km out, head-on and at grazing light, is lit exactly (ATT == 1)
  // by every tracer.
  for (double far : {0.0, 1e4 + 0.37, 1e5 + 0.37})
    for (double elevationDeg : {60.0, 8.0}) {
      const double e = radians(static_cast<float>(elevationDeg));
      std::ostringstream j;
      j.precision(17);
      j << R"({"models": [{"shape": "plane", "size": [40, 40], "translation": [)" << far << ", 0, " << far
        << R"(]}], "lights": [{"type": "rect", "position": [)" << far + 30 * std::cos(e) << ", " << 30 * std::sin(e)
        << ", " << far << R"(], "direction": [)" << -std::cos(e) << ", " << -std::sin(e)
        << R"(, 0], "up": [0, 0, 1], "size": [1, 1]}], "camera": {"position": [)" << far - 3 << ", 5, " << far + 4
        << R"(], "target": [)" << far << ", 0, " << far << "]}}";
      Loaded l = load(j.str(), 64, 48);
      Runs r = runAll(l);
      for (const VisibilityResult* v : {&r.ref, &r.cbrtImage, &r.cbrtEmbree}) {
        int covered = 0, dark = 0;
        for (int y = 0; y < 48; ++y)
          for (int x = 0; x < 64; ++x) {
            if (v->attenuation.at(x, y, 1) <= 0.0f) continue;
            ++covered;
            dark += v->attenuation.at(x, y, 0) != 1.0f;
          }
        EXPECT_GT(covered, 1000);
        EXPECT_EQ(dark, 0) << "offset " << far << ", elevation " << elevationDeg;
      }
      // Nothing but the plane, below every ray: shaft culling answers every pixel, with no ray.
      EXPECT_EQ(r.cbrtEmbree.stats.unblockedPixels, r.cbrtEmbree.stats.shadedPixels)
          << "offset " << far << ", elevation " << elevationDeg;
      EXPECT_EQ(r.cbrtEmbree.stats.raysTotal, 0u);
    }
}

TEST(Stability, ReferenceMatchesTheDoubleTracerOnHardScenes) {
  // raytrace against the independent double-precision tracer at the same receivers and light
  // points: only precision and offsets can differ.
  for (const auto& [name, json] : {std::pair{"cube, 2 km ground", testing::cubeOnGroundJson(2000.0, {})},
                                   std::pair{"cube, 10 km ground", testing::cubeOnGroundJson(1e4, {})},
                                   std::pair{"cube, 20 km out", testing::cubeOnGroundJson(10.0, {2e4 + 0.3, 0.0, 2e4 - 0.2})}}) {
    Loaded l = load(json);
    VisibilityResult ours = raytrace(l, 16);
    LightCells cells(l.scene.lights[0], 16, 1);
    Image exact = testing::referenceAttenuation(testing::DoubleTracer(l.scene), l.scene.lights[0], l.receivers,
                                                cells.points());
    testing::ImageError e = testing::compareY(ours.attenuation, exact);
    report((std::string(name) + ": raytrace vs double tracer").c_str(), e);
    EXPECT_LE(e.mean, 0.003) << name << testing::writeDiagnostic("double_" + std::to_string(e.pixels), ours.attenuation, exact);
  }
}

TEST(Stability, OffsetScaleDoesNotMatter) {
  // The answer does not depend on how far rays leave their surface: halving, doubling or
  // multiplying the error-bound offset by 8 changes the cube on a 2 km ground, 20 km out, by
  // next to nothing.
  Loaded l = load(testing::cubeOnGroundJson(2000.0, glm::dvec3(2e4 + 0.25, 0.0, 2e4 - 0.5)));
  VisibilityResult one = raytrace(l, 16, 1.0f);
  for (float scale : {0.5f, 2.0f, 8.0f}) {
    testing::ImageError e = testing::compareY(raytrace(l, 16, scale).attenuation, one.attenuation);
    report(("offset scale " + std::to_string(scale)).c_str(), e);
    EXPECT_LE(e.mean, 2e-4) << scale;
  }
}

TEST(Stability, ReferenceConvergesInK) {
  // K = 64 against K = 32: the reference has converged (mean below 0.002) on the hard scenes.
  for (const std::string& json : {testing::cubeOnGroundJson(2000.0, glm::dvec3(0.0)),
                                  testing::cubeOnGroundJson(10.0, glm::dvec3(2e4 + 0.3, 0.0, 2e4 + 0.7))}) {
    Loaded l = load(json, 80, 60);
    testing::ImageError e = testing::compareY(raytrace(l, 64).attenuation, raytrace(l, 32).attenuation);
    report("K 64 vs 32", e);
    EXPECT_LE(e.mean, 0.002);
  }
}

// ATT per pixel from the independent tracer alone (double_tracer.h): camera rays through pixel
// centres (the Camera convention, rebuilt here), the nearest triangle in double; a light point
// is blocked when it is on or below the hit triangle's plane (seen side) or when any other
// triangle crosses the exact segment from the exact hit point. No offset at all.
Image independentAttenuation(const scene::Scene& s, const std::vector<glm::vec3>& lightPoints, int w, int h) {
  const testing::DoubleTracer tracer(s);
  const scene::Camera& c = s.camera;
  const glm::dvec3 eye(c.position), fwd = glm::normalize(glm::dvec3(c.target) - eye);
  const glm::dvec3 right = glm::normalize(glm::cross(fwd, glm::dvec3(c.up))), up = glm::cross(right, fwd);
  const double ty = std::tan(0.5 * c.fovY), tx = ty * w / h;
  const scene::Light& light = s.lights[0];
  Image out(w, h, {"Y", "A"});
  tbb::parallel_for(0, h, [&](int j) {
    for (int i = 0; i < w; ++i) {
      glm::dvec3 d = glm::normalize(fwd + (2.0 * (i + 0.5) / w - 1.0) * tx * right + (1.0 - 2.0 * (j + 0.5) / h) * ty * up);
      double t = 0.0;
      const int hit = tracer.intersect(eye, d, 0.0, 1e300, &t);
      if (hit < 0) continue;
      out.at(i, j, 1) = 1.0f;
      const glm::dvec3 p = eye + t * d;
      const glm::dvec3 n = glm::dot(tracer.normal(hit), d) > 0.0 ? -tracer.normal(hit) : tracer.normal(hit);
      if (!(glm::dot(p - glm::dvec3(light.position), glm::dvec3(light.direction)) > 0.0)) continue;
      int visible = 0;
      for (const glm::vec3& lp : lightPoints) {
        const glm::dvec3 seg = glm::dvec3(lp) - p;
        if (glm::dot(seg, n) > 0.0) visible += !tracer.occluded(p, seg, 0.0, EmbreeScene::kSegmentEnd, hit);
      }
      out.at(i, j, 0) = static_cast<float>(visible) / static_cast<float>(lightPoints.size());
    }
  });
  return out;
}

// A finely tessellated, flat-shaded ball (UV sphere) resting on a small ground, lit at 10
// degrees elevation: every receiver on the ball near its terminator sees the light graze
// across neighbouring facets.
scene::Mesh ball(const glm::vec3& centre, float radius, int rings, int segments) {
  scene::Mesh m;
  auto at = [&](int r, int s) {
    float th = kPi * r / rings, ph = 2.0f * kPi * s / segments;
    return centre + radius * glm::vec3(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
  };
  for (int r = 0; r < rings; ++r)
    for (int s = 0; s < segments; ++s) {
      glm::vec3 a = at(r, s), b = at(r + 1, s), c = at(r + 1, s + 1), d = at(r, s + 1);
      for (glm::vec3 q : {a, c, b, a, d, c}) {
        m.indices.push_back(static_cast<uint32_t>(m.positions.size()));
        m.positions.push_back(q);
      }
    }
  return m;  // no normals: flat shading, so both tracers use the facets' planes
}

TEST(Stability, CurvedMeshAtGrazingLightMatchesADoubleTracer) {
  scene::Scene s;
  s.meshes.push_back(scene::makePlane(6.0f, 6.0f));
  s.meshes.push_back(ball({0.0f, 0.5f, 0.0f}, 0.5f, 24, 40));
  s.meshes.push_back(ball({0.9f, 0.15f, 0.5f}, 0.15f, 16, 24));
  const float e = radians(10.0f);
  s.lights.push_back(testing::rectLight({5.0f * std::cos(e), 5.0f * std::sin(e), 0.0f}, {0.8f, 0.8f},
                                        {-std::cos(e), -std::sin(e), 0.0f}, {0, 1, 0}));
  s.camera.position = {-1.6f, 1.8f, 2.4f};
  s.camera.target = {0.2f, 0.3f, 0.0f};
  s.camera.fovY = radians(45.0f);
  const int w = 96, h = 72, k = 8;
  EmbreeScene embree(s);
  Receivers recv = primaryHits(embree, s.camera, w, h);
  ReferenceSettings rs;
  rs.cells = k;
  VisibilityResult ours = traceReference(embree, s.lights[0], recv, rs);
  LightCells cells(s.lights[0], k, rs.seed);  // the same light points: only precision differs
  Image exact = independentAttenuation(s, cells.points(), w, h);
  testing::ImageError err = testing::compareY(ours.attenuation, exact);
  report("curved mesh, grazing light vs double tracer", err);
  EXPECT_GT(err.pixels, w * h / 2);
  EXPECT_LE(err.mean, 0.002) << testing::writeDiagnostic("curved_grazing", ours.attenuation, exact);
}

}  // namespace
}  // namespace penumbra::raytrace
