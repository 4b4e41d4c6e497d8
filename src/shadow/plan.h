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
  kNone,     // no shadow pass: "shadows": false, method none, or nothing to shadow (see why)
  kHardMap,  // one shadow map from the light's position (point lights; hard; sub-pixel penumbrae)
  kPcss,     // a shadow map plus blocker search and filter
  kLam,      // LAM precompute (N views + peel + votes), lookup per frame
  kAccum,    // N shadow maps every frame, averaged
  kCpu,      // traced offline (raytrace, cbrt): K x K cells, or one ray to the centre (centreRay)
};
const char* passName(ShadowPass p);
// A pass whose shadow factor is a GPU shadow map's (hard or PCSS). Never under a CPU method:
// there a light with hard shadows is traced by one ray per pixel to its centre.
inline bool isShadowMapPass(ShadowPass p) { return p == ShadowPass::kHardMap || p == ShadowPass::kPcss; }

struct LightPlan {
  ShadowPass pass = ShadowPass::kNone;
  std::string why;
  // The views' faces (shadow/light_view.h) for a pass that renders light views: one for an
  // open scene, a hemicube's faces for a room; facesWhy says which and why.
  std::vector<LightFace> faces;
  std::string facesWhy;
  // Under a hemicube, whether accum and the LAM take each light point's vote from the face
  // holding the receiver from that point (votesFromPointFaces; said in facesWhy).
  bool pointFaces = false;
  // kCpu only: one shadow ray per pixel to the light's centre instead of its K x K cells,
  // where the light's shadows are hard (a point light, mode hard, a penumbra under a pixel).
  // The offline methods trace those too: a shadow map's texels would miss casters thinner
  // than a texel (a wire), and the bench's reference must not be the `hard` method's own map.
  bool centreRay = false;
  // Light samples its LAM / accumulation uses: always N as set. The light points' jitter is
  // what resolves casters thinner than a texel (a wire), so no penumbra width in texels
  // licenses fewer (2026-12-22: ceil(w)^2 samples lost a 3 mm wire, README "The render plan").
  int samples = 1;
  // Its widest possible penumbra on screen, pixels (infinite without a PlanView, or with the
  // camera inside its shadow region).
  float penumbraPixels = kInfinity;
  int resolution = 0;          // texels per side of its views (the LAM budget may lower it)
  // Per face (same order as faces), texels per side: `resolution` spread by the footprint on
  // the receivers (faceResolutions); the face with the widest footprint keeps `resolution`.
  std::vector<int> faceResolutions;
  std::string resolutionWhy;   // why resolution != settings.lamSize, if so
  size_t lamBytes = 0;         // GPU memory of its LAM (lamMemoryBytes), 0 without one
  float importance = 0.0f;     // radiant power, W-like (intensity x luminance x area): the
                               // budget lowers the least important LAM first
};

// What the camera sees, for the plan's view-dependent decisions (a light whose region is
// out of view gets no pass; a sub-pixel penumbra gets a hard map).
struct PlanView {
  glm::mat4 viewProj{1.0f};      // the camera's projection x view (clip w > 0 in front)
  glm::vec3 eye{0.0f};           // metres
  float pixelsPerRadian = 1.0f;  // image height / (2 tan(fovY / 2))
};
PlanView planView(const scene::Camera& camera, int width, int height, const glm::mat4& viewProj);

struct RenderPlan {
  Method method = Method::kLam;
  std::vector<LightPlan> lights;  // one per scene light
  bool texturedMaterials = false; // a textured G-buffer variant is needed
  size_t lamBudgetBytes = 0;      // settings.lamBudgetMiB
  size_t lamBytes = 0;            // all LAMs together
  std::string budgetWhy;          // set when the budget lowered a light's resolution

  bool runsLamPrecompute() const;  // any light has a LAM
};

// GPU memory of one LAM (render/lam.h: display entries, build scratch, resident fallback
// views and the sample-view batch), bytes.
size_t lamMemoryBytes(int resolution, int layers, int faces, int samples);

// Per light, in order (each decision says why in LightPlan::why):
//  1. "shadows": false, method none, or mode off: no pass;
//  2. with a view, a region entirely outside the camera's frustum: no pass, no precompute;
//  3. nothing in its region can cast a shadow (shadow/shadow_region.h): no pass;
//  4. a point light, mode hard, method hard, or (mode auto, with a view) a widest penumbra
//     under one pixel on screen: a shadow map per face (under raytrace and cbrt, one ray per
//     pixel to the light's centre: centreRay);
//  5. otherwise the method's pass, with the N samples set.
// Then, while all LAMs together exceed settings.lamBudgetMiB, the least important LAM's
// resolution halves (not below 64).
// `regions`: per light, what its views cover (shadow::lightRegion).
RenderPlan makePlan(const std::vector<scene::Light>& lights, const std::vector<LightRegion>& regions,
                    bool texturedMaterials, const ShadowSettings& settings, const PlanView* view = nullptr);
RenderPlan makePlan(const scene::Scene& scene, const ShadowSettings& settings, const PlanView* view = nullptr);
// Human-readable: one line per pass with its reason and inputs.
std::string formatPlan(const RenderPlan& plan, const scene::Scene& scene, const ShadowSettings& settings);

}  // namespace penumbra::shadow
