// The render plan: which passes a scene calls for, and why. Derived from what the scene
// contains (light types, "shadows" flags, textures) and the chosen method; the renderer runs
// exactly these passes and `penumbra plan` prints them.
#pragma once
#include <string>
#include <vector>

#include "scene/scene.h"
#include "shadow/light_view.h"
#include "shadow/settings.h"
#include "shadow/shadow_region.h"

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
  // The views' faces (shadow/light_view.h) for a pass that renders light views: one for an
  // open scene, a hemicube's faces for a room; facesWhy says which and why.
  std::vector<LightFace> faces;
  std::string facesWhy;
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
// `regions`: per light, what its views cover (shadow::lightRegion).
RenderPlan makePlan(const std::vector<scene::Light>& lights, const std::vector<LightRegion>& regions,
                    bool texturedMaterials, const ShadowSettings& settings);
RenderPlan makePlan(const scene::Scene& scene, const ShadowSettings& settings);
// Human-readable: one line per pass with its reason and inputs.
std::string formatPlan(const RenderPlan& plan, const scene::Scene& scene, const ShadowSettings& settings);

}  // namespace penumbra::shadow
