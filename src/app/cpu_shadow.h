// The CPU methods (raytrace, cbrt) inside `penumbra render` and the previewer's stills: the
// renderer's G-buffer gives the receivers, the raytrace module gives light 0's shadow factor.
#pragma once
#include <nlohmann/json.hpp>

#include "core/image.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "shadow/settings.h"

namespace penumbra::app {

struct CpuShadowResult {
  Image factor;  // Y = ATT (or the irradiance ratio), A = coverage; row 0 at the top
  Image rays;    // Y = shadow rays traced per pixel
  double precomputeMs = 0.0;  // BVH and depth images
  double traceMs = 0.0;
  nlohmann::json stats;
};

CpuShadowResult computeCpuShadow(const scene::Scene& scene, render::Renderer& renderer,
                                 const shadow::ShadowSettings& settings, const scene::Camera& camera,
                                 int width, int height, bool irradianceRatio, bool compareBruteForce = false);
// compareBruteForce (cbrt with coherence on): also trace every cell with the same tracer and
// report the measured speed-up in stats["brute_force"].

}  // namespace penumbra::app
