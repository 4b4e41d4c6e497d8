// The render plan: which passes a scene calls for, and why. Derived from what the scene
// contains (light types, "shadows" flags, textures) and the chosen method; the renderer runs
// exactly these passes and `penumbra plan` prints them.
#pragma once
#include <string>
#include <vector>

#include "scene/scene.h"
#include "shadow/settings.h"

namespace penumbra::shadow {

enum class ShadowPass {
  kNone,     // unshadowed: "shadows": false, or method none
  kHardMap,  // one shadow map from the light's position (point lights; hard; lights after 0)
  kPcss,     // a shadow map plus blocker search and filter
  kLam,      // LAM precompute (N views + peel + votes), lookup per frame
  kAccum,    // N shadow maps every frame, averaged
  kCpu,      // light 0 traced offline (raytrace, cbrt)
};
const char* passName(ShadowPass p);

struct LightPlan {
  ShadowPass pass = ShadowPass::kNone;
  std::string why;
};

struct RenderPlan {
  Method method = Method::kLam;
  std::vector<LightPlan> lights;  // one per scene light
  int samples = 1;                // light samples the LAM/accum will use for light 0
  int requestedSamples = 1;
  std::string samplesWhy;         // why samples != requestedSamples, if so
  bool texturedMaterials = false; // a textured G-buffer variant is needed
  float penumbraTexels = 0.0f;    // widest possible penumbra of light 0, in light-view texels

  bool runsLamPrecompute() const;
};

// Unless settings.keepSamples, N is reduced for a light whose penumbrae cannot span it.
// `bounds`: what the light views cover (the scene's bounds).
RenderPlan makePlan(const std::vector<scene::Light>& lights, const Bounds3& bounds, bool texturedMaterials,
                    const ShadowSettings& settings);
RenderPlan makePlan(const scene::Scene& scene, const ShadowSettings& settings);
// Human-readable: one line per pass with its reason and inputs.
std::string formatPlan(const RenderPlan& plan, const scene::Scene& scene, const ShadowSettings& settings);

}  // namespace penumbra::shadow
