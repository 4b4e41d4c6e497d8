// Renderer: pass orchestration, targets, read-back.
#include "render/renderer.h"
#include "gpu/bindings.h"
#include "render/gpu_layouts.h"

#include <algorithm>
#include <sstream>

#include "core/error.h"
#include "core/projection.h"
#include "gpu/timing.h"
#include "shadow/bias.h"
#include "shadow/settings_schema.h"
#include "shadow/shadow_region.h"

namespace penumbra::render {

namespace {
// Face f's texels per side: the plan's footprint-based share of the light's resolution.
int faceResolution(const shadow::LightPlan& lp, size_t f) {
  return f < lp.faceResolutions.size() ? lp.faceResolutions[f] : lp.resolution;
}


using shadow::Method;

constexpr int kAccumBatch = 32;
static_assert(scene::kMaxLights == MAX_LIGHTS, "one limit: scene/scene.h and shaders/bindings.h");

// Appends a define to a space-separated list, once.
void addDefine(std::string& defines, const std::string& d) {
  std::istringstream in(defines);
  for (std::string have; in >> have;)
    if (have == d) return;
  defines += defines.empty() ? d : " " + d;
}

// The define that compiles a light type's irradiance in shade.frag.
const char* lightTypeDefine(scene::LightType t) {
  switch (t) {
    case scene::LightType::kPoint: return "LIGHT_POINT";
    case scene::LightType::kRect: return "LIGHT_RECT";
    case scene::LightType::kDisk: return "LIGHT_DISK";
  }
  return "LIGHT_RECT";
}

// The define that binds a soft pass's input in shade.frag (shaders/shadow_lookup.glsl): a
// factor per pixel, from the LAM's display pass, accumulation or a CPU tracer.
constexpr const char* kSoftDefine = "SHADOW_TEXTURE";

// True when a light's shadow factor is the visible fraction of its samples or cells above the
// receiver's horizon, so that its ATT output is that times the fraction of its area above it
// (shade.frag ATT_HORIZON): the LAM's and accumulation's unweighted votes, and the CPU
// tracers' cells (setShadowImage). Not the irradiance-weighted votes (their factor is the
// irradiance ratio), nor a test of the light's centre alone (hard, PCSS, the CPU's centre ray:
// a hard shadow).
bool factorSampledAboveHorizon(const shadow::LightPlan& lp, const shadow::ShadowSettings& s) {
  if (lp.pass == shadow::ShadowPass::kCpu) return !lp.centreRay;
  return (lp.pass == shadow::ShadowPass::kLam || lp.pass == shadow::ShadowPass::kAccum) &&
         s.weighting == shadow::LamWeighting::kUniform;
}

bool isSoftPass(shadow::ShadowPass p) {
  return p == shadow::ShadowPass::kLam || p == shadow::ShadowPass::kAccum || p == shadow::ShadowPass::kCpu;
}

Image readTexture(GLuint tex, int w, int h, int comps, std::vector<std::string> names) {
  std::vector<float> data(static_cast<size_t>(w) * h * comps);
  GLenum fmt = comps == 4 ? GL_RGBA : comps == 2 ? GL_RG : GL_RED;
  glPixelStorei(GL_PACK_ALIGNMENT, 1);
  glGetTextureImage(tex, 0, fmt, GL_FLOAT, static_cast<GLsizei>(data.size() * 4), data.data());
  Image out(w, h, std::move(names));
  out.data() = std::move(data);
  out.flipVertically();  // GL's row 0 is the bottom
  return out;
}

}  // namespace

Renderer::Renderer(const scene::Scene& scene)
    : scene_(scene),
      lights_(scene.lights),
      gpuScene_(std::make_unique<GpuScene>(scene)),
      lightVersion_(scene.lights.size(), 0) {
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  gbufferProgram_ = gpu::Program::graphics("mesh.vert", "gbuffer.frag");
  if (gpuScene_->hasTextures())
    gbufferTexturedProgram_ = gpu::Program::graphics("mesh.vert", "gbuffer.frag", {"HAS_TEXTURE"});
  GLuint vao = 0;
  glCreateVertexArrays(1, &vao);
  emptyVao_ = gpu::VertexArray(vao);
  for (scene::Light& l : lights_)
    if (!l.isArea()) {  // a point light's views look at the scene
      glm::vec3 d = gpuScene_->bounds().centre() - l.position;
      if (glm::length(d) > 0.0f) l.direction = glm::normalize(d);
    }
}

Renderer::~Renderer() = default;

void Renderer::logPass(const std::string& name) {
  if (std::find(passLog_.begin(), passLog_.end(), name) == passLog_.end()) passLog_.push_back(name);
}

void Renderer::invalidate() {
  precomputeValid_ = false;
  precomputeTimings_ = {};
  passes_.clear();
  hardMaps_.reset();
  hardKey_.clear();
}

void Renderer::setSettings(const shadow::ShadowSettings& s) {
  const bool changed = shadow::precomputeSettingsDiffer(s, settings_);  // derived from the settings table
  settings_ = s;
  if (changed) invalidate();
}

void Renderer::setLight(int i, const scene::Light& light) {
  PENUMBRA_CHECK(i >= 0 && i < static_cast<int>(lights_.size()), "light index");
  lights_[i] = light;
  if (!precomputeValid_) return;  // the next precompute() plans every light anyway
  // Only light i's precompute depends on light i: its region, its passes (rebuilt by the
  // re-plan, a LAM with one view so no frame shows it empty), and the hard maps if it has one.
  regions_[i] = shadow::lightRegion(scene_, lights_[i]);
  passes_[i] = LightPasses{};
  ++lightVersion_[i];
  ++precomputeStarts_;
  replan(/*rebuild=*/true);
}

shadow::PlanView Renderer::planViewOf(const scene::Camera& camera, int width, int height) const {
  const glm::vec2 nf = scene::nearFar(gpuScene_->bounds(), camera.position);  // bounds kept, not rescanned
  glm::mat4 viewProj = reversedZPerspective(camera.fovY, float(width) / float(height), nf.x, nf.y) * camera.view();
  return shadow::planView(camera, width, height, viewProj);
}

void Renderer::setView(const scene::Camera& camera, int width, int height) {
  shadow::PlanView v = planViewOf(camera, width, height);
  const bool same = haveView_ && v.viewProj == view_.viewProj && v.eye == view_.eye &&
                    v.pixelsPerRadian == view_.pixelsPerRadian;
  if (same) return;
  view_ = v;
  haveView_ = true;
  if (precomputeValid_) replan();
}

void Renderer::setShadowOutputLight(int light) {
  PENUMBRA_CHECK(light >= 0 && light < static_cast<int>(lights_.size()), "shadow output light index");
  shadowLight_ = light;
}

const Lam* Renderer::lam(int light) const {
  for (size_t l = 0; l < passes_.size() && l < plan_.lights.size(); ++l)
    if ((light < 0 || static_cast<int>(l) == light) && plan_.lights[l].pass == shadow::ShadowPass::kLam &&
        passes_[l].lam)
      return passes_[l].lam.get();
  return nullptr;
}

float Renderer::epsilonMetres(int light) const {
  return light >= 0 && light < static_cast<int>(passes_.size()) ? passes_[light].epsilon : 0.0f;
}

int Renderer::lamViewsDone() const {
  int n = 0;
  for (size_t l = 0; l < passes_.size(); ++l)
    if (const Lam* lam = this->lam(static_cast<int>(l))) n += lam->stats().viewsDone;
  return n;
}

uint32_t Renderer::lamFallbackPixels() const {
  if (!lamFallbackList_) return 0;
  glMemoryBarrier(GL_BUFFER_UPDATE_BARRIER_BIT);
  uint32_t n = 0;
  glGetNamedBufferSubData(lamFallbackList_.id(), kLamCountedOffset, sizeof n, &n);
  return n;
}

bool Renderer::precomputeComplete() const {
  if (!precomputeValid_) return false;
  for (size_t l = 0; l < passes_.size(); ++l)
    if (plan_.lights[l].pass == shadow::ShadowPass::kLam && !passes_[l].lam->complete()) return false;
  return true;
}

void Renderer::buildHardMaps() {
  std::string key;
  for (size_t l = 0; l < lights_.size(); ++l) {
    if (shadow::isShadowMapPass(plan_.lights[l].pass))
      key += std::to_string(l) + ":" + std::to_string(plan_.lights[l].faces.size()) + ":" +
             std::to_string(lightVersion_[l]) + " ";
  }
  key += std::to_string(settings_.lamSize);
  if (key == hardKey_) return;
  hardKey_ = key;
  hardViews_.clear();
  hardMaps_.reset();
  hardSlot_.assign(lights_.size(), -1);
  hardFaces_.assign(lights_.size(), 0);
  for (size_t l = 0; l < lights_.size(); ++l) {
    if (!shadow::isShadowMapPass(plan_.lights[l].pass)) continue;
    hardSlot_[l] = static_cast<int>(hardViews_.size());
    const shadow::LightPlan& lp = plan_.lights[l];
    for (size_t f = 0; f < lp.faces.size(); ++f) {
      hardViews_.push_back(shadow::fitLightView(lights_[l], lp.faces[f], lights_[l].position, regions_[l].bounds,
                                                faceResolution(lp, f)));
      ++hardFaces_[l];
    }
  }
  PENUMBRA_CHECK(hardViewsInSsbo_ == (hardViews_.size() > MAX_HARD_VIEWS), "hard views counted as laid out");
  DepthViews::uploadViews(hardViewsBuffer_, hardViews_, hardViewsInSsbo_ ? 1 : MAX_HARD_VIEWS);
  if (hardViews_.empty()) return;
  hardMaps_ = std::make_unique<DepthViews>(settings_.lamSize, static_cast<int>(hardViews_.size()));
  precomputeTimings_.viewsMs += gpu::timeGpuMs(
      [&] { hardMaps_->render(*gpuScene_, hardViews_, 0, static_cast<int>(hardViews_.size())); });
  logPass("hard_maps");
}

shadow::RenderPlan Renderer::planWith(const shadow::ShadowSettings& s, const shadow::PlanView* view) const {
  PENUMBRA_CHECK(regions_.size() == lights_.size(), "planWith before precompute");
  return shadow::makePlan(lights_, regions_, gpuScene_->hasTextures(), s, view);
}

namespace {
// Whether two plans ask every light for the same passes (pass, faces, samples, resolution):
// then a re-plan only updates the plan's words, and builds and uploads nothing.
bool samePasses(const shadow::RenderPlan& a, const shadow::RenderPlan& b) {
  if (a.lights.size() != b.lights.size()) return false;
  for (size_t l = 0; l < a.lights.size(); ++l) {
    const shadow::LightPlan &x = a.lights[l], &y = b.lights[l];
    if (x.pass != y.pass || x.faces.size() != y.faces.size() || x.pointFaces != y.pointFaces || x.samples != y.samples ||
        x.resolution != y.resolution)
      return false;
  }
  return true;
}
}  // namespace

void Renderer::replan(bool rebuild) {
  shadow::RenderPlan next = planWith(settings_, haveView_ ? &view_ : nullptr);
  const bool unchanged = !rebuild && precomputeValid_ && samePasses(next, plan_);
  plan_ = std::move(next);
  if (unchanged) return;  // a camera move that changes no light's passes: nothing to build
  passes_.resize(lights_.size());
  shadePasses_.assign(1, ShadePass{});
  bool anyPcss = false;
  for (size_t l = 0; l < lights_.size(); ++l) {
    const scene::Light& light = lights_[l];
    const shadow::LightPlan& lp = plan_.lights[l];
    const Bounds3& region = regions_[l].bounds;
    LightPasses& st = passes_[l];
    const shadow::LightFace face0 = lp.faces.empty() ? shadow::singleFace(light) : lp.faces[0];
    const shadow::LightView centre = shadow::fitLightView(light, face0, light.position, region, lp.resolution);
    st.epsilon = settings_.bias >= 0.0f ? settings_.bias : shadow::defaultEpsilon(centre, region);
    st.epsilonRel = shadow::relativeEpsilon(st.epsilon, centre, region);
    anyPcss |= lp.pass == shadow::ShadowPass::kPcss;
    if (lp.pass == shadow::ShadowPass::kLam &&
        (!st.lam || st.lamSamples != lp.samples || st.lamResolution != lp.resolution || st.lamPointFaces != lp.pointFaces)) {
      LamConfig c;
      c.samples = lp.samples;
      c.resolution = lp.resolution;
      c.maxLayers = settings_.maxLayers;
      c.epsilonRel = st.epsilonRel;
      c.biasRel = st.epsilonRel;
      c.weighted = settings_.weighting == shadow::LamWeighting::kIrradiance;
      c.seed = settings_.seed;
      c.faces = lp.faces;
      c.regionParts = regions_[l].parts;
      c.pointFaces = lp.pointFaces;
      c.faceResolutions = lp.faceResolutions;
      st.lam = std::make_unique<Lam>(light, region, c);
      st.lamSamples = lp.samples;
      st.lamResolution = lp.resolution;
      st.lamPointFaces = lp.pointFaces;
      // Added by a camera move: one view now, so no frame shows it empty; precompute() goes on.
      if (precomputeValid_) {
        st.lam->build(*gpuScene_, 1);
        precomputeTimings_.viewsMs += st.lam->stats().viewsMs;
        precomputeTimings_.mergeMs += st.lam->stats().mergeMs;
        logPass("lam_precompute");
      }
    }
    if (lp.pass == shadow::ShadowPass::kAccum &&
        (st.accumFaces.empty() || st.accumSamples != lp.samples || st.accumResolution != lp.resolution ||
         st.accumPointFaces != lp.pointFaces)) {
      const std::vector<glm::vec3> eyes = scene::lightSamples(light, lp.samples, settings_.seed);
      std::vector<shadow::LightView> centres;
      st.accumFaces.clear();
      st.accumPointFaces = lp.pointFaces;
      for (size_t fi = 0; fi < lp.faces.size(); ++fi) {
        const shadow::LightFace& f = lp.faces[fi];
        AccumFace a;
        a.views = shadow::fitSampleViews(light, lp.faces, fi, eyes, region, regions_[l].parts, faceResolution(lp, fi),
                                         st.accumPointFaces);
        DepthViews::uploadViews(a.ssbo, a.views);
        if (shadow::eyesOnViewPlane(f)) a.uniforms = std::make_unique<SampleViewsUniforms>(a.views, light.position);
        st.accumFaces.push_back(std::move(a));
        centres.push_back(shadow::fitLightView(light, f, light.position, region, faceResolution(lp, fi)));
      }
      DepthViews::uploadViews(st.accumFaceViews, centres);
      st.accumOwners = FaceOwners(light, lp.faces);
      st.accumBatch = std::make_unique<DepthViews>(lp.resolution, std::min(kAccumBatch, lp.samples));
      st.accumSamples = lp.samples;
      st.accumResolution = lp.resolution;
      if (!accumProgram_.id()) accumProgram_ = gpu::Program::compute("accum_vote.comp");
      if (st.accumPointFaces && !accumPointProgram_.id())
        accumPointProgram_ = gpu::Program::compute("accum_vote.comp", {"POINT_FACES"});
    }
    if (isSoftPass(lp.pass)) {
      if (shadePasses_[0].softLight < 0) {
        shadePasses_[0].softLight = static_cast<int>(l);
        shadePasses_[0].defines = kSoftDefine;
      } else {
        shadePasses_.push_back({kSoftDefine, static_cast<int>(l)});
      }
    }
  }
  if (anyPcss) addDefine(shadePasses_[0].defines, "SHADOW_PCSS");
  // Each pass compiles the irradiance code of the light types it shades and the hard shadow
  // lookup where it shades a light with hard maps, and nothing else.
  const std::vector<int> passOf = shadePassOfLights();
  size_t hardViews = 0;  // as buildHardMaps lays them out: every face of every hard or PCSS light
  for (size_t l = 0; l < lights_.size(); ++l) {
    addDefine(shadePasses_[passOf[l]].defines, lightTypeDefine(lights_[l].type));
    const shadow::ShadowPass pass = plan_.lights[l].pass;
    if (shadow::isShadowMapPass(pass)) {  // PCSS's width-0 lights fall back
      addDefine(shadePasses_[passOf[l]].defines, "SHADOW_HARD");
      hardViews += plan_.lights[l].faces.size();
    }
    if (factorSampledAboveHorizon(plan_.lights[l], settings_)) addDefine(shadePasses_[passOf[l]].defines, "ATT_HORIZON");
  }
  // Past MAX_HARD_VIEWS the views do not fit their uniform block (shaders/bindings.h).
  hardViewsInSsbo_ = hardViews > MAX_HARD_VIEWS;
  if (hardViewsInSsbo_)
    for (ShadePass& sp : shadePasses_) addDefine(sp.defines, "HARD_VIEWS_SSBO");
  buildHardMaps();
  uploadLights();  // after the hard-map slots and shade passes are known
}

bool Renderer::precompute(int maxLamViews) {
  if (!precomputeValid_) {
    PENUMBRA_CHECK(!lights_.empty(), "scene without lights");
    regions_.clear();
    for (const scene::Light& l : lights_) regions_.push_back(shadow::lightRegion(scene_, l));
    replan();
    precomputeValid_ = true;
    ++precomputeStarts_;
  }
  // Progressive: the incomplete LAM nearest to done first, until the views are spent.
  int budget = maxLamViews;
  while (budget > 0) {
    int pick = -1;
    double best = -1.0;
    for (size_t l = 0; l < passes_.size(); ++l) {
      const Lam* lam = plan_.lights[l].pass == shadow::ShadowPass::kLam ? passes_[l].lam.get() : nullptr;
      if (!lam || lam->complete()) continue;
      double done = double(lam->stats().viewsDone) / double(std::max(lam->stats().viewsTotal, 1));
      if (done > best) best = done, pick = static_cast<int>(l);
    }
    if (pick < 0) break;
    Lam& lam = *passes_[pick].lam;
    LamStats before = lam.stats();
    lam.build(*gpuScene_, budget);
    precomputeTimings_.viewsMs += lam.stats().viewsMs - before.viewsMs;
    precomputeTimings_.mergeMs += lam.stats().mergeMs - before.mergeMs;
    const int done = lam.stats().viewsDone - before.viewsDone;
    logPass("lam_precompute");
    if (done <= 0) break;
    if (budget != INT_MAX) budget -= done;
  }
  return precomputeComplete();
}

void Renderer::ensureTargets(int w, int h) {
  if (w == width_ && h == height_ && position_) return;
  width_ = w;
  height_ = h;
  position_ = gpu::createTexture2D(GL_RGBA32F, w, h);
  normal_ = gpu::createTexture2D(GL_RGBA16F, w, h);
  albedo_ = gpu::createTexture2D(GL_SRGB8_ALPHA8, w, h);  // 8 bits, precise in the darks
  depth_ = gpu::createTexture2D(GL_DEPTH_COMPONENT32F, w, h);
  color_ = gpu::createTexture2D(GL_RGBA32F, w, h, GL_LINEAR);
  shadow_ = gpu::createTexture2D(GL_RG32F, w, h);
  for (LightPasses& st : passes_) st.shadowInput = {};  // recreated at the new size when used
  lamFallbackList_ = {};
  GLuint fbos[2];
  glCreateFramebuffers(2, fbos);
  gbufferFbo_ = gpu::Framebuffer(fbos[0]);
  shadeFbo_ = gpu::Framebuffer(fbos[1]);
  glNamedFramebufferTexture(fbos[0], GL_COLOR_ATTACHMENT0, position_.id(), 0);
  glNamedFramebufferTexture(fbos[0], GL_COLOR_ATTACHMENT1, normal_.id(), 0);
  glNamedFramebufferTexture(fbos[0], GL_COLOR_ATTACHMENT2, albedo_.id(), 0);
  glNamedFramebufferTexture(fbos[0], GL_DEPTH_ATTACHMENT, depth_.id(), 0);
  const GLenum g[] = {GL_COLOR_ATTACHMENT0, GL_COLOR_ATTACHMENT1, GL_COLOR_ATTACHMENT2};
  glNamedFramebufferDrawBuffers(fbos[0], 3, g);
  gpu::checkFramebuffer(fbos[0], "gbuffer");
  glNamedFramebufferTexture(fbos[1], GL_COLOR_ATTACHMENT0, color_.id(), 0);
  glNamedFramebufferTexture(fbos[1], GL_COLOR_ATTACHMENT1, shadow_.id(), 0);
  glNamedFramebufferDrawBuffers(fbos[1], 2, g);
  gpu::checkFramebuffer(fbos[1], "shade");
}

namespace {
// Light l's per-pixel factor target at the frame's size (zero: fully shadowed until written).
gpu::Texture& shadowInputOf(gpu::Texture& t, int w, int h) {
  if (!t) {
    t = gpu::createTexture2D(GL_RG32F, w, h);
    const float zero[4] = {0, 0, 0, 0};
    glClearTexImage(t.id(), 0, GL_RG, GL_FLOAT, zero);
  }
  return t;
}
}  // namespace

void Renderer::setShadowImage(int light, const Image& factor) {
  PENUMBRA_CHECK(light >= 0 && light < static_cast<int>(lights_.size()), "shadow image light index");
  PENUMBRA_CHECK(factor.width() == width_ && factor.height() == height_, "shadow image size");
  if (passes_.size() < lights_.size()) passes_.resize(lights_.size());
  std::vector<float> rg(static_cast<size_t>(width_) * height_ * 2);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      size_t i = (static_cast<size_t>(height_ - 1 - y) * width_ + x) * 2;  // GL rows bottom-up
      rg[i] = factor.at(x, y, 0);
      rg[i + 1] = 1.0f;
    }
  gpu::Texture& t = shadowInputOf(passes_[light].shadowInput, width_, height_);
  glTextureSubImage2D(t.id(), 0, 0, 0, width_, height_, GL_RG, GL_FLOAT, rg.data());
}

void Renderer::runLamDisplay(int light) {
  passes_[light].lam->display(position_.id(), normal_.id(), shadowInputOf(passes_[light].shadowInput, width_, height_).id(),
                              lamFallbackList_.id(), width_, height_);
  logPass("lam_display");
}

void Renderer::runAccumulation(int light) {
  LightPasses& st = passes_[light];
  gpu::Texture& target = shadowInputOf(st.shadowInput, width_, height_);
  const float zero[4] = {0, 0, 0, 0};
  glClearTexImage(target.id(), 0, GL_RG, GL_FLOAT, zero);
  const gpu::Program& p = st.accumPointFaces ? accumPointProgram_ : accumProgram_;
  // The light's uniforms once; per face its own, per batch its views.
  glProgramUniform2i(p.id(), p.location("uSize"), width_, height_);
  p.set("uBiasRel", st.epsilonRel);
  p.set("uLightDir", lights_[light].direction);
  p.set("uWeighted", settings_.weighting == shadow::LamWeighting::kIrradiance ? 1 : 0);
  st.accumOwners.apply(p);
  const int faces = static_cast<int>(st.accumFaces.size());
  for (int face = 0; face < faces; ++face) {
    const AccumFace& af = st.accumFaces[face];
    p.set("uFace", face);
    p.set("uGeneral", af.uniforms ? 0 : 1);
    const int n = static_cast<int>(af.views.size());
    for (int first = 0; first < n; first += st.accumBatch->capacity()) {
      int count = std::min(st.accumBatch->capacity(), n - first);
      st.accumBatch->render(*gpuScene_, af.views, first, count);
      p.set("uViewFirst", first);
      p.set("uViewCount", count);
      if (af.uniforms) af.uniforms->bind(p);
      p.use();
      glBindTextureUnit(BIND_TEX_GBUFFER_POSITION, position_.id());
      glBindTextureUnit(BIND_TEX_GBUFFER_NORMAL, normal_.id());
      glBindTextureUnit(BIND_TEX_VIEW_MAPS, st.accumBatch->texture());
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BIND_SSBO_VIEWS, af.ssbo.id());
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BIND_SSBO_FACE_VIEWS, st.accumFaceViews.id());
      glBindImageTexture(BIND_IMAGE_OUTPUT, target.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RG32F);
      glDispatchCompute((width_ + 7) / 8, (height_ + 7) / 8, 1);
      glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    }
  }
  logPass("accum_views");
}

const gpu::Program& Renderer::shadeProgram(const std::string& defines) {
  for (const auto& [key, program] : shadePrograms_)
    if (key == defines) return program;
  std::vector<std::string> list;
  std::istringstream in(defines);
  for (std::string d; in >> d;) list.push_back(d);
  shadePrograms_.emplace_back(defines, gpu::Program::graphics("fullscreen.vert", "shade.frag", list));
  return shadePrograms_.back().second;
}

std::vector<int> Renderer::shadePassOfLights() const {
  std::vector<int> pass(lights_.size(), 0);  // pass 0 unless a later pass adds its soft input
  for (size_t k = 1; k < shadePasses_.size(); ++k) pass[shadePasses_[k].softLight] = static_cast<int>(k);
  return pass;
}

void Renderer::uploadLights() {
  const std::vector<int> shadePass = shadePassOfLights();
  std::vector<LightGpu> gl;
  std::vector<glm::vec4> outline;
  for (size_t l = 0; l < lights_.size(); ++l) {
    const scene::Light& L = lights_[l];
    const shadow::ShadowPass pass = plan_.lights[l].pass;
    LightGpu g{};
    float type = L.type == scene::LightType::kPoint ? 0.0f : L.type == scene::LightType::kRect ? 1.0f : 2.0f;
    g.position = glm::vec4(L.position, type);
    g.direction = glm::vec4(L.direction, pass != shadow::ShadowPass::kNone ? 1.0f : 0.0f);
    g.radiance = glm::vec4(L.color * L.intensity, factorSampledAboveHorizon(plan_.lights[l], settings_) ? 1.0f : 0.0f);
    g.outline = glm::ivec4(static_cast<int>(outline.size()), 0, hardSlot_[l], hardFaces_[l]);
    if (L.type == scene::LightType::kRect)  // a disk is shaded in closed form, without one
      for (const glm::vec3& v : L.outline()) outline.emplace_back(v, 1.0f);
    g.outline.y = static_cast<int>(outline.size()) - g.outline.x;
    const float pcssWidth = L.type == scene::LightType::kDisk ? 2.0f * L.radius : std::sqrt(L.area());
    g.shade = glm::vec4(static_cast<float>(shadePass[l]),
                        pass == shadow::ShadowPass::kPcss && L.isArea() ? pcssWidth : 0.0f, passes_[l].epsilonRel,
                        L.type == scene::LightType::kDisk ? L.radius : 0.0f);
    gl.push_back(g);
  }
  // The uniform blocks' full declared sizes (shaders/bindings.h), zero past the scene's lights.
  PENUMBRA_CHECK(gl.size() <= MAX_LIGHTS && outline.size() <= 4 * MAX_LIGHTS, "more lights than MAX_LIGHTS");
  gl.resize(MAX_LIGHTS, LightGpu{});
  outline.resize(4 * MAX_LIGHTS, glm::vec4(0.0f));
  lightsUbo_ = gpu::createBuffer(static_cast<GLsizeiptr>(gl.size() * sizeof(LightGpu)), gl.data(), 0);
  outlinesUbo_ = gpu::createBuffer(static_cast<GLsizeiptr>(outline.size() * sizeof(glm::vec4)), outline.data(), 0);
}

void Renderer::renderFrame(const scene::Camera& camera, int width, int height) {
  setView(camera, width, height);
  if (!precomputeValid_) precompute();  // a progressive caller has already started it
  ensureTargets(width, height);

  // G-buffer.
  bindGbufferTargets(width, height);
  for (const gpu::Program* p : {&gbufferProgram_, &gbufferTexturedProgram_}) {
    if (!p->id()) continue;
    p->set("uViewProj", view_.viewProj);
    p->set("uEye", camera.position);
  }
  DrawDetail detail;
  if (detailPixels_ > 0.0f) {
    gpuScene_->buildLods(scene_);  // once
    // A pixel's footprint per metre of distance, at the frame's height.
    detail.eye = camera.position;
    detail.errorPerMetre = detailPixels_ * 2.0f * std::tan(0.5f * camera.fovY) / static_cast<float>(height);
  }
  glEnable(GL_FRAMEBUFFER_SRGB);  // encode albedo into its sRGB target
  trianglesDrawn_ = gpuScene_->drawShaded(
      gbufferProgram_, gbufferTexturedProgram_.id() ? gbufferTexturedProgram_ : gbufferProgram_, detail);
  logPass("gbuffer");
  glDisable(GL_FRAMEBUFFER_SRGB);

  // Per-frame shadow passes: each accumulation or LAM light's factor per pixel.
  if (plan_.runsLamPrecompute() && !lamFallbackList_) {  // dispatch arguments, counts, a pixel per pixel
    const size_t bytes = kLamPixelsOffset + sizeof(uint32_t) * static_cast<size_t>(width_) * height_;
    lamFallbackList_ = gpu::createBuffer(static_cast<GLsizeiptr>(bytes), nullptr, GL_DYNAMIC_STORAGE_BIT);
  }
  const uint32_t zeroCount = 0;  // this frame's count, 0 without a LAM
  if (lamFallbackList_) glNamedBufferSubData(lamFallbackList_.id(), kLamCountedOffset, sizeof zeroCount, &zeroCount);
  for (size_t l = 0; l < lights_.size(); ++l) {
    if (plan_.lights[l].pass == shadow::ShadowPass::kAccum) runAccumulation(static_cast<int>(l));
    if (plan_.lights[l].pass == shadow::ShadowPass::kLam) runLamDisplay(static_cast<int>(l));
  }

  // Shading: pass 0 replaces, the others add.
  glBindFramebuffer(GL_FRAMEBUFFER, shadeFbo_.id());
  glViewport(0, 0, width, height);  // the soft passes above rendered light views at their sizes
  glDisable(GL_DEPTH_TEST);
  for (size_t k = 0; k < shadePasses_.size(); ++k) {
    const ShadePass& sp = shadePasses_[k];
    const gpu::Program& shade = shadeProgram(sp.defines);
    shade.set("uLightCount", static_cast<int>(lights_.size()));
    shade.set("uAmbient", k == 0 ? scene_.ambient : glm::vec3(0.0f));
    shade.set("uPass", static_cast<int>(k));
    shade.set("uShadowLight", shadowLight_);
    shade.set("uSoftLight", sp.softLight);
    glBindTextureUnit(BIND_TEX_GBUFFER_POSITION, position_.id());
    glBindTextureUnit(BIND_TEX_GBUFFER_NORMAL, normal_.id());
    glBindTextureUnit(BIND_TEX_GBUFFER_ALBEDO, albedo_.id());
    if (hardMaps_) glBindTextureUnit(BIND_TEX_VIEW_MAPS, hardMaps_->texture());
    if (sp.softLight >= 0)
      glBindTextureUnit(BIND_TEX_SHADOW_INPUT, shadowInputOf(passes_[sp.softLight].shadowInput, width_, height_).id());
    glBindBufferBase(GL_UNIFORM_BUFFER, BIND_UBO_LIGHTS, lightsUbo_.id());
    glBindBufferBase(GL_UNIFORM_BUFFER, BIND_UBO_OUTLINES, outlinesUbo_.id());
    if (hardViewsInSsbo_) glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BIND_SSBO_HARD_VIEWS, hardViewsBuffer_.id());
    else glBindBufferBase(GL_UNIFORM_BUFFER, BIND_UBO_HARD_VIEWS, hardViewsBuffer_.id());
    if (k == 1) {
      glEnable(GL_BLEND);
      glBlendFunc(GL_ONE, GL_ONE);
    }
    shade.use();
    glBindVertexArray(emptyVao_.id());
    glDrawArrays(GL_TRIANGLES, 0, 3);
  }
  glDisable(GL_BLEND);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  logPass("shade");
}

void Renderer::bindGbufferTargets(int width, int height) {
  glBindFramebuffer(GL_FRAMEBUFFER, gbufferFbo_.id());
  glViewport(0, 0, width, height);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDepthMask(GL_TRUE);
  glDisable(GL_CULL_FACE);
  glDisable(GL_BLEND);
  const float zero[4] = {0, 0, 0, 0};
  for (int i = 0; i < 3; ++i) glClearNamedFramebufferfv(gbufferFbo_.id(), GL_COLOR, i, zero);
  glClearNamedFramebufferfv(gbufferFbo_.id(), GL_DEPTH, 0, zero);
}

void Renderer::renderFloorFrame(const scene::Camera& camera, int width, int height) {
  setView(camera, width, height);
  ensureTargets(width, height);
  if (!floorGbufferProgram_.id()) {
    floorGbufferProgram_ = gpu::Program::graphics("mesh.vert", "floor.frag");
    floorShadeProgram_ = gpu::Program::graphics("fullscreen.vert", "floor.frag");
  }
  bindGbufferTargets(width, height);
  floorGbufferProgram_.set("uViewProj", view_.viewProj);
  glEnable(GL_FRAMEBUFFER_SRGB);
  gpuScene_->drawShaded(floorGbufferProgram_, floorGbufferProgram_);
  glDisable(GL_FRAMEBUFFER_SRGB);
  glBindFramebuffer(GL_FRAMEBUFFER, shadeFbo_.id());
  glDisable(GL_DEPTH_TEST);
  floorShadeProgram_.use();
  glBindVertexArray(emptyVao_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  logPass("floor");
}

Image Renderer::readPositions() const { return readTexture(position_.id(), width_, height_, 4, {"X", "Y", "Z", "A"}); }
namespace {
// shaders/common.glsl octDecode.
glm::vec3 octDecode(glm::vec2 e) {
  glm::vec3 n(e, 1.0f - std::abs(e.x) - std::abs(e.y));
  if (n.z < 0.0f) {
    glm::vec2 s(n.x >= 0.0f ? 1.0f : -1.0f, n.y >= 0.0f ? 1.0f : -1.0f);
    n.x = (1.0f - std::abs(e.y)) * s.x;
    n.y = (1.0f - std::abs(e.x)) * s.y;
  }
  return glm::normalize(n);
}
}  // namespace

Image Renderer::readNormals() const {
  Image packed = readTexture(normal_.id(), width_, height_, 4, {"a", "b", "c", "d"});
  Image out(width_, height_, {"NX", "NY", "NZ", "GX", "GY", "GZ"});
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      glm::vec3 n = octDecode({packed.at(x, y, 0), packed.at(x, y, 1)});
      glm::vec3 g = octDecode({packed.at(x, y, 2), packed.at(x, y, 3)});
      for (int c = 0; c < 3; ++c) {
        out.at(x, y, c) = n[c];
        out.at(x, y, 3 + c) = g[c];
      }
    }
  return out;
}
Image Renderer::readColor() const { return readTexture(color_.id(), width_, height_, 4, {"R", "G", "B", "A"}); }
Image Renderer::readShadow() const { return readTexture(shadow_.id(), width_, height_, 2, {"Y", "A"}); }

}  // namespace penumbra::render
