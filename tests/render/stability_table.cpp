// Not a test: the README's stability table. For each scene file given, every method's mean
// (and p99) |ATT error| against the independent double-precision tracer at the same receivers
// and light points (tests/raytrace/double_tracer.h), at 320 x 240 with K = 32.
#include <cstdio>

#include "../raytrace/double_tracer.h"
#include "../raytrace/test_scenes.h"
#include "hard_cases_common.h"
#include "raytrace/embree_scene.h"
#include "raytrace/light_cells.h"
#include "scene/load.h"

using namespace penumbra;

int main(int argc, char** argv) {
  if (argc < 2) {
    std::fprintf(stderr, "usage: stability_table SCENE...\n");
    return 2;
  }
  const int w = 320, h = 240, k = 32;
  std::printf("| scene (320 x 240, ATT error against the double tracer, K = 32) | raytrace | cbrt (default: Embree) | cbrt --tracer image | lam N = 256 |\n");
  std::printf("| --- | --- | --- | --- | --- |\n");
  for (int a = 1; a < argc; ++a) {
    const scene::Scene s = scene::loadScene(argv[a]);
    // The receivers every method sees: the G-buffer, re-intersected (as the CPU methods use it).
    const raytrace::EmbreeScene embree(s);
    const raytrace::Receivers recv =
        test::hc::cpuReceivers(s, test::hc::renderAny(s, test::hc::settingsFor(shadow::Method::kNone), w, h), embree);
    raytrace::LightCells cells(s.lights[0], k, 1);
    const Image exact = raytrace::testing::referenceAttenuation(raytrace::testing::DoubleTracer(s), s.lights[0], recv,
                                                                cells.points());
    std::printf("| %s |", argv[a]);
    for (int m = 0; m < 4; ++m) {
      shadow::ShadowSettings st = test::hc::settingsFor(m == 0 ? shadow::Method::kRaytrace
                                                        : m == 3 ? shadow::Method::kLam
                                                                 : shadow::Method::kCbrt);
      st.lightCells = k;
      st.embreeTracer = m != 2;  // column 2: the paper's depth-image tracer
      st.lightSamples = 256;
      const Image att = test::hc::renderAny(s, st, w, h).att;
      raytrace::testing::ImageError e = raytrace::testing::compareY(att, exact);
      std::printf(" %.4f (p99 %.3f) |", e.mean, e.p99);
      std::fflush(stdout);
    }
    std::printf("\n");
  }
  return 0;
}
