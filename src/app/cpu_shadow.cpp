// computeCpuShadow: G-buffer receivers -> raytrace integrators -> light 0's shadow factor.
#include "app/cpu_shadow.h"

#include "app/progress_bar.h"
#include "core/error.h"
#include "core/timer.h"
#include "raytrace/embree_scene.h"
#include "raytrace/primary_hits.h"
#include "raytrace/trace_light.h"

namespace penumbra::app {

CpuShadowResult computeCpuShadow(const scene::Scene& scene, render::Renderer& renderer,
                                 const shadow::ShadowSettings& s, const scene::Camera& camera, int width,
                                 int height, bool irradianceRatio, bool compareBruteForce) {
  // Primary visibility from the rasterized G-buffer, so every method sees the same points.
  renderer.renderFrame(camera, width, height);
  raytrace::Receivers receivers = raytrace::receiversFromImages(renderer.readPositions(), renderer.readNormals());
  CpuShadowResult out;
  Stopwatch bvh;
  raytrace::EmbreeScene embree(scene);
  double bvhMs = bvh.elapsedMs();
  raytrace::refineReceivers(embree, camera, receivers);  // exact points and their error bounds

  const scene::Light& light = scene.lights.at(0);
  ProgressBar bar(s.method == shadow::Method::kRaytrace ? "raytrace" : "cbrt");
  raytrace::ProgressCallback progress = [&](float f) { return bar.update(f); };
  raytrace::VisibilityResult v;
  try {
    v = raytrace::traceLight(embree, scene, light, receivers, s.method, s, progress);
  } catch (const raytrace::Cancelled&) {
    bar.finish();
    throw Interrupted("interrupted: no file written");
  }
  bar.finish();
  out.factor = irradianceRatio ? v.irradianceRatio : v.attenuation;
  out.rays = v.raysPerPixel;
  out.precomputeMs = bvhMs + v.stats.depthImagesMs;
  out.traceMs = v.stats.tracingMs;
  const int cells = s.lightCells * s.lightCells;
  if (compareBruteForce && s.method == shadow::Method::kCbrt && s.coherence) {
    // The speed-up over brute force with the same tracer, measured: the same run, coherence off.
    raytrace::CbrtSettings bs = raytrace::cbrtSettings(s);
    bs.coherence = false;
    ProgressBar bruteBar("brute force");
    raytrace::VisibilityResult b;
    try {
      b = raytrace::traceCbrt(embree, scene, light, receivers, bs, [&](float f) { return bruteBar.update(f); });
    } catch (const raytrace::Cancelled&) {
      throw Interrupted("interrupted: no file written");
    }
    out.stats["brute_force"] = {{"tracing_ms", b.stats.tracingMs},
                                {"rays_per_pixel_mean", b.stats.raysPerPixelMean},
                                {"speedup", v.stats.tracingMs > 0 ? b.stats.tracingMs / v.stats.tracingMs : 0.0}};
  }
  out.stats["rays"] = {{"total", v.stats.raysTotal},
                       {"per_pixel_mean", v.stats.raysPerPixelMean},
                       {"per_pixel_max", v.stats.raysPerPixelMax},
                       {"cells", cells},
                       {"shaded_pixels", v.stats.shadedPixels},
                       {"ray_ratio_vs_brute_force",
                        v.stats.raysPerPixelMean > 0 ? cells / v.stats.raysPerPixelMean : 0.0}};
  out.stats["cpu_ms"] = {{"bvh", bvhMs}, {"depth_images", v.stats.depthImagesMs}, {"tracing", v.stats.tracingMs}};
  return out;
}

}  // namespace penumbra::app
