// raytrace_bench: rays per pixel and wall times of CBRT against brute force, side by side.
// Not a test: run by hand (build-rt/tests/raytrace/raytrace_bench [resolution]).
#include <cstdio>
#include <cstdlib>

#include "core/timer.h"
#include "raytrace/cbrt.h"
#include "raytrace/depth_image.h"
#include "raytrace/image_tracer.h"
#include "raytrace/light_cells.h"
#include "raytrace/reference.h"
#include "test_scenes.h"

using namespace penumbra;
using namespace penumbra::raytrace;

namespace {

struct Run {
  VisibilityResult result;
  double wallMs = 0.0;
};

Run run(const EmbreeScene& embree, const testing::TestScene& t, const CbrtSettings& s) {
  Stopwatch clock;
  Run r;
  r.result = traceCbrt(embree, t.scene, t.light, t.receivers, s);
  r.wallMs = clock.elapsedMs();
  return r;
}

void print(const char* name, const Run& r, const Run* brute) {
  const Stats& st = r.result.stats;
  std::printf("  %-34s rays/pixel %6.1f of 256 (max %3d)  depth images %7.1f ms  tracing %8.1f ms  wall %8.1f ms",
              name, st.raysPerPixelMean, st.raysPerPixelMax, st.depthImagesMs, st.tracingMs, r.wallMs);
  if (brute) {
    testing::ImageError e = testing::compareY(r.result.attenuation, brute->result.attenuation);
    std::printf("  |ATT err| mean %.5f p99 %.4f", e.mean, e.p99);
  }
  std::printf("\n");
}

}  // namespace

int main(int argc, char** argv) {
  const int res = argc > 1 ? std::atoi(argv[1]) : 256;
  testing::TestScene t = testing::widePenumbraScene(res);
  EmbreeScene embree(t.scene);
  std::printf("scene %s: %d x %d receivers, %zu triangles, 2 x 2 m light, 16 x 16 cells, 4 depth images of 1024^2\n",
              t.name.c_str(), res, res, embree.triangleCount());

  CbrtSettings s;
  s.coherence = false;
  s.tracer = TracerKind::kEmbree;
  Run bruteEmbree = run(embree, t, s);
  s.tracer = TracerKind::kImage;
  Run bruteImage = run(embree, t, s);

  struct Rule {
    const char* name;
    BorderRule border;
    bool twoNeighbours;
  };
  const Rule rules[] = {{"paper (all border, prev. pixel)", BorderRule::kAll, false},
                        {"all border, two neighbours", BorderRule::kAll, true},
                        {"strided border, prev. pixel", BorderRule::kStrided, false},
                        {"strided border, two nb (default)", BorderRule::kStrided, true}};
  Run cbrtEmbreeDefault, cbrtImageDefault;
  for (TracerKind tracer : {TracerKind::kEmbree, TracerKind::kImage}) {
    const Run& brute = tracer == TracerKind::kEmbree ? bruteEmbree : bruteImage;
    std::printf("\n%s tracer\n", tracer == TracerKind::kEmbree ? "Embree" : "image-based");
    print("brute force", brute, nullptr);
    for (const Rule& rule : rules) {
      CbrtSettings c;
      c.tracer = tracer;
      c.borderRule = rule.border;
      c.twoNeighbourPrediction = rule.twoNeighbours;
      Run r = run(embree, t, c);
      print(rule.name, r, &brute);
      if (rule.border == BorderRule::kStrided && rule.twoNeighbours)
        (tracer == TracerKind::kEmbree ? cbrtEmbreeDefault : cbrtImageDefault) = std::move(r);
    }
  }

  auto perRayUs = [](const Run& r) { return 1e3 * r.result.stats.tracingMs / r.result.stats.raysTotal; };
  std::printf("\nsummary (default CBRT settings)\n");
  std::printf("  CBRT vs brute force, Embree tracer: rays x%.3f, tracing time x%.3f (wall x%.3f)\n",
              cbrtEmbreeDefault.result.stats.raysPerPixelMean / bruteEmbree.result.stats.raysPerPixelMean,
              cbrtEmbreeDefault.result.stats.tracingMs / bruteEmbree.result.stats.tracingMs,
              cbrtEmbreeDefault.wallMs / bruteEmbree.wallMs);
  std::printf("  CBRT vs brute force, image tracer:  rays x%.3f, tracing time x%.3f (wall incl. depth images x%.3f)\n",
              cbrtImageDefault.result.stats.raysPerPixelMean / bruteImage.result.stats.raysPerPixelMean,
              cbrtImageDefault.result.stats.tracingMs / bruteImage.result.stats.tracingMs,
              cbrtImageDefault.wallMs / bruteImage.wallMs);
  std::printf("  CBRT on Embree vs brute-force Embree, wall: %.1f ms vs %.1f ms (speed-up x%.2f)\n",
              cbrtEmbreeDefault.wallMs, bruteEmbree.wallMs, bruteEmbree.wallMs / cbrtEmbreeDefault.wallMs);
  std::printf("  CBRT on images vs brute-force Embree, wall: %.1f ms vs %.1f ms (speed-up x%.2f)\n",
              cbrtImageDefault.wallMs, bruteEmbree.wallMs, bruteEmbree.wallMs / cbrtImageDefault.wallMs);
  std::printf("  time per ray, brute force (coherent batches; Embree in 8-wide packets): image %.3f us, Embree %.3f us\n",
              perRayUs(bruteImage), perRayUs(bruteEmbree));
  std::printf("  time per ray, CBRT (scattered single rays):                           image %.3f us, Embree %.3f us\n",
              perRayUs(cbrtImageDefault), perRayUs(cbrtEmbreeDefault));
  testing::ImageError leak = testing::compareY(bruteImage.result.attenuation, bruteEmbree.result.attenuation);
  std::printf("  image vs Embree, brute force: |ATT err| mean %.5f (signed %+.5f, + = light leaks) p99 %.4f\n",
              leak.mean, leak.meanSigned, leak.p99);
  return 0;
}
