// makePlan and formatPlan.
#include "shadow/plan.h"

#include <algorithm>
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
  for (const LightPlan& l : lights)
    if (l.pass == ShadowPass::kLam) return true;
  return false;
}

size_t lamMemoryBytes(int resolution, int layers, int faces, int samples) {
  // Per texel: display entries (RG32UI, 8 bytes) and the build's peel and vote layers (two
  // RGBA32F, 32 bytes) per layer and face; the previous-layer and peel-depth targets (20);
  // up to 16 resident fallback views per face and a batch of up to 32 sample views (DEPTH32F).
  const size_t texels = static_cast<size_t>(resolution) * resolution;
  const size_t perTexel = static_cast<size_t>(layers) * faces * 40 + 20 +
                          4 * static_cast<size_t>(std::min(samples, 32)) +
                          4 * static_cast<size_t>(faces) * std::min(samples, 16);
  return texels * perTexel;
}

PlanView planView(const scene::Camera& camera, int, int height, const glm::mat4& viewProj) {
  PlanView v;
  v.viewProj = viewProj;
  v.eye = camera.position;
  v.pixelsPerRadian = static_cast<float>(height) / (2.0f * std::tan(0.5f * camera.fovY));
  return v;
}

namespace {

LightPlan makeLightPlan(ShadowPass pass, std::string why) {
  LightPlan p;
  p.pass = pass;
  p.why = std::move(why);
  return p;
}

ShadowPass softPass(Method m) {
  switch (m) {
    case Method::kNone: return ShadowPass::kNone;
    case Method::kHard: return ShadowPass::kHardMap;
    case Method::kPcss: return ShadowPass::kPcss;
    case Method::kLam: return ShadowPass::kLam;
    case Method::kAccum: return ShadowPass::kAccum;
    case Method::kRaytrace:
    case Method::kCbrt: return ShadowPass::kCpu;
  }
  return ShadowPass::kNone;
}

std::string softWhy(Method m) {
  switch (m) {
    case Method::kHard: return "method hard: one shadow map from the light's centre";
    case Method::kPcss: return "method pcss: centre shadow map, blocker search, filter";
    case Method::kLam: return "area light: layered attenuation map";
    case Method::kAccum: return "method accum: N shadow maps per frame";
    case Method::kRaytrace:
    case Method::kCbrt: return std::string("method ") + methodName(m) + ": traced on the CPU";
    case Method::kNone: break;
  }
  return "";
}

// Whether the box lies entirely outside one of the frustum's side planes (or behind the eye).
bool outsideView(const Bounds3& b, const glm::mat4& viewProj) {
  int out[5] = {0, 0, 0, 0, 0};
  for (int c = 0; c < 8; ++c) {
    glm::vec4 p = viewProj * glm::vec4(b.corner(c), 1.0f);
    out[0] += p.x < -p.w;
    out[1] += p.x > p.w;
    out[2] += p.y < -p.w;
    out[3] += p.y > p.w;
    out[4] += p.w <= 0.0f;
  }
  for (int k : out)
    if (k == 8) return true;
  return false;
}

float distanceToBox(const glm::vec3& p, const Bounds3& b) {
  return glm::length(glm::max(glm::max(b.lo - p, p - b.hi), glm::vec3(0.0f)));
}

float farthestCorner(const glm::vec3& p, const Bounds3& b) {
  return glm::length(glm::max(glm::abs(b.lo - p), glm::abs(b.hi - p)));
}

// The widest penumbra the light can cast, projected to the screen: an occluder at the
// region's nearest distance d0 from the light and a receiver at its farthest d1 give a
// penumbra of extent * (d1 - d0) / d0 metres, seen from no nearer than the region.
float penumbraPixels(const scene::Light& l, const Bounds3& region, const PlanView& v) {
  const float d0 = distanceToBox(l.position, region), d1 = farthestCorner(l.position, region);
  const float dc = distanceToBox(v.eye, region);
  if (!(d0 > 0.0f) || !(dc > 0.0f)) return kInfinity;
  const float width = 2.0f * l.extentRadius() * (d1 - d0) / d0;
  return width / dc * v.pixelsPerRadian;
}

// A light with hard shadows, for `reason`: a shadow map from its centre, or under a CPU method
// one ray per pixel to its centre.
LightPlan hardPlan(Method m, const std::string& reason) {
  if (!isCpuMethod(m)) return makeLightPlan(ShadowPass::kHardMap, reason + ": one shadow map from the light's centre");
  LightPlan p = makeLightPlan(ShadowPass::kCpu, reason + ": one ray per pixel to the light's centre, traced on the CPU");
  p.centreRay = true;
  return p;
}

LightPlan planLight(const scene::Light& l, scene::ShadowMode mode, const LightRegion* region, Method m,
                    const PlanView* view) {
  if (!l.shadows) return makeLightPlan(ShadowPass::kNone, "the light has \"shadows\": false");
  if (m == Method::kNone) return makeLightPlan(ShadowPass::kNone, "method none renders without shadows");
  if (mode == scene::ShadowMode::kOff) return makeLightPlan(ShadowPass::kNone, "shadow mode off");
  if (view && region && outsideView(region->bounds, view->viewProj))
    return makeLightPlan(ShadowPass::kNone, "its shadow region is outside the camera's view: no pass, no precompute");
  if (region && !region->casters)
    return makeLightPlan(ShadowPass::kNone, "nothing in its reach casts a shadow (every mesh is a receiver-only plane)");
  if (!l.isArea()) return hardPlan(m, "a point light casts hard shadows");
  if (mode == scene::ShadowMode::kHard) return hardPlan(m, "shadow mode hard");
  if (m == Method::kHard) return makeLightPlan(ShadowPass::kHardMap, softWhy(m));
  if (mode == scene::ShadowMode::kAuto && view && region) {
    float px = penumbraPixels(l, region->bounds, *view);
    if (px < 1.0f) {
      std::ostringstream why;
      why << "its widest penumbra spans " << px << " px on screen";
      LightPlan p = hardPlan(m, why.str());
      p.penumbraPixels = px;
      return p;
    }
  }
  return makeLightPlan(softPass(m), softWhy(m));
}

float luminance(const glm::vec3& c) { return 0.2126f * c.x + 0.7152f * c.y + 0.0722f * c.z; }

}  // namespace

RenderPlan makePlan(const scene::Scene& scene, const ShadowSettings& s, const PlanView* view) {
  bool textured = false;
  for (const scene::Mesh& m : scene.meshes)
    if (m.material >= 0 && m.material < static_cast<int>(scene.materials.size()) &&
        scene.materials[m.material].baseColorTexture >= 0)
      textured = true;
  std::vector<LightRegion> regions;
  for (const scene::Light& l : scene.lights) regions.push_back(lightRegion(scene, l));
  return makePlan(scene.lights, regions, textured, s, view);
}

RenderPlan makePlan(const std::vector<scene::Light>& lights, const std::vector<LightRegion>& regions, bool textured,
                    const ShadowSettings& s, const PlanView* view) {
  RenderPlan plan;
  plan.method = s.method;
  plan.texturedMaterials = textured;
  plan.lamBudgetBytes = static_cast<size_t>(s.lamBudgetMiB) << 20;
  for (size_t i = 0; i < lights.size(); ++i) {
    const scene::Light& light = lights[i];
    const LightRegion* region = i < regions.size() ? &regions[i] : nullptr;
    auto over = s.lightModes.find(static_cast<int>(i));
    const scene::ShadowMode mode = over != s.lightModes.end() ? over->second : light.shadowMode;
    LightPlan lp = planLight(light, mode, region, s.method, view);
    lp.resolution = s.lamSize;
    lp.samples = s.lightSamples;
    lp.importance = light.intensity * luminance(light.color) * (light.isArea() ? light.area() : 1.0f);
    const bool rendersViews =
        isShadowMapPass(lp.pass) || lp.pass == ShadowPass::kLam || lp.pass == ShadowPass::kAccum;
    // CBRT's depth images (its image tracer) look through the same faces, all five of the
    // hemicube where it is needed: one viewpoint's faces must hold every segment from it.
    const bool depthImages = lp.pass == ShadowPass::kCpu && !lp.centreRay && s.method == Method::kCbrt && !s.embreeTracer &&
                             light.isArea();
    if ((rendersViews || depthImages) && region) {
      if (s.singleView || !needsHemicube(light, region->bounds)) lp.faces = {singleFace(light)};
      else lp.faces = depthImages ? hemicubeFaces(light) : lightFaces(light, region->bounds, region->parts);
      float t = regionTan(light, region->bounds);
      std::ostringstream why;
      if (lp.faces.size() == 1 && lp.faces[0].kind == FaceKind::kSingle) {
        why << "1 view per " << (depthImages ? "depth-image viewpoint" : "light point");
        if (s.singleView && light.isArea()) why << " (--single-view)";
        else if (light.isArea())
          why << ": the shadow region lies within " << std::lround(glm::degrees(std::atan(t)))
              << " degrees of the light's axis";
      } else {
        why << lp.faces.size() << " hemicube faces per " << (depthImages ? "depth-image viewpoint" : "light point") << " (";
        for (size_t f = 0; f < lp.faces.size(); ++f) why << (f ? " " : "") << faceName(lp.faces[f].kind);
        why << "): the shadow region reaches ";
        if (std::isinf(t)) why << "the light's plane";
        else why << std::lround(glm::degrees(std::atan(t))) << " degrees off its axis";
        for (size_t m : region->crossedPlanes)
          why << "; planar mesh " << m << " casts: the light reaches through its plane";
        lp.pointFaces = !depthImages && votesFromPointFaces(light, lp.faces, region->bounds);
        if (lp.pointFaces)
          why << "; votes from each light point's faces: the light reaches farther from its centre than its front "
                 "face's nearest receivers";
      }
      lp.facesWhy = why.str();
    }
    if (lp.pass == ShadowPass::kLam)
      lp.lamBytes = lamMemoryBytes(lp.resolution, s.maxLayers, static_cast<int>(lp.faces.size()), lp.samples);
    plan.lights.push_back(std::move(lp));
  }

  // The LAM memory budget: halve the least important LAM (ties: the later light) until all fit.
  auto total = [&] {
    size_t t = 0;
    for (const LightPlan& lp : plan.lights) t += lp.lamBytes;
    return t;
  };
  std::ostringstream budget;
  while (total() > plan.lamBudgetBytes) {
    int pick = -1;
    for (size_t i = 0; i < plan.lights.size(); ++i) {
      const LightPlan& lp = plan.lights[i];
      if (lp.pass != ShadowPass::kLam || lp.resolution <= 64) continue;
      if (pick < 0 || lp.importance <= plan.lights[pick].importance) pick = static_cast<int>(i);
    }
    if (pick < 0) {
      budget << (budget.tellp() > 0 ? "; " : "") << "the LAMs exceed the budget even at 64^2";
      break;
    }
    LightPlan& lp = plan.lights[pick];
    lp.resolution /= 2;
    lp.lamBytes = lamMemoryBytes(lp.resolution, s.maxLayers, static_cast<int>(lp.faces.size()), lp.samples);
    std::ostringstream why;
    why << "lowered to " << lp.resolution << "^2 by the " << s.lamBudgetMiB
        << " MiB LAM budget (the least important light first)";
    lp.resolutionWhy = why.str();
  }
  plan.lamBytes = total();
  // The faces' resolutions at each light's final resolution.
  for (size_t i = 0; i < plan.lights.size(); ++i) {
    LightPlan& lp = plan.lights[i];
    if (lp.faces.empty() || lp.pass == ShadowPass::kCpu || i >= regions.size()) continue;  // depth images: their own
    std::vector<LightView> centres;
    for (const LightFace& f : lp.faces)
      centres.push_back(fitLightView(lights[i], f, lights[i].position, regions[i].bounds, lp.resolution));
    lp.faceResolutions = faceResolutions(centres, lp.resolution);
    if (lp.faces.size() > 1) {
      std::ostringstream why;
      why << "; texels per side by footprint on their receivers:";
      for (int r : lp.faceResolutions) why << " " << r;
      lp.facesWhy += why.str();
    }
  }
  for (size_t i = 0; i < plan.lights.size(); ++i)
    if (!plan.lights[i].resolutionWhy.empty())
      budget << (budget.tellp() > 0 ? "; " : "") << "light " << i << " " << plan.lights[i].resolutionWhy;
  plan.budgetWhy = budget.str();
  return plan;
}

std::string formatPlan(const RenderPlan& plan, const scene::Scene& scene, const ShadowSettings& s) {
  std::ostringstream o;
  o << "scene: " << scene.path << " (" << scene.triangleCount() << " triangles, " << scene.meshes.size()
    << " meshes, " << scene.lights.size() << " lights)\n";
  o << "method: " << methodName(plan.method) << "\n";
  o << "passes:\n";
  const auto singleSided = std::count_if(scene.meshes.begin(), scene.meshes.end(),
                                         [](const scene::Mesh& m) { return !m.doubleSided; });
  o << "  gbuffer      every frame   position, normal, albedo of what the camera sees"
    << (plan.texturedMaterials ? " (textured materials sample their texture)" : " (no textures sampled)");
  if (singleSided > 0)
    o << "; back faces culled on " << singleSided << " of " << scene.meshes.size() << " meshes (single-sided)";
  o << "\n";
  for (size_t i = 0; i < plan.lights.size(); ++i) {
    const LightPlan& lp = plan.lights[i];
    o << "  light " << i << "      " << passName(lp.pass) << ": " << lp.why;
    if (lp.pass == ShadowPass::kLam)
      o << "; precompute once per light/geometry/setting change: " << lp.samples * lp.faces.size()
        << " views of " << (lp.faces.size() > 1 ? "up to " : "") << lp.resolution << "^2, up to " << s.maxLayers << " layers, "
        << (lp.lamBytes + (1u << 19)) / (1u << 20) << " MiB";
    if (lp.pass == ShadowPass::kAccum)
      o << "; " << lp.samples * lp.faces.size() << " views of " << (lp.faces.size() > 1 ? "up to " : "")
        << lp.resolution << "^2 every frame";
    if (lp.pass == ShadowPass::kCpu && !lp.centreRay) o << "; " << s.lightCells << "x" << s.lightCells << " light cells";
    o << "\n";
    if (!lp.facesWhy.empty()) o << "               views: " << lp.facesWhy << "\n";
    if (!lp.resolutionWhy.empty()) o << "               note: resolution " << lp.resolutionWhy << "\n";
  }
  o << "  shade        every frame   Lambert's polygon irradiance x shadow factor, per light\n";
  if (plan.runsLamPrecompute())
    o << "LAM memory: " << (plan.lamBytes + (1u << 19)) / (1u << 20) << " MiB of the " << s.lamBudgetMiB
      << " MiB budget\n";
  if (!plan.runsLamPrecompute()) o << "note: no LAM precompute runs for this scene and method\n";
  return o.str();
}

}  // namespace penumbra::shadow
