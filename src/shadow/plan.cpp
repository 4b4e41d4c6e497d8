// makePlan and formatPlan.
#include "shadow/plan.h"

#include <cmath>
#include <sstream>

#include "shadow/light_view.h"
#include "shadow/shadow_region.h"

namespace penumbra::shadow {

const char* passName(ShadowPass p) {
  switch (p) {
    case ShadowPass::kNone: return "none";
    case ShadowPass::kHardMap: return "shadow map";
    case ShadowPass::kPcss: return "pcss";
    case ShadowPass::kLam: return "lam";
    case ShadowPass::kAccum: return "accum";
    case ShadowPass::kCpu: return "cpu trace";
  }
  return "?";
}

bool RenderPlan::runsLamPrecompute() const {
  return !lights.empty() && lights[0].pass == ShadowPass::kLam;
}

namespace {

LightPlan makeLightPlan(ShadowPass pass, std::string why) {
  LightPlan p;
  p.pass = pass;
  p.why = std::move(why);
  return p;
}

LightPlan planLight(size_t index, const scene::Light& l, Method m) {
  if (!l.shadows) return makeLightPlan(ShadowPass::kNone, "the light has \"shadows\": false");
  if (m == Method::kNone) return makeLightPlan(ShadowPass::kNone, "method none renders without shadows");
  if (!l.isArea()) return makeLightPlan(ShadowPass::kHardMap, "a point light casts hard shadows: one shadow map");
  if (index > 0) return makeLightPlan(ShadowPass::kHardMap, "only light 0 gets the soft method; others a shadow map from their centre");
  switch (m) {
    case Method::kHard: return makeLightPlan(ShadowPass::kHardMap, "method hard: one shadow map from the light's centre");
    case Method::kPcss: return makeLightPlan(ShadowPass::kPcss, "method pcss: centre shadow map, blocker search, filter");
    case Method::kLam: return makeLightPlan(ShadowPass::kLam, "area light: layered attenuation map");
    case Method::kAccum: return makeLightPlan(ShadowPass::kAccum, "method accum: N shadow maps per frame");
    case Method::kRaytrace:
    case Method::kCbrt: return makeLightPlan(ShadowPass::kCpu, std::string("method ") + methodName(m) + ": traced on the CPU");
    case Method::kNone: break;
  }
  return makeLightPlan(ShadowPass::kNone, "");
}

}  // namespace

RenderPlan makePlan(const scene::Scene& scene, const ShadowSettings& s) {
  bool textured = false;
  for (const scene::Mesh& m : scene.meshes)
    if (m.material >= 0 && m.material < static_cast<int>(scene.materials.size()) &&
        scene.materials[m.material].baseColorTexture >= 0)
      textured = true;
  std::vector<LightRegion> regions;
  for (const scene::Light& l : scene.lights) regions.push_back(lightRegion(scene, l));
  return makePlan(scene.lights, regions, textured, s);
}

RenderPlan makePlan(const std::vector<scene::Light>& lights, const std::vector<LightRegion>& regions, bool textured,
                    const ShadowSettings& s) {
  RenderPlan plan;
  plan.method = s.method;
  plan.texturedMaterials = textured;
  for (size_t i = 0; i < lights.size(); ++i) {
    LightPlan lp = planLight(i, lights[i], s.method);
    const bool rendersViews = lp.pass == ShadowPass::kHardMap || lp.pass == ShadowPass::kPcss ||
                              lp.pass == ShadowPass::kLam || lp.pass == ShadowPass::kAccum;
    if (rendersViews && i < regions.size()) {
      lp.faces = s.singleView ? std::vector<LightFace>{singleFace(lights[i])}
                              : lightFaces(lights[i], regions[i].bounds, regions[i].parts);
      float t = regionTan(lights[i], regions[i].bounds);
      std::ostringstream why;
      if (lp.faces.size() == 1 && lp.faces[0].kind == FaceKind::kSingle) {
        why << "1 view per light point";
        if (s.singleView && lights[i].isArea()) why << " (--single-view)";
        else if (lights[i].isArea())
          why << ": the shadow region lies within " << std::lround(glm::degrees(std::atan(t)))
              << " degrees of the light's axis";
      } else {
        why << lp.faces.size() << " hemicube faces per light point (";
        for (size_t f = 0; f < lp.faces.size(); ++f) why << (f ? " " : "") << faceName(lp.faces[f].kind);
        why << "): the shadow region reaches ";
        if (std::isinf(t)) why << "the light's plane";
        else why << std::lround(glm::degrees(std::atan(t))) << " degrees off its axis";
      }
      lp.facesWhy = why.str();
    }
    plan.lights.push_back(std::move(lp));
  }
  const Bounds3 bounds = regions.empty() ? Bounds3{} : regions[0].bounds;

  plan.requestedSamples = plan.samples = s.lightSamples;
  if (lights.empty() || !lights[0].isArea()) return plan;
  // Widest penumbra light 0 can cast, in texels of its views: an occluder at the nearest
  // depth d0 and a receiver at the farthest d1 give a penumbra of extent * (1/d0 - 1/d1)
  // at unit depth. Where that is under a texel, every sample sees the same texels.
  const scene::Light& l = lights[0];
  const LightFace face = plan.lights[0].faces.empty() ? singleFace(l) : plan.lights[0].faces[0];
  LightView centre = fitLightView(l, face, l.position, bounds, s.lamSize);
  float extent = 2.0f * l.extentRadius();
  plan.penumbraTexels = extent * (1.0f / centre.nearPlane - 1.0f / centre.farPlane) / centre.texelAngle;
  bool sampled = plan.lights[0].pass == ShadowPass::kLam || plan.lights[0].pass == ShadowPass::kAccum;
  if (sampled && !s.keepSamples) {
    float w = std::ceil(std::max(plan.penumbraTexels, 1.0f));
    int needed = static_cast<int>(std::min(w * w, 1024.0f));
    if (needed < plan.samples) {
      plan.samples = needed;
      std::ostringstream why;
      why << "light 0's penumbrae span at most " << plan.penumbraTexels << " texels at LAM size " << s.lamSize
          << ": " << needed << " samples resolve them (--keep-samples keeps " << s.lightSamples << ")";
      plan.samplesWhy = why.str();
    }
  }
  return plan;
}

std::string formatPlan(const RenderPlan& plan, const scene::Scene& scene, const ShadowSettings& s) {
  std::ostringstream o;
  o << "scene: " << scene.path << " (" << scene.triangleCount() << " triangles, " << scene.meshes.size()
    << " meshes, " << scene.lights.size() << " lights)\n";
  o << "method: " << methodName(plan.method) << "\n";
  o << "passes:\n";
  o << "  gbuffer      every frame   position, normal, albedo of what the camera sees"
    << (plan.texturedMaterials ? " (textured materials sample their texture)" : " (no textures sampled)") << "\n";
  for (size_t i = 0; i < plan.lights.size(); ++i) {
    const LightPlan& lp = plan.lights[i];
    o << "  light " << i << "      " << passName(lp.pass) << ": " << lp.why;
    if (lp.pass == ShadowPass::kLam)
      o << "; precompute once per light/geometry/setting change: " << plan.samples * lp.faces.size()
        << " views of " << s.lamSize << "^2, up to " << s.maxLayers << " layers";
    if (lp.pass == ShadowPass::kAccum)
      o << "; " << plan.samples * lp.faces.size() << " views of " << s.lamSize << "^2 every frame";
    if (lp.pass == ShadowPass::kCpu) o << "; " << s.lightCells << "x" << s.lightCells << " light cells";
    o << "\n";
    if (!lp.facesWhy.empty()) o << "               views: " << lp.facesWhy << "\n";
  }
  o << "  shade        every frame   Lambert's polygon irradiance x shadow factor, per light\n";
  if (!plan.samplesWhy.empty()) o << "note: " << plan.samplesWhy << "\n";
  if (!plan.runsLamPrecompute()) o << "note: no LAM precompute runs for this scene and method\n";
  return o.str();
}

}  // namespace penumbra::shadow
