// traceCbrt: coherence sampling against brute force on the same cells and samples, both tracers.
#include "raytrace/cbrt.h"

#include <gtest/gtest.h>

#include <cstdio>

#include "raytrace/embree_scene.h"
#include "test_scenes.h"

namespace penumbra::raytrace {
namespace {

using testing::TestScene;

const char* tracerName(TracerKind k) { return k == TracerKind::kImage ? "image" : "embree"; }


class CbrtScenes : public ::testing::TestWithParam<testing::SceneCase> {};

TEST_P(CbrtScenes, CoherenceMatchesBruteForceOnBothTracers) {
  TestScene t = GetParam().make(64);
  EmbreeScene embree(t.scene);
  for (TracerKind tracer : {TracerKind::kImage, TracerKind::kEmbree}) {
    CbrtSettings s;
    s.tracer = tracer;
    s.coherence.enabled = false;
    VisibilityResult brute = traceCbrt(embree, t.scene, t.light, t.receivers, s);
    // The paper's rule (every border cell, previous-pixel prediction) and the default one.
    for (BorderRule rule : {BorderRule::kAll, BorderRule::kStrided}) {
      s.coherence.enabled = true;
      s.coherence.borderRule = rule;
      s.coherence.twoNeighbourPrediction = rule == BorderRule::kStrided;
      VisibilityResult cbrt = traceCbrt(embree, t.scene, t.light, t.receivers, s);
      testing::expectValid(cbrt, t.receivers, 256);
      testing::ImageError e = testing::compareY(cbrt.attenuation, brute.attenuation);
      std::printf("[%s %s %s] rays/pixel %.1f of %d (brute %.1f, ratio %.3f), |ATT err| mean %.5f p99 %.4f max %.3f\n",
                  t.name.c_str(), tracerName(tracer), rule == BorderRule::kAll ? "paper rule" : "strided border, two neighbours",
                  cbrt.stats.raysPerPixelMean, s.cells * s.cells, brute.stats.raysPerPixelMean,
                  cbrt.stats.raysPerPixelMean / brute.stats.raysPerPixelMean, e.mean, e.p99, e.max);
      bool ok = e.mean <= 0.005 && e.p99 <= 0.05;
      EXPECT_TRUE(ok) << t.name << " " << tracerName(tracer) << ": mean " << e.mean << " p99 " << e.p99 << "\n"
                      << testing::writeDiagnostic(t.name + "_" + tracerName(tracer) + "_cbrt", cbrt.attenuation,
                                                  brute.attenuation);
      EXPECT_LT(cbrt.stats.raysPerPixelMean, brute.stats.raysPerPixelMean);
    }
  }
}

TEST_P(CbrtScenes, ImageTracerMatchesEmbree) {
  TestScene t = GetParam().make(64);
  EmbreeScene embree(t.scene);
  CbrtSettings s;
  s.coherence.enabled = false;
  s.tracer = TracerKind::kEmbree;
  VisibilityResult exact = traceCbrt(embree, t.scene, t.light, t.receivers, s);
  s.tracer = TracerKind::kImage;
  VisibilityResult image = traceCbrt(embree, t.scene, t.light, t.receivers, s);
  testing::ImageError e = testing::compareY(image.attenuation, exact.attenuation);
  std::printf("[%s] image vs embree, coherence off: |ATT err| mean %.5f (signed %+.5f: + = leaks) p99 %.4f max %.3f\n",
              t.name.c_str(), e.mean, e.meanSigned, e.p99, e.max);
  EXPECT_LE(e.mean, 0.01) << testing::writeDiagnostic(t.name + "_image_vs_embree", image.attenuation,
                                                       exact.attenuation);
}

INSTANTIATE_TEST_SUITE_P(Scenes, CbrtScenes,
                         ::testing::ValuesIn(testing::kSceneCases),
                         [](const ::testing::TestParamInfo<testing::SceneCase>& i) { return std::string(i.param.name); });

}  // namespace
}  // namespace penumbra::raytrace
