// runCpuPasses: G-buffer receivers -> raytrace integrators -> the renderer's shadow inputs.
#include "render/cpu_pass.h"

#include "core/error.h"
#include "raytrace/primary_hits.h"
#include "raytrace/trace_light.h"

namespace penumbra::render {

std::vector<bool> cpuTracedLights(const shadow::RenderPlan& plan) {
  std::vector<bool> t;
  for (const shadow::LightPlan& lp : plan.lights) t.push_back(lp.pass == shadow::ShadowPass::kCpu);
  return t;
}

std::vector<CpuPassResult::Light> traceCpuLights(const raytrace::EmbreeScene& embree, const scene::Scene& scene,
                                                 const std::vector<scene::Light>& lights,
                                                 const std::vector<bool>& traced, const raytrace::Receivers& receivers,
                                                 const shadow::ShadowSettings& s,
                                                 const std::function<raytrace::ProgressCallback(int)>& progress) {
  PENUMBRA_CHECK(shadow::isCpuMethod(s.method), "traceCpuLights needs raytrace or cbrt");
  PENUMBRA_CHECK(traced.size() == lights.size(), "traceCpuLights: one flag per light");
  std::vector<CpuPassResult::Light> out(lights.size());
  for (size_t l = 0; l < lights.size(); ++l) {
    if (!traced[l]) continue;
    raytrace::ProgressCallback cb = progress ? progress(static_cast<int>(l)) : raytrace::ProgressCallback{};
    out[l].result = raytrace::traceLight(embree, scene, lights[l], receivers, s.method, s, cb);
    out[l].traced = true;
  }
  return out;
}

CpuPassResult runCpuPasses(Renderer& renderer, const raytrace::EmbreeScene& embree, const scene::Camera& camera,
                           int width, int height, const std::function<raytrace::ProgressCallback(int)>& progress) {
  PENUMBRA_CHECK(shadow::isCpuMethod(renderer.settings().method), "runCpuPasses needs raytrace or cbrt");
  // Primary visibility from the rasterized G-buffer, so every method sees the same points.
  renderer.renderFrame(camera, width, height);
  CpuPassResult out;
  out.receivers = raytrace::receiversFromImages(renderer.readPositions(), renderer.readNormals());
  raytrace::refineReceivers(embree, camera, out.receivers);  // exact points and their error bounds
  out.lights = traceCpuLights(embree, renderer.scene(), renderer.lights(), cpuTracedLights(renderer.plan()),
                              out.receivers, renderer.settings(), progress);
  for (size_t l = 0; l < out.lights.size(); ++l)
    if (out.lights[l].traced)
      renderer.setShadowImage(static_cast<int>(l), out.lights[l].result.attenuation.channel(0));
  return out;
}

}  // namespace penumbra::render
