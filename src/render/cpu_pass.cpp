// runCpuPasses: G-buffer receivers -> raytrace integrators -> the renderer's shadow inputs.
#include "render/cpu_pass.h"

#include <algorithm>

#include "core/error.h"
#include "raytrace/primary_hits.h"
#include "raytrace/trace_light.h"

namespace penumbra::render {

std::vector<CpuTrace> cpuTracedLights(const shadow::RenderPlan& plan) {
  std::vector<CpuTrace> t;
  for (const shadow::LightPlan& lp : plan.lights)
    t.push_back(lp.pass != shadow::ShadowPass::kCpu ? CpuTrace::kNo : lp.centreRay ? CpuTrace::kCentre : CpuTrace::kCells);
  return t;
}

std::vector<CpuPassResult::Light> traceCpuLights(const raytrace::EmbreeScene& embree, const scene::Scene& scene,
                                                 const std::vector<scene::Light>& lights,
                                                 const std::vector<CpuTrace>& traced, const raytrace::Receivers& receivers,
                                                 const shadow::ShadowSettings& s,
                                                 const std::function<raytrace::ProgressCallback(int)>& progress) {
  PENUMBRA_CHECK(shadow::isCpuMethod(s.method), "traceCpuLights needs raytrace or cbrt");
  PENUMBRA_CHECK(traced.size() == lights.size(), "traceCpuLights: one flag per light");
  std::vector<CpuPassResult::Light> out(lights.size());
  for (size_t l = 0; l < lights.size(); ++l) {
    if (traced[l] == CpuTrace::kNo) continue;
    raytrace::ProgressCallback cb = progress ? progress(static_cast<int>(l)) : raytrace::ProgressCallback{};
    out[l].result =
        raytrace::traceLight(embree, scene, lights[l], receivers, s.method, s, traced[l] == CpuTrace::kCentre, cb);
    out[l].trace = traced[l];
  }
  return out;
}

CpuPassResult runCpuPasses(Renderer& renderer, const raytrace::EmbreeScene& embree, const scene::Camera& camera,
                           int width, int height, const std::function<raytrace::ProgressCallback(int)>& progress,
                           int traceBegin, int traceEnd) {
  PENUMBRA_CHECK(shadow::isCpuMethod(renderer.settings().method), "runCpuPasses needs raytrace or cbrt");
  // Primary visibility from the rasterized G-buffer, so every method sees the same points.
  renderer.renderFrame(camera, width, height);
  CpuPassResult out;
  out.receivers = raytrace::receiversFromImages(renderer.readPositions(), renderer.readNormals());
  raytrace::refineReceivers(embree, camera, out.receivers);  // exact points and their error bounds
  out.receivers.traceBegin = traceBegin;
  out.receivers.traceEnd = traceEnd;
  out.lights = traceCpuLights(embree, renderer.scene(), renderer.lights(), cpuTracedLights(renderer.plan()),
                              out.receivers, renderer.settings(), progress);
  for (size_t l = 0; l < out.lights.size(); ++l)
    if (out.lights[l].traced())
      renderer.setShadowImage(static_cast<int>(l), out.lights[l].result.visibleAbove.channel(0));
  return out;
}

CpuShadow gatherCpuShadow(const Renderer& renderer, const CpuPassResult& traced, bool irradianceRatio) {
  const int w = renderer.frameWidth(), h = renderer.frameHeight();
  CpuShadow out;
  out.rays = Image(w, h, {"Y"});
  Image unshadowed;  // Y = A = coverage, made when a light needs it
  for (const CpuPassResult::Light& l : traced.lights) {
    out.traced.push_back(l.traced());
    if (!l.traced()) {
      if (unshadowed.width() == 0) {
        const Image pos = renderer.readPositions();
        unshadowed = Image(w, h, {"Y", "A"});
        for (int y = 0; y < h; ++y)
          for (int x = 0; x < w; ++x) unshadowed.at(x, y, 0) = unshadowed.at(x, y, 1) = pos.at(x, y, 3);
      }
      out.factors.push_back(unshadowed);
      continue;
    }
    const raytrace::VisibilityResult& v = l.result;
    out.factors.push_back(irradianceRatio ? v.irradianceRatio : v.attenuation);
    for (size_t i = 0; i < out.rays.data().size(); ++i) out.rays.data()[i] += v.raysPerPixel.data()[i];
    raytrace::Stats& t = out.total;
    t.raysTotal += v.stats.raysTotal;
    t.raysPerPixelMean += v.stats.raysPerPixelMean;
    t.raysPerPixelMax = std::max(t.raysPerPixelMax, v.stats.raysPerPixelMax);
    t.shadedPixels = std::max(t.shadedPixels, v.stats.shadedPixels);
    t.depthImagesMs += v.stats.depthImagesMs;
    t.tracingMs += v.stats.tracingMs;
  }
  return out;
}

}  // namespace penumbra::render
