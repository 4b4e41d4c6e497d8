// Renderer: pass orchestration, targets, read-back.
#include "render/renderer.h"
#include "gpu/bindings.h"
#include "render/gpu_layouts.h"

#include <algorithm>

#include "core/error.h"
#include "core/projection.h"
#include "gpu/timing.h"
#include "shadow/bias.h"
#include "shadow/shadow_region.h"

namespace penumbra::render {

namespace {

using shadow::Method;

constexpr int kAccumBatch = 32;

const char* shadowDefine(Method m) {
  switch (m) {
    case Method::kNone: return "SHADOW_NONE";
    case Method::kHard: return "SHADOW_HARD";
    case Method::kPcss: return "SHADOW_PCSS";
    case Method::kLam: return "SHADOW_LAM";
    case Method::kAccum:
    case Method::kRaytrace:
    case Method::kCbrt: return "SHADOW_TEXTURE";
  }
  return "SHADOW_NONE";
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
    : scene_(scene), lights_(scene.lights), gpuScene_(std::make_unique<GpuScene>(scene)) {
  region_ = gpuScene_->bounds();
  glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE);
  gbufferProgram_ = gpu::Program::graphics("mesh.vert", "gbuffer.frag");
  if (gpuScene_->hasTextures())
    gbufferTexturedProgram_ = gpu::Program::graphics("mesh.vert", "gbuffer.frag", {"HAS_TEXTURE"});
  GLuint vao = 0;
  glCreateVertexArrays(1, &vao);
  emptyVao_ = gpu::VertexArray(vao);
  for (scene::Light& l : lights_)
    if (!l.isArea()) {  // a point light's views look at the scene
      glm::vec3 d = region_.centre() - l.position;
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
  lam_.reset();
  hardMaps_.reset();
  accumFaces_.clear();
}

void Renderer::setSettings(const shadow::ShadowSettings& s) {
  const shadow::ShadowSettings& o = settings_;
  bool changed = s.method != o.method || s.lightSamples != o.lightSamples || s.lamSize != o.lamSize ||
                 s.bias != o.bias || s.maxLayers != o.maxLayers || s.weighting != o.weighting ||
                 s.seed != o.seed || s.keepSamples != o.keepSamples ||
                 s.singleView != o.singleView;
  settings_ = s;
  if (changed) invalidate();
}

void Renderer::setLight(int i, const scene::Light& light) {
  PENUMBRA_CHECK(i >= 0 && i < static_cast<int>(lights_.size()), "light index");
  lights_[i] = light;
  invalidate();
}

bool Renderer::precomputeComplete() const {
  return precomputeValid_ && (!lam_ || lam_->complete());
}

void Renderer::buildHardMaps() {
  hardViews_.clear();
  hardSlot_.assign(lights_.size(), -1);
  hardFaces_.assign(lights_.size(), 0);
  for (size_t l = 0; l < lights_.size(); ++l) {
    shadow::ShadowPass pass = plan_.lights[l].pass;
    if (pass != shadow::ShadowPass::kHardMap && pass != shadow::ShadowPass::kPcss) continue;
    hardSlot_[l] = static_cast<int>(hardViews_.size());
    for (const shadow::LightFace& f : plan_.lights[l].faces) {
      hardViews_.push_back(shadow::fitLightView(lights_[l], f, lights_[l].position, regions_[l].bounds, settings_.lamSize));
      ++hardFaces_[l];
    }
  }
  DepthViews::uploadViews(hardViewsSsbo_, hardViews_);
  if (hardViews_.empty()) return;
  hardMaps_ = std::make_unique<DepthViews>(settings_.lamSize, static_cast<int>(hardViews_.size()));
  precomputeTimings_.viewsMs += gpu::timeGpuMs(
      [&] { hardMaps_->render(*gpuScene_, hardViews_, 0, static_cast<int>(hardViews_.size())); });
  logPass("hard_maps");
}

bool Renderer::precompute(int maxLamViews) {
  if (!precomputeValid_) {
    PENUMBRA_CHECK(!lights_.empty(), "scene without lights");
    regions_.clear();
    for (const scene::Light& l : lights_) regions_.push_back(shadow::lightRegion(scene_, l));
    region_ = regions_[0].bounds;
    plan_ = shadow::makePlan(lights_, regions_, gpuScene_->hasTextures(), settings_);
    const scene::Light& light0 = lights_[0];
    const std::vector<shadow::LightFace>& faces0 = plan_.lights[0].faces;
    shadow::LightView centre = shadow::fitLightView(light0, faces0.empty() ? shadow::singleFace(light0) : faces0[0],
                                                    light0.position, region_, settings_.lamSize);
    epsilon_ = settings_.bias >= 0.0f ? settings_.bias : shadow::defaultEpsilon(centre, region_);
    epsilonRel_ = shadow::relativeEpsilon(epsilon_, centre, region_);
    buildHardMaps();
    if (plan_.lights[0].pass == shadow::ShadowPass::kLam) {
      LamConfig c;
      c.samples = plan_.samples;
      c.resolution = settings_.lamSize;
      c.maxLayers = settings_.maxLayers;
      c.epsilonRel = epsilonRel_;
      c.biasRel = epsilonRel_;
      c.weighted = settings_.weighting == shadow::LamWeighting::kIrradiance;
      c.seed = settings_.seed;
      c.faces = faces0;
      lam_ = std::make_unique<Lam>(light0, region_, c);
    }
    if (plan_.lights[0].pass == shadow::ShadowPass::kAccum) {
      const std::vector<glm::vec3> eyes = scene::lightSamples(light0, plan_.samples, settings_.seed);
      std::vector<shadow::LightView> centres;
      for (const shadow::LightFace& f : faces0) {
        AccumFace a;
        a.views = shadow::fitLightViews(light0, f, eyes, region_, settings_.lamSize);
        DepthViews::uploadViews(a.ssbo, a.views);
        if (shadow::eyesOnViewPlane(f))
          a.uniforms = std::make_unique<SampleViewsUniforms>(a.views, light0.position);
        accumFaces_.push_back(std::move(a));
        centres.push_back(shadow::fitLightView(light0, f, light0.position, region_, settings_.lamSize));
      }
      DepthViews::uploadViews(accumFaceViewsSsbo_, centres);
      accumBatch_ = std::make_unique<DepthViews>(settings_.lamSize, std::min(kAccumBatch, plan_.samples));
      if (!accumProgram_.id()) accumProgram_ = gpu::Program::compute("accum_vote.comp");
    }
    uploadLights();  // after the hard-map slots are known
    precomputeValid_ = true;
  }
  if (lam_ && !lam_->complete()) {
    LamStats before = lam_->stats();
    lam_->build(*gpuScene_, maxLamViews);
    precomputeTimings_.viewsMs += lam_->stats().viewsMs - before.viewsMs;
    precomputeTimings_.mergeMs += lam_->stats().mergeMs - before.mergeMs;
    logPass("lam_precompute");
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
  shadowInput_ = gpu::createTexture2D(GL_RG32F, w, h);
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

void Renderer::setShadowImage(const Image& factor) {
  PENUMBRA_CHECK(factor.width() == width_ && factor.height() == height_, "shadow image size");
  std::vector<float> rg(static_cast<size_t>(width_) * height_ * 2);
  for (int y = 0; y < height_; ++y)
    for (int x = 0; x < width_; ++x) {
      size_t i = (static_cast<size_t>(height_ - 1 - y) * width_ + x) * 2;  // GL rows bottom-up
      rg[i] = factor.at(x, y, 0);
      rg[i + 1] = 1.0f;
    }
  glTextureSubImage2D(shadowInput_.id(), 0, 0, 0, width_, height_, GL_RG, GL_FLOAT, rg.data());
}

void Renderer::runAccumulation() {
  const float zero[4] = {0, 0, 0, 0};
  glClearTexImage(shadowInput_.id(), 0, GL_RG, GL_FLOAT, zero);
  const gpu::Program& p = accumProgram_;
  const int faces = static_cast<int>(accumFaces_.size());
  for (int face = 0; face < faces; ++face) {
    const AccumFace& af = accumFaces_[face];
    const int n = static_cast<int>(af.views.size());
    for (int first = 0; first < n; first += accumBatch_->capacity()) {
      int count = std::min(accumBatch_->capacity(), n - first);
      accumBatch_->render(*gpuScene_, af.views, first, count);
      glProgramUniform2i(p.id(), p.location("uSize"), width_, height_);
      p.set("uViewFirst", first);
      p.set("uViewCount", count);
      p.set("uBiasRel", epsilonRel_);
      p.set("uLightCentre", lights_[0].position);
      p.set("uLightDir", lights_[0].direction);
      p.set("uWeighted", settings_.weighting == shadow::LamWeighting::kIrradiance ? 1 : 0);
      p.set("uFace", face);
      p.set("uFaceCount", faces);
      p.set("uGeneral", af.uniforms ? 0 : 1);
      if (af.uniforms) af.uniforms->bind(p);
      p.use();
      glBindTextureUnit(BIND_TEX_GBUFFER_POSITION, position_.id());
      glBindTextureUnit(BIND_TEX_GBUFFER_NORMAL, normal_.id());
      glBindTextureUnit(BIND_TEX_VIEW_MAPS, accumBatch_->texture());
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BIND_SSBO_VIEWS, af.ssbo.id());
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BIND_SSBO_FACE_VIEWS, accumFaceViewsSsbo_.id());
      glBindImageTexture(BIND_IMAGE_OUTPUT, shadowInput_.id(), 0, GL_FALSE, 0, GL_READ_WRITE, GL_RG32F);
      glDispatchCompute((width_ + 7) / 8, (height_ + 7) / 8, 1);
      glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    }
  }
  logPass("accum_views");
}

const gpu::Program& Renderer::shadeProgram() {
  int m = static_cast<int>(settings_.method);
  if (shadeProgramMethod_ != m) {
    shadeProgram_ = gpu::Program::graphics("fullscreen.vert", "shade.frag", {shadowDefine(settings_.method)});
    shadeProgramMethod_ = m;
  }
  return shadeProgram_;
}

void Renderer::uploadLights() {
  std::vector<LightGpu> gl;
  std::vector<glm::vec4> outline;
  for (size_t l = 0; l < lights_.size(); ++l) {
    const scene::Light& L = lights_[l];
    LightGpu g{};
    float type = L.type == scene::LightType::kPoint ? 0.0f : L.type == scene::LightType::kRect ? 1.0f : 2.0f;
    g.position = glm::vec4(L.position, type);
    g.direction = glm::vec4(L.direction, L.shadows && settings_.method != Method::kNone ? 1.0f : 0.0f);
    g.radiance = glm::vec4(L.color * L.intensity, 0.0f);
    g.outline = glm::ivec4(static_cast<int>(outline.size()), 0, l < hardSlot_.size() ? hardSlot_[l] : -1,
                           l < hardFaces_.size() ? hardFaces_[l] : 0);
    if (L.isArea())
      for (const glm::vec3& v : L.outline()) outline.emplace_back(v, 1.0f);
    g.outline.y = static_cast<int>(outline.size()) - g.outline.x;
    gl.push_back(g);
  }
  lightsSsbo_ = gpu::createBuffer(static_cast<GLsizeiptr>(gl.size() * sizeof(LightGpu)), gl.data(), 0);
  outlinesSsbo_ = gpu::createBuffer(static_cast<GLsizeiptr>(std::max<size_t>(outline.size(), 1) * 16),
                                    outline.empty() ? nullptr : outline.data(), 0);
}

void Renderer::renderFrame(const scene::Camera& camera, int width, int height) {
  if (!precomputeValid_) precompute();  // a progressive caller has already started it
  ensureTargets(width, height);
  eye_ = camera.position;

  // G-buffer.
  glm::vec2 nf = scene_.nearFar(camera.position);
  glm::mat4 viewProj = reversedZPerspective(camera.fovY, float(width) / float(height), nf.x, nf.y) * camera.view();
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
  for (const gpu::Program* p : {&gbufferProgram_, &gbufferTexturedProgram_}) {
    if (!p->id()) continue;
    p->set("uViewProj", viewProj);
    p->set("uEye", camera.position);
  }
  glEnable(GL_FRAMEBUFFER_SRGB);  // encode albedo into its sRGB target
  gpuScene_->drawShaded(gbufferProgram_, gbufferTexturedProgram_.id() ? gbufferTexturedProgram_ : gbufferProgram_);
  logPass("gbuffer");

  glDisable(GL_FRAMEBUFFER_SRGB);

  // Per-frame shadow passes.
  if (settings_.method == Method::kAccum && !accumFaces_.empty()) runAccumulation();

  // Shading.
  const gpu::Program& shade = shadeProgram();
  glBindFramebuffer(GL_FRAMEBUFFER, shadeFbo_.id());
  glDisable(GL_DEPTH_TEST);
  shade.set("uLightCount", static_cast<int>(lights_.size()));
  shade.set("uAmbient", scene_.ambient);
  shade.set("uBiasRel", epsilonRel_);
  if (settings_.method == Method::kPcss && !lights_.empty())
    shade.set("uPcssLightSize", lights_[0].type == scene::LightType::kDisk ? 2.0f * lights_[0].radius
                                                                            : std::sqrt(lights_[0].area()));
  glBindTextureUnit(BIND_TEX_GBUFFER_POSITION, position_.id());
  glBindTextureUnit(BIND_TEX_GBUFFER_NORMAL, normal_.id());
  glBindTextureUnit(BIND_TEX_GBUFFER_ALBEDO, albedo_.id());
  if (hardMaps_) glBindTextureUnit(BIND_TEX_VIEW_MAPS, hardMaps_->texture());
  glBindTextureUnit(BIND_TEX_SHADOW_INPUT, shadowInput_.id());
  if (lam_) lam_->bindForDisplay(shade);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BIND_SSBO_LIGHTS, lightsSsbo_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BIND_SSBO_OUTLINES, outlinesSsbo_.id());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BIND_SSBO_HARD_VIEWS, hardViewsSsbo_.id());
  shade.use();
  glBindVertexArray(emptyVao_.id());
  glDrawArrays(GL_TRIANGLES, 0, 3);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  logPass("shade");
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
