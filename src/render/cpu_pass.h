// The plan's CPU passes (raytrace, cbrt) as one step of the renderer's program: the G-buffer
// gives the receivers, every light the plan traces is traced, and each factor goes back to the
// renderer for the next frame's shading. `penumbra render`, the bench and the tests run it.
#pragma once
#include <functional>
#include <vector>

#include "raytrace/embree_scene.h"
#include "raytrace/receivers.h"
#include "raytrace/visibility.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace penumbra::render {

// How the CPU half traces a light: not at all, by its K x K cells, or by one ray per pixel to
// its centre (shadow::LightPlan::centreRay: its shadows are hard).
enum class CpuTrace { kNo, kCells, kCentre };

struct CpuPassResult {
  // Per light: how it was traced and its trace (attenuation, irradiance ratio, rays, stats);
  // kNo for a light whose plan pass is not the CPU trace (no pass, a shadow map).
  struct Light {
    CpuTrace trace = CpuTrace::kNo;
    raytrace::VisibilityResult result;
    bool traced() const { return trace != CpuTrace::kNo; }
  };
  std::vector<Light> lights;
  raytrace::Receivers receivers;  // what was traced: the G-buffer, re-intersected
};

// The CPU half, no GL (a worker thread may run it): traces `lights[l]` as `traced[l]` says,
// with the settings' method (raytrace or cbrt), at `receivers` (already refined).
// `progress(light)` as below.
std::vector<CpuPassResult::Light> traceCpuLights(const raytrace::EmbreeScene& embree, const scene::Scene& scene,
                                                 const std::vector<scene::Light>& lights,
                                                 const std::vector<CpuTrace>& traced, const raytrace::Receivers& receivers,
                                                 const shadow::ShadowSettings& settings,
                                                 const std::function<raytrace::ProgressCallback(int light)>& progress = {});
// Per light, how the plan's CPU pass traces it (kNo where its pass is not the CPU trace).
std::vector<CpuTrace> cpuTracedLights(const shadow::RenderPlan& plan);

// Draws the G-buffer of `camera` at width x height with the renderer's settings (a CPU
// method), traces every light whose plan pass is kCpu through `embree` (built from the
// renderer's scene), and sets each light's attenuation on the renderer (setShadowImage).
// `progress(light)` gives the callback for that light's trace (may be empty); a callback
// returning false throws raytrace::Cancelled. Only rows [traceBegin, traceEnd) are traced
// (raytrace::Receivers::traceBegin: a tile of a still).
CpuPassResult runCpuPasses(Renderer& renderer, const raytrace::EmbreeScene& embree, const scene::Camera& camera,
                           int width, int height,
                           const std::function<raytrace::ProgressCallback(int light)>& progress = {},
                           int traceBegin = 0, int traceEnd = 1 << 30);

// runCpuPasses' results gathered per light and over all lights (what `penumbra render` and
// the bench report).
struct CpuShadow {
  // Per light: ATT, or with irradianceRatio the irradiance ratio (Y) and the coverage (A); a
  // light the plan does not trace is unshadowed where covered (Y = A).
  std::vector<Image> factors;
  std::vector<bool> traced;  // per light: whether it was traced
  Image rays;                // Y: shadow rays traced per pixel, every light together
  // Over the traced lights: rays and per-pixel means summed, the per-pixel maximum and the
  // shaded pixels the largest, depth-image and tracing times summed.
  raytrace::Stats total;
};
CpuShadow gatherCpuShadow(const Renderer& renderer, const CpuPassResult& traced, bool irradianceRatio);

}  // namespace penumbra::render
