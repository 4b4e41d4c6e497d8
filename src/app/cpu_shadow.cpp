// computeCpuShadow: the renderer's CPU passes with progress bars, and their statistics as JSON.
#include "app/cpu_shadow.h"

#include <memory>

#include "app/progress_bar.h"
#include "core/error.h"
#include "core/timer.h"
#include "raytrace/embree_scene.h"
#include "raytrace/trace_light.h"
#include "render/cpu_pass.h"

namespace penumbra::app {

CpuShadowResult computeCpuShadow(const scene::Scene& scene, render::Renderer& renderer,
                                 const shadow::ShadowSettings& s, const scene::Camera& camera, int width,
                                 int height, bool irradianceRatio, bool compareBruteForce, int lightIndex,
                                 int traceBegin, int traceEnd) {
  renderer.setSettings(s);
  CpuShadowResult out;
  Stopwatch bvh;
  raytrace::EmbreeScene embree(scene);
  raytrace::prepareForTracing(embree, s.method, s);
  const double bvhMs = bvh.elapsedMs();
  std::vector<std::unique_ptr<ProgressBar>> bars;
  const std::string name = s.method == shadow::Method::kRaytrace ? "raytrace" : "cbrt";
  render::CpuPassResult traced;
  try {
    traced = render::runCpuPasses(renderer, embree, camera, width, height, [&](int l) {
      if (!bars.empty()) bars.back()->finish();
      bars.push_back(std::make_unique<ProgressBar>(name + (scene.lights.size() > 1 ? " light " + std::to_string(l) : "")));
      ProgressBar* bar = bars.back().get();
      return raytrace::ProgressCallback([bar](float f) { return bar->update(f); });
    }, traceBegin, traceEnd);
  } catch (const raytrace::Cancelled&) {
    if (!bars.empty()) bars.back()->finish();
    throw Interrupted("interrupted: no file written");
  }
  if (!bars.empty()) bars.back()->finish();

  render::CpuShadow gathered = render::gatherCpuShadow(renderer, traced, irradianceRatio);
  nlohmann::json perLight = nlohmann::json::array();
  const int cells = s.lightCells * s.lightCells;
  int bruteForceRays = 0;  // per pixel, every traced light: its cells, or 1 for a centre ray
  for (size_t l = 0; l < traced.lights.size(); ++l) {
    const raytrace::Stats& st = traced.lights[l].result.stats;
    if (traced.lights[l].traced()) {
      const int lightCells = traced.lights[l].trace == render::CpuTrace::kCentre ? 1 : cells;
      bruteForceRays += lightCells;
      perLight.push_back({{"rays_per_pixel_mean", st.raysPerPixelMean},
                          {"cells", lightCells},
                          {"tracing_ms", st.tracingMs},
                          {"unblocked_pixels", st.unblockedPixels}});
    } else {
      perLight.push_back(nullptr);
    }
  }
  out.factors = gathered.factors;
  PENUMBRA_CHECK(lightIndex >= 0 && lightIndex < static_cast<int>(gathered.factors.size()), "light index");
  out.factor = gathered.factors[lightIndex];
  out.rays = std::move(gathered.rays);
  const raytrace::Stats& total = gathered.total;
  const double depthMs = total.depthImagesMs;
  out.traceMs = total.tracingMs;
  out.precomputeMs = bvhMs + depthMs;
  if (compareBruteForce && s.method == shadow::Method::kCbrt && s.coherence &&
      traced.lights[lightIndex].trace == render::CpuTrace::kCells) {
    // The speed-up over brute force with the same tracer, measured: the same run, coherence off.
    raytrace::CbrtSettings bs = raytrace::cbrtSettings(s);
    bs.coherence.enabled = false;
    ProgressBar bruteBar("brute force");
    raytrace::VisibilityResult b;
    const double tracedMs = traced.lights[lightIndex].result.stats.tracingMs;
    try {
      b = raytrace::traceCbrt(embree, scene, renderer.lights()[lightIndex], traced.receivers, bs,
                              [&](float f) { return bruteBar.update(f); });
    } catch (const raytrace::Cancelled&) {
      throw Interrupted("interrupted: no file written");
    }
    out.stats["brute_force"] = {{"tracing_ms", b.stats.tracingMs},
                                {"rays_per_pixel_mean", b.stats.raysPerPixelMean},
                                {"speedup", tracedMs > 0 ? b.stats.tracingMs / tracedMs : 0.0}};
  }
  out.stats["rays"] = {{"total", total.raysTotal},
                       {"per_pixel_mean", total.raysPerPixelMean},
                       {"per_pixel_max", total.raysPerPixelMax},
                       {"cells", cells},
                       {"shaded_pixels", total.shadedPixels},
                       {"ray_ratio_vs_brute_force", total.raysPerPixelMean > 0 ? bruteForceRays / total.raysPerPixelMean : 0.0},
                       {"per_light", perLight}};
  out.stats["cpu_ms"] = {{"bvh", bvhMs}, {"depth_images", depthMs}, {"tracing", out.traceMs}};
  return out;
}

}  // namespace penumbra::app
