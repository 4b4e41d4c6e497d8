// runCpuPasses: G-buffer receivers -> raytrace integrators -> the renderer's shadow inputs.
#include "render/cpu_pass.h"

#include "core/error.h"
#include "raytrace/primary_hits.h"
#include "raytrace/trace_light.h"

namespace penumbra::render {

CpuPassResult runCpuPasses(Renderer& renderer, const raytrace::EmbreeScene& embree, const scene::Camera& camera,
                           int width, int height, const std::function<raytrace::ProgressCallback(int)>& progress) {
  const shadow::ShadowSettings& s = renderer.settings();
  PENUMBRA_CHECK(shadow::isCpuMethod(s.method), "runCpuPasses needs raytrace or cbrt");
  // Primary visibility from the rasterized G-buffer, so every method sees the same points.
  renderer.renderFrame(camera, width, height);
  CpuPassResult out;
  out.receivers = raytrace::receiversFromImages(renderer.readPositions(), renderer.readNormals());
  raytrace::refineReceivers(embree, camera, out.receivers);  // exact points and their error bounds
  const std::vector<shadow::LightPlan>& plans = renderer.plan().lights;
  out.lights.resize(plans.size());
  for (size_t l = 0; l < plans.size(); ++l) {
    if (plans[l].pass != shadow::ShadowPass::kCpu) continue;
    raytrace::ProgressCallback cb = progress ? progress(static_cast<int>(l)) : raytrace::ProgressCallback{};
    out.lights[l].result =
        raytrace::traceLight(embree, renderer.scene(), renderer.lights()[l], out.receivers, s.method, s, cb);
    out.lights[l].traced = true;
    renderer.setShadowImage(static_cast<int>(l), out.lights[l].result.attenuation.channel(0));
  }
  return out;
}

}  // namespace penumbra::render
