// raytrace_bench: rays per pixel and times of CBRT against brute force, side by side.
// Not a test: run by hand (build/tests/raytrace/raytrace_bench [resolution [subdivisions [embree]]];
// a third argument "embree" skips the image tracer, whose brute force takes most of the run).
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <string>

#include "core/timer.h"
#include "raytrace/cbrt.h"
#include "test_scenes.h"

using namespace penumbra;
using namespace penumbra::raytrace;

namespace {

// Process CPU time: shared machines make wall time noisy; CPU time shows the work done.
double cpuMs() {
  timespec t;
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &t);
  return t.tv_sec * 1e3 + t.tv_nsec * 1e-6;
}

struct Run {
  VisibilityResult result;
  double wallMs = 0.0, cpuMs = 0.0;
};

Run run(const EmbreeScene& embree, const testing::TestScene& t, const CbrtSettings& s) {
  Run r;
  Stopwatch clock;
  double c0 = cpuMs();
  r.result = traceCbrt(embree, t.scene, t.light, t.receivers, s);
  r.wallMs = clock.elapsedMs();
  r.cpuMs = cpuMs() - c0;
  return r;
}

void print(const char* name, const Run& r, const Run* brute) {
  const Stats& st = r.result.stats;
  std::printf("  %-36s rays/px %6.1f (max %3d)  depth img %6.0f ms  tracing %7.0f ms  wall %7.0f ms  cpu %7.0f ms", name,
              st.raysPerPixelMean, st.raysPerPixelMax, st.depthImagesMs, st.tracingMs, r.wallMs, r.cpuMs);
  if (brute) {
    testing::ImageError e = testing::compareY(r.result.attenuation, brute->result.attenuation);
    std::printf("  err mean %.5f p99 %.4f", e.mean, e.p99);
  }
  std::printf("\n");
}

// Splits every triangle into four, n times: the same surfaces with 4^n times the triangles.
void subdivide(scene::Scene& s, int n) {
  for (scene::Mesh& m : s.meshes)
    for (int k = 0; k < n; ++k) {
      std::vector<uint32_t> idx;
      for (size_t t = 0; t + 2 < m.indices.size(); t += 3) {
        uint32_t a = m.indices[t], b = m.indices[t + 1], c = m.indices[t + 2];
        auto mid = [&](uint32_t i, uint32_t j) {
          m.positions.push_back(0.5f * (m.positions[i] + m.positions[j]));
          if (!m.normals.empty()) m.normals.push_back(m.normals[i]);
          if (!m.uvs.empty()) m.uvs.push_back(0.5f * (m.uvs[i] + m.uvs[j]));
          return static_cast<uint32_t>(m.positions.size() - 1);
        };
        uint32_t ab = mid(a, b), bc = mid(b, c), ca = mid(c, a);
        idx.insert(idx.end(), {a, ab, ca, ab, b, bc, ca, bc, c, ab, bc, ca});
      }
      m.indices = std::move(idx);
    }
}

void bench(const testing::TestScene& t, bool allRules, bool imageTracer) {
  Stopwatch bvhClock;
  EmbreeScene embree(t.scene);
  const double embreeMs = bvhClock.elapsedMs();
  bvhClock.reset();
  embree.occluders();  // shaft culling's BVH, built once per scene as the app does, not in a run's tracing
  const double occludersMs = bvhClock.elapsedMs();
  std::printf("\nscene %s: %d x %d receivers, %zu triangles, 2 x 2 m light, 16 x 16 cells, 4 depth images of 1024^2\n"
              " BVH builds (once per scene): Embree %.0f ms, occluders (shaft culling) %.0f ms\n",
              t.name.c_str(), t.receivers.width, t.receivers.height, embree.triangleCount(), embreeMs, occludersMs);
  CbrtSettings s;
  s.coherence.enabled = false;
  s.tracer = TracerKind::kEmbree;
  Run bruteEmbree = run(embree, t, s);
  Run bruteImage;
  if (imageTracer) {
    s.tracer = TracerKind::kImage;
    bruteImage = run(embree, t, s);
  }

  struct Rule {
    const char* name;
    BorderRule border;
    bool twoNeighbours;
  };
  const Rule rules[] = {{"paper: all border, prev. pixel", BorderRule::kAll, false},
                        {"all border, two neighbours", BorderRule::kAll, true},
                        {"strided border, prev. pixel", BorderRule::kStrided, false},
                        {"strided border, two nb. (default)", BorderRule::kStrided, true}};
  // The default CBRT without shaft culling (a tile nothing can shadow is then traced as well).
  CbrtSettings unculled;
  unculled.tracer = TracerKind::kEmbree;
  unculled.coherence.shaftCulling = false;
  Run cbrtUnculled = run(embree, t, unculled);
  Run cbrt[2];
  for (int k = 0; k < (imageTracer ? 2 : 1); ++k) {
    const TracerKind tracer = k == 0 ? TracerKind::kEmbree : TracerKind::kImage;
    const Run& brute = k == 0 ? bruteEmbree : bruteImage;
    std::printf(" %s tracer\n", k == 0 ? "Embree" : "image-based");
    print("brute force", brute, nullptr);
    for (const Rule& rule : rules) {
      if (!allRules && !(rule.border == BorderRule::kStrided && rule.twoNeighbours)) continue;
      CbrtSettings c;
      c.tracer = tracer;
      c.coherence.borderRule = rule.border;
      c.coherence.twoNeighbourPrediction = rule.twoNeighbours;
      Run r = run(embree, t, c);
      print(rule.name, r, &brute);
      if (rule.border == BorderRule::kStrided && rule.twoNeighbours) cbrt[k] = std::move(r);
    }
    if (k == 0) print("default, no shaft culling", cbrtUnculled, &brute);
  }
  const Run &cbrtEmbree = cbrt[0], &cbrtImage = cbrt[1];
  auto perRayUs = [](const Run& r) { return 1e3 * r.result.stats.tracingMs / r.result.stats.raysTotal; };
  std::printf(" summary (default CBRT settings)\n");
  std::printf("  shaft culling: %lld of %lld shaded pixels without rays; CBRT on Embree %.0f ms against %.0f ms without it\n",
              static_cast<long long>(cbrt[0].result.stats.unblockedPixels),
              static_cast<long long>(cbrt[0].result.stats.shadedPixels), cbrt[0].result.stats.tracingMs,
              cbrtUnculled.result.stats.tracingMs);
  if (!imageTracer) {
    std::printf("  CBRT-on-Embree vs brute-force Embree: rays x%.3f, tracing %.0f vs %.0f ms (x%.2f faster)\n",
                cbrtEmbree.result.stats.raysPerPixelMean / bruteEmbree.result.stats.raysPerPixelMean,
                cbrtEmbree.result.stats.tracingMs, bruteEmbree.result.stats.tracingMs,
                bruteEmbree.result.stats.tracingMs / cbrtEmbree.result.stats.tracingMs);
    return;
  }
  std::printf("  CBRT / brute force, same tracer: Embree rays x%.3f tracing time x%.3f | image rays x%.3f tracing time x%.3f"
              " (wall incl. depth images x%.3f)\n",
              cbrtEmbree.result.stats.raysPerPixelMean / bruteEmbree.result.stats.raysPerPixelMean,
              cbrtEmbree.result.stats.tracingMs / bruteEmbree.result.stats.tracingMs,
              cbrtImage.result.stats.raysPerPixelMean / bruteImage.result.stats.raysPerPixelMean,
              cbrtImage.result.stats.tracingMs / bruteImage.result.stats.tracingMs, cbrtImage.wallMs / bruteImage.wallMs);
  std::printf("  CBRT-on-Embree vs brute-force Embree: wall %.0f vs %.0f ms (x%.2f faster), cpu %.0f vs %.0f ms\n",
              cbrtEmbree.wallMs, bruteEmbree.wallMs, bruteEmbree.wallMs / cbrtEmbree.wallMs, cbrtEmbree.cpuMs,
              bruteEmbree.cpuMs);
  std::printf("  CBRT-on-images vs brute-force Embree: wall %.0f vs %.0f ms (x%.2f faster)\n", cbrtImage.wallMs,
              bruteEmbree.wallMs, bruteEmbree.wallMs / cbrtImage.wallMs);
  std::printf("  time per ray (wall, 2 threads): brute force image %.3f us vs Embree %.3f us (8-wide packets); "
              "CBRT image %.3f us vs Embree %.3f us (single rays)\n",
              perRayUs(bruteImage), perRayUs(bruteEmbree), perRayUs(cbrtImage), perRayUs(cbrtEmbree));
  testing::ImageError e = testing::compareY(bruteImage.result.attenuation, bruteEmbree.result.attenuation);
  std::printf("  image vs Embree ATT, brute force: mean %.5f (signed %+.5f, + = light leaks) p99 %.4f\n", e.mean,
              e.meanSigned, e.p99);
}

}  // namespace

int main(int argc, char** argv) {
  const int res = argc > 1 ? std::atoi(argv[1]) : 256;
  const int subdivisions = argc > 2 ? std::atoi(argv[2]) : 7;
  const bool imageTracer = !(argc > 3 && std::string(argv[3]) == "embree");
  testing::TestScene t = testing::widePenumbraScene(res);
  bench(t, true, imageTracer);
  // The same surfaces, finely tessellated: Embree's cost grows with the triangle count, the
  // image tracer's does not (only the depth images' rendering does).
  subdivide(t.scene, subdivisions);
  t.name += " tessellated";
  bench(t, false, imageTracer);
  return 0;
}
