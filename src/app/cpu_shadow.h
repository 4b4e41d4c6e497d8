// The CPU methods (raytrace, cbrt) inside `penumbra render` and the bench: the renderer's
// G-buffer gives the receivers, the raytrace module gives each traced light's shadow factor,
// which is handed back to the renderer for shading.
#pragma once
#include <nlohmann/json.hpp>

#include "core/image.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "shadow/settings.h"

namespace penumbra::app {

struct CpuShadowResult {
  Image factor;  // light `light`'s: Y = ATT (or the irradiance ratio), A = coverage; row 0 at the top
  std::vector<Image> factors;  // per light: as factor; unshadowed where covered for a light not traced
  Image rays;    // Y = shadow rays traced per pixel, all lights together
  double precomputeMs = 0.0;  // BVH and depth images
  double traceMs = 0.0;
  nlohmann::json stats;
};

CpuShadowResult computeCpuShadow(const scene::Scene& scene, render::Renderer& renderer,
                                 const shadow::ShadowSettings& settings, const scene::Camera& camera,
                                 int width, int height, bool irradianceRatio, bool compareBruteForce = false,
                                 int light = 0, int traceBegin = 0, int traceEnd = 1 << 30);
// Traces every light whose plan pass is the CPU trace and sets its factor on the renderer
// (Renderer::setShadowImage), so the next renderFrame shades with them. compareBruteForce
// (cbrt with coherence on): also trace every cell of light `light` with the same tracer and
// report the measured speed-up in stats["brute_force"]. Only rows [traceBegin, traceEnd) are
// traced (render --tile).

}  // namespace penumbra::app
