// traceReference: against the analytic reference, exact lighting at every scale, conventions,
// irradiance ratio, determinism and cancellation (traceCbrt shares all of these paths).
#include "raytrace/reference.h"

#include <gtest/gtest.h>
#include <tbb/global_control.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <thread>

#include "raytrace/cbrt.h"
#include "raytrace/primary_hits.h"
#include "scene/shapes.h"
#include "shadow/exact_attenuation.h"
#include "test_scenes.h"

namespace penumbra::raytrace {
namespace {

using testing::expectValid;

TEST(Reference, MatchesExactAttenuationForASquareOccluder) {
  testing::TestScene t = testing::squareOccluderScene(64);
  EmbreeScene embree(t.scene);
  ReferenceSettings rs;
  rs.cells = 32;
  VisibilityResult r = traceReference(embree, t.light, t.receivers, rs);
  expectValid(r, t.receivers, 32 * 32);
  EXPECT_EQ(r.stats.raysTotal, 64u * 64u * 1024u);
  EXPECT_EQ(r.stats.raysPerPixelMax, 1024);
  Image exact(64, 64, {"Y", "A"});
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x) {
      exact.at(x, y, 0) = shadow::exactAttenuationParallel(t.light, testing::squareOccluderQuad(),
                                                           t.receivers.position[t.receivers.index(x, y)]);
      exact.at(x, y, 1) = 1.0f;
    }
  testing::ImageError e = testing::compareY(r.attenuation, exact);
  std::printf("reference K=32 vs exact: |ATT err| mean %.5f p99 %.4f max %.4f\n", e.mean, e.p99, e.max);
  EXPECT_LE(e.mean, 0.002) << testing::writeDiagnostic("reference_vs_exact", r.attenuation, exact);
}

TEST(Reference, IsBitIdenticalToCbrtOnEmbreeWithoutCoherence) {
  testing::TestScene t = testing::boxOnPlaneScene(48);
  EmbreeScene embree(t.scene);
  ReferenceSettings rs;
  rs.cells = 16;
  rs.seed = 7;
  VisibilityResult ref = traceReference(embree, t.light, t.receivers, rs);
  CbrtSettings cs;
  cs.tracer = TracerKind::kEmbree;
  cs.coherence.enabled = false;
  cs.seed = 7;
  VisibilityResult cbrt = traceCbrt(embree, t.scene, t.light, t.receivers, cs);
  EXPECT_EQ(ref.attenuation.data(), cbrt.attenuation.data());
  EXPECT_EQ(ref.irradianceRatio.data(), cbrt.irradianceRatio.data());
  EXPECT_EQ(ref.stats.raysTotal, cbrt.stats.raysTotal);
}

// An unoccluded plane is lit exactly (ATT == 1, ratio == 1) at every scale, with the light
// overhead or at 10 degrees elevation, for receivers on an exact grid and from camera rays.
TEST(Reference, UnoccludedPlaneIsExactlyLitAtEveryScale) {
  for (float s : {1e-3f, 1.0f, 1e3f, 1e4f})
    for (bool grazing : {false, true}) {
      scene::Scene sc;
      sc.meshes.push_back(scene::makePlane(30 * s, 30 * s));
      scene::Light light = grazing ? testing::rectLight(10.0f * s * glm::vec3(std::cos(radians(10.0f)), std::sin(radians(10.0f)), 0),
                                                        {s, s}, -glm::vec3(std::cos(radians(10.0f)), std::sin(radians(10.0f)), 0),
                                                        {0, 0, 1})
                                   : testing::rectLight({0, 3 * s, 0}, {s, s});
      EmbreeScene embree(sc);
      scene::Camera cam;
      cam.position = {0, 6 * s, 6 * s};
      cam.target = {0, 0, 0};
      Receivers fromCamera = primaryHits(embree, cam, 24, 24);
      Receivers grid = testing::gridReceivers(-2 * s, 2 * s, -2 * s, 2 * s, 0, 24, 24);
      for (const Receivers* recv : {&grid, &fromCamera}) {
        std::vector<std::pair<std::string, VisibilityResult>> runs;
        runs.emplace_back("reference", traceReference(embree, light, *recv, {8, 1}));
        for (TracerKind k : {TracerKind::kImage, TracerKind::kEmbree}) {
          CbrtSettings cs;
          cs.tracer = k;
          cs.depth.resolution = 256;
          runs.emplace_back(k == TracerKind::kImage ? "cbrt image" : "cbrt embree",
                            traceCbrt(embree, sc, light, *recv, cs));
        }
        for (const auto& [name, r] : runs) {
          SCOPED_TRACE(name + " scale " + std::to_string(s) + (grazing ? " grazing" : " overhead") +
                       (recv == &grid ? " grid" : " camera"));
          expectValid(r, *recv, 256);
          int lit = 0;
          for (int y = 0; y < recv->height; ++y)
            for (int x = 0; x < recv->width; ++x) {
              if (!recv->covered[recv->index(x, y)]) continue;
              ++lit;
              ASSERT_EQ(r.attenuation.at(x, y, 0), 1.0f) << x << ", " << y;
              ASSERT_EQ(r.irradianceRatio.at(x, y, 0), 1.0f) << x << ", " << y;
            }
          EXPECT_GT(lit, 100);
        }
      }
    }
}

TEST(Reference, PointsBehindTheLightAndUncoveredPixelsGetNothing) {
  testing::TestScene t = testing::squareOccluderScene(8);
  EmbreeScene embree(t.scene);
  Receivers r = testing::gridReceivers(-1, 1, -1, 1, 4.0f, 8, 8);  // above a light at y = 3 facing down
  for (int x = 0; x < 8; ++x) r.position[r.index(x, 1)].y = 3.0f;  // on its plane: no light either
  for (int x = 0; x < 8; ++x) r.covered[r.index(x, 2)] = 0;
  for (bool cbrt : {false, true}) {
    VisibilityResult v = cbrt ? traceCbrt(embree, t.scene, t.light, r, CbrtSettings{})
                              : traceReference(embree, t.light, r, ReferenceSettings{});
    expectValid(v, r, 1024);
    EXPECT_EQ(v.stats.raysTotal, 0u);
    EXPECT_EQ(v.stats.shadedPixels, 0);
    for (int y = 0; y < 8; ++y)
      for (int x = 0; x < 8; ++x) {
        EXPECT_EQ(v.attenuation.at(x, y, 0), 0.0f);
        EXPECT_EQ(v.irradianceRatio.at(x, y, 0), 0.0f);
        EXPECT_EQ(v.attenuation.at(x, y, 1), y == 2 ? 0.0f : 1.0f);
      }
  }
}

// Brute-force numeric integration over the light with analytic visibility past the square.
struct Numeric {
  double att = 0.0, ratio = 0.0;
};
Numeric integrateSquare(const scene::Light& light, const glm::vec3& p) {
  const int n = 400;
  double sumV = 0.0, sumW = 0.0, sumWV = 0.0;
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      glm::dvec3 l(light.pointAt({(i + 0.5f) / n, (j + 0.5f) / n}));
      glm::dvec3 d = l - glm::dvec3(p);
      double t = (1.0 - p.y) / d.y;  // the occluder's plane y = 1
      glm::dvec3 x = glm::dvec3(p) + t * d;
      bool visible = !(t > 0 && t < 1 && std::abs(x.x) <= 0.5 && std::abs(x.z) <= 0.5);
      double r2 = glm::dot(d, d);
      double w = std::max(d.y, 0.0) * std::max(d.y, 0.0) / (r2 * r2);  // normal +y, light faces -y
      sumV += visible;
      sumW += w;
      sumWV += visible * w;
    }
  return {sumV / (n * n), sumWV / sumW};
}

TEST(Reference, IrradianceRatioWeighsCellsByTheirIrradiance) {
  testing::TestScene t = testing::squareOccluderScene(1);
  t.receivers = testing::gridReceivers(-2, 2, 0.2f, 0.2f, 0, 48, 1);  // a row across the penumbra
  EmbreeScene embree(t.scene);
  VisibilityResult r = traceReference(embree, t.light, t.receivers, {32, 3});
  int penumbra = 0;
  for (int x = 0; x < 48; ++x) {
    Numeric num = integrateSquare(t.light, t.receivers.position[x]);
    float att = r.attenuation.at(x, 0, 0), ratio = r.irradianceRatio.at(x, 0, 0);
    EXPECT_NEAR(ratio, num.ratio, 0.01) << x;
    EXPECT_NEAR(att, num.att, 0.01) << x;
    if (std::abs(num.ratio - num.att) > 0.01) {
      ++penumbra;
      // Beside the occluder the visible part of the light is the part nearer to p (larger
      // cos and smaller r): the ratio exceeds ATT, as the integral says.
      EXPECT_EQ(ratio > att, num.ratio > num.att) << x << ": ratio " << ratio << " att " << att;
    }
    if (num.att == 1.0) {
      EXPECT_EQ(ratio, 1.0f) << x;
    }
  }
  EXPECT_GE(penumbra, 6);
}

TEST(Reference, DeterministicForASeedAtAnyThreadCount) {
  testing::TestScene t = testing::widePenumbraScene(48);
  EmbreeScene embree(t.scene);
  CbrtSettings cs;
  cs.depth.resolution = 512;
  VisibilityResult a = traceCbrt(embree, t.scene, t.light, t.receivers, cs);
  VisibilityResult b;
  {
    tbb::global_control one(tbb::global_control::max_allowed_parallelism, 1);
    b = traceCbrt(embree, t.scene, t.light, t.receivers, cs);
  }
  EXPECT_EQ(a.attenuation.data(), b.attenuation.data());
  EXPECT_EQ(a.irradianceRatio.data(), b.irradianceRatio.data());
  EXPECT_EQ(a.raysPerPixel.data(), b.raysPerPixel.data());
  cs.seed = 2;
  VisibilityResult c = traceCbrt(embree, t.scene, t.light, t.receivers, cs);
  EXPECT_NE(a.attenuation.data(), c.attenuation.data());
  VisibilityResult d = traceReference(embree, t.light, t.receivers, {16, 5});
  VisibilityResult e = traceReference(embree, t.light, t.receivers, {16, 5});
  EXPECT_EQ(d.attenuation.data(), e.attenuation.data());
}

// The progress contract (raytrace/visibility.h): fractions in [0, 1] that never decrease, on
// the caller's thread, at most about every 100 ms and not at all for runs shorter than that.
// So that the callback must be called whatever the machine's speed, the workload (receivers x
// K^2 = 1600 rays) grows until the trace lasts at least 1 s, ten reporting intervals; then
// there must be at least one report, and no more than one per 100 ms of the call.
TEST(Reference, ReportsProgressOnTheCallersThreadAndCancels) {
  const std::thread::id caller = std::this_thread::get_id();
  std::vector<float> fractions;
  bool sameThread = true;
  ProgressCallback record = [&](float f) {
    sameThread = sameThread && std::this_thread::get_id() == caller;
    fractions.push_back(f);
    return true;
  };
  constexpr double kMinMs = 1000.0;
  int res = 128;
  double wallMs = 0.0, tracingMs = 0.0;
  for (int attempt = 0; attempt < 6; ++attempt) {
    fractions.clear();
    sameThread = true;
    testing::TestScene big = testing::squareOccluderScene(res);
    EmbreeScene embree(big.scene);
    const auto start = std::chrono::steady_clock::now();
    VisibilityResult r = traceReference(embree, big.light, big.receivers, {40, 1}, record);
    wallMs = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count();
    tracingMs = r.stats.tracingMs;
    std::printf("progress: %dx%d receivers, K = 40: %zu reports in %.0f ms (call %.0f ms)\n", res, res,
                fractions.size(), tracingMs, wallMs);
    if (tracingMs >= kMinMs || res >= 2048) break;
    // The work grows as res^2: aim at twice the minimum.
    res = std::min(2048, static_cast<int>(std::ceil(res * std::sqrt(2.0 * kMinMs / std::max(tracingMs, 1.0)))));
  }
  ASSERT_GE(tracingMs, kMinMs) << "the trace could not be made to last 1 s";
  EXPECT_TRUE(sameThread);
  ASSERT_FALSE(fractions.empty()) << "no progress report in a " << tracingMs << " ms trace";
  EXPECT_LE(static_cast<double>(fractions.size()), wallMs / 100.0 + 1.0) << "reported more often than every 100 ms";
  EXPECT_TRUE(std::is_sorted(fractions.begin(), fractions.end()));
  for (float f : fractions) EXPECT_TRUE(f >= 0.0f && f <= 1.0f) << f;
  EXPECT_GT(fractions.back(), 0.0f) << "no progress in " << fractions.size() << " reports";

  testing::TestScene t = testing::squareOccluderScene(128);
  EmbreeScene embree(t.scene);
  int calls = 0;
  ProgressCallback cancel = [&](float) { ++calls; return false; };
  EXPECT_THROW(traceReference(embree, t.light, t.receivers, {64, 1}, cancel), Cancelled);
  EXPECT_EQ(calls, 1);
  CbrtSettings cs;
  cs.coherence.enabled = false;
  EXPECT_THROW(traceCbrt(embree, t.scene, t.light, t.receivers, cs, cancel), Cancelled);
}

}  // namespace
}  // namespace penumbra::raytrace
