// Lam: GPU precompute (peel + batched votes) and display binding.
#include "render/lam.h"
#include "gpu/bindings.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>

#include "core/sampling.h"
#include "gpu/timing.h"

namespace penumbra::render {

namespace {

constexpr int kBatch = 32;      // sample views rendered per vote dispatch
constexpr int kFallbackGrid = 4;  // up to 4 x 4 = 16 resident views

// One sample per cell of a kFallbackGrid^2 grid over the light's parameter square (the one
// nearest the cell's centre), so the resident subset covers the light evenly and is centred
// on it (the first sample in each cell would sit at its low corner: CMJ orders them so).
std::vector<int> stratifiedSubset(int n, uint32_t seed) {
  std::vector<int> out;
  if (n <= kFallbackGrid * kFallbackGrid) {
    for (int i = 0; i < n; ++i) out.push_back(i);
    return out;
  }
  std::vector<glm::vec2> u = multiJitteredSamples(n, seed);  // as scene::lightSamples
  std::vector<int> cell(kFallbackGrid * kFallbackGrid, -1);
  std::vector<float> dist(cell.size(), kInfinity);
  for (int i = 0; i < n; ++i) {
    int cx = std::min(static_cast<int>(u[i].x * kFallbackGrid), kFallbackGrid - 1);
    int cy = std::min(static_cast<int>(u[i].y * kFallbackGrid), kFallbackGrid - 1);
    glm::vec2 centre = (glm::vec2(cx, cy) + 0.5f) / float(kFallbackGrid);
    float d2 = glm::dot(u[i] - centre, u[i] - centre);
    size_t c = static_cast<size_t>(cy * kFallbackGrid + cx);
    if (d2 < dist[c]) {
      dist[c] = d2;
      cell[c] = i;
    }
  }
  for (int c : cell)
    if (c >= 0) out.push_back(c);
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace

Lam::Lam(const scene::Light& light, const Bounds3& region, const LamConfig& config)
    : config_(config), light_(light) {
  const int r = config.resolution, layers = config.maxLayers;
  centre_ = shadow::fitLightView(light, light.position, region, r);
  samples_ = scene::lightSamples(light, config.samples, config.seed);
  views_ = shadow::fitLightViews(light, samples_, region, r);
  DepthViews::uploadViews(viewsSsbo_, views_);
  sampleUniforms_ = std::make_unique<SampleViewsUniforms>(views_, light.position);
  fallback_ = stratifiedSubset(config.samples, config.seed);
  std::vector<shadow::LightView> fallbackViews;
  for (int i : fallback_) fallbackViews.push_back(views_[i]);
  fallbackUniforms_ = std::make_unique<SampleViewsUniforms>(fallbackViews, light.position);
  fallbackMaps_ = gpu::createTexture2DArray(GL_DEPTH_COMPONENT32F, r, r, static_cast<int>(fallback_.size()));
  batch_ = std::make_unique<DepthViews>(r, std::min(kBatch, config.samples));

  peel_ = gpu::createTexture2DArray(GL_RGBA32F, r, r, layers);
  previous_ = gpu::createTexture2D(GL_RGBA32F, r, r);
  peelDepth_ = gpu::createTexture2D(GL_DEPTH_COMPONENT32F, r, r);
  lam_ = gpu::createTexture2DArray(GL_RGBA32F, r, r, layers);
  display_ = gpu::createTexture2DArray(GL_RG32UI, r, r, layers);
  GLuint fbo = 0;
  glCreateFramebuffers(1, &fbo);
  fbo_ = gpu::Framebuffer(fbo);
  glNamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, peelDepth_.id(), 0);
  peelProgram_ = gpu::Program::graphics("mesh.vert", "lam_peel.frag");
  voteProgram_ = gpu::Program::compute("lam_vote.comp");
  finalizeProgram_ = gpu::Program::compute("lam_finalize.comp");

  stats_.viewsTotal = config.samples;
  stats_.bytes = static_cast<size_t>(r) * r * layers * 8;
  stats_.scratchBytes = batch_->bytes() + static_cast<size_t>(r) * r * (2 * layers * 16 + 16 + 4);
  stats_.fallbackBytes = static_cast<size_t>(r) * r * 4 * fallback_.size();
}

void Lam::peel(const GpuScene& scene) {
  const int r = config_.resolution;
  const float zero[4] = {0, 0, 0, 0};
  glClearTexImage(peel_.id(), 0, GL_RGBA, GL_FLOAT, zero);
  glClearTexImage(lam_.id(), 0, GL_RGBA, GL_FLOAT, zero);
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, r, r);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDisable(GL_CULL_FACE);
  peelProgram_.set("uViewProj", centre_.viewProj);
  peelProgram_.set("uEye", centre_.eye);
  peelProgram_.set("uAxis", light_.direction);
  peelProgram_.set("uEpsRel", config_.epsilonRel);
  peelProgram_.use();
  glBindTextureUnit(BIND_TEX_PASS_INPUT, previous_.id());
  GLuint query = 0;
  glCreateQueries(GL_ANY_SAMPLES_PASSED, 1, &query);
  stats_.layersUsed = 0;
  for (int k = 0; k < config_.maxLayers; ++k) {
    // Layers 0 .. L-2 peel front to back; the last layer takes the farthest remaining
    // surface, so that where a texel holds more surfaces than layers, what is dropped is the
    // clutter in the middle, not the receiver at the back (usually the ground).
    const bool backMost = k > 0 && k == config_.maxLayers - 1;
    glDepthFunc(backMost ? GL_LESS : GL_GREATER);  // reversed Z: GREATER keeps the nearest
    glNamedFramebufferTextureLayer(fbo_.id(), GL_COLOR_ATTACHMENT0, peel_.id(), 0, k);
    glNamedFramebufferDrawBuffer(fbo_.id(), GL_COLOR_ATTACHMENT0);
    glClearNamedFramebufferfv(fbo_.id(), GL_COLOR, 0, zero);
    glClearDepthf(backMost ? 1.0f : 0.0f);
    glClear(GL_DEPTH_BUFFER_BIT);
    peelProgram_.set("uLayer", k);
    glBeginQuery(GL_ANY_SAMPLES_PASSED, query);
    scene.drawAll();
    glEndQuery(GL_ANY_SAMPLES_PASSED);
    GLuint any = 0;
    glGetQueryObjectuiv(query, GL_QUERY_RESULT, &any);
    if (!any) break;  // no surface left behind the layers so far
    stats_.layersUsed = k + 1;
    if (k + 1 < config_.maxLayers)
      glCopyImageSubData(peel_.id(), GL_TEXTURE_2D_ARRAY, 0, 0, 0, k, previous_.id(), GL_TEXTURE_2D, 0,
                         0, 0, 0, r, r, 1);
  }
  glDepthFunc(GL_GREATER);
  glClearDepthf(0.0f);
  glDeleteQueries(1, &query);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  peeled_ = true;
}

bool Lam::build(const GpuScene& scene, int maxViews) {
  if (!peeled_) stats_.mergeMs += gpu::timeGpuMs([&] { peel(scene); });
  const int r = config_.resolution;
  int budget = maxViews;
  while (!complete() && budget > 0) {
    const int first = stats_.viewsDone;
    const int count = std::min({batch_->capacity(), config_.samples - first, budget});
    stats_.viewsMs += gpu::timeGpuMs([&] {
      batch_->render(scene, views_, first, count);
      // Keep the batch's views that belong to the resident subset.
      while (fallbackDone_ < static_cast<int>(fallback_.size()) && fallback_[fallbackDone_] < first + count) {
        glCopyImageSubData(batch_->texture(), GL_TEXTURE_2D_ARRAY, 0, 0, 0, fallback_[fallbackDone_] - first,
                           fallbackMaps_.id(), GL_TEXTURE_2D_ARRAY, 0, 0, 0, fallbackDone_, r, r, 1);
        ++fallbackDone_;
      }
    });
    stats_.mergeMs += gpu::timeGpuMs([&] {
      const gpu::Program& p = voteProgram_;
      glm::mat4 invView = glm::inverse(centre_.view);
      p.set("uCentreInvView", invView);
      p.set("uCentreProj", glm::vec4(centre_.proj[0][0], centre_.proj[1][1], centre_.proj[2][0], centre_.proj[2][1]));
      p.set("uResolution", r);
      p.set("uLayers", std::max(stats_.layersUsed, 1));
      p.set("uViewFirst", first);
      p.set("uViewCount", count);
      p.set("uBiasRel", config_.biasRel);
      p.set("uWeighted", config_.weighted ? 1 : 0);
      p.set("uLightDir", light_.direction);
      sampleUniforms_->bind(p);
      p.use();
      glBindTextureUnit(BIND_TEX_PASS_INPUT, peel_.id());
      glBindTextureUnit(BIND_TEX_VIEW_MAPS, batch_->texture());
      glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BIND_SSBO_VIEWS, viewsSsbo_.id());
      glBindImageTexture(BIND_IMAGE_OUTPUT, lam_.id(), 0, GL_TRUE, 0, GL_READ_WRITE, GL_RGBA32F);
      glDispatchCompute((r + 7) / 8, (r + 7) / 8, 1);
      glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
    });
    stats_.viewsDone += count;
    budget -= count;
  }
  stats_.mergeMs += gpu::timeGpuMs([&] { finalize(); });
  if (complete() && stats_.layersMax == 0) computeLayerStats();
  return complete();
}

void Lam::finalize() {
  const int r = config_.resolution;
  finalizeProgram_.set("uResolution", r);
  finalizeProgram_.set("uLayers", std::max(stats_.layersUsed, 1));
  finalizeProgram_.use();
  glBindTextureUnit(BIND_TEX_PASS_INPUT, lam_.id());
  glBindImageTexture(BIND_IMAGE_OUTPUT, display_.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RG32UI);
  glDispatchCompute((r + 7) / 8, (r + 7) / 8, 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
}

void Lam::computeLayerStats() {
  // Read back the layer depths once (outside the timed precompute) to count layers.
  const int r = config_.resolution, layers = config_.maxLayers;
  std::vector<float> data(static_cast<size_t>(r) * r * layers * 4);
  glGetTextureImage(peel_.id(), 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(data.size() * 4), data.data());
  size_t covered = 0, total = 0;
  for (int y = 0; y < r; ++y)
    for (int x = 0; x < r; ++x) {
      int n = 0;
      for (int k = 0; k < layers; ++k)
        if (data[((static_cast<size_t>(k) * r + y) * r + x) * 4] != 0.0f) n = k + 1;
      if (n > 0) {
        ++covered;
        total += n;
        stats_.layersMax = std::max(stats_.layersMax, n);
      }
    }
  stats_.layersMean = covered ? double(total) / covered : 0.0;
}

void Lam::bindForDisplay(const gpu::Program& p) const {
  glBindTextureUnit(BIND_TEX_LAM, display_.id());
  p.set("uLamViewProj", centre_.viewProj);
  p.set("uLamView", centre_.view);
  p.set("uLamParams", glm::vec4(centre_.nearPlane, centre_.farPlane, centre_.texelAngle, float(config_.resolution)));
  p.set("uLamEye", glm::vec4(centre_.eye, 1.0f));
  p.set("uLamProj", glm::vec4(centre_.proj[0][0], centre_.proj[1][1], centre_.proj[2][0], centre_.proj[2][1]));
  p.set("uLamLayers", std::max(stats_.layersUsed, 1));
  p.set("uLamEpsRel", config_.epsilonRel);
  glBindTextureUnit(BIND_TEX_LAM_FALLBACK, fallbackMaps_.id());
  fallbackUniforms_->bind(p);
  p.set("uLamFallbackCount", fallbackDone_);
  p.set("uLamWeighted", config_.weighted ? 1 : 0);
  p.set("uLamLightDir", light_.direction);
}

Image Lam::readLayer(int k) const {
  const int r = config_.resolution;
  std::vector<float> data(static_cast<size_t>(r) * r * 4);
  glGetTextureSubImage(lam_.id(), 0, 0, 0, k, r, r, 1, GL_RGBA, GL_FLOAT,
                       static_cast<GLsizei>(data.size() * 4), data.data());
  Image out(r, r, {"depth", "ATT"});
  for (int y = 0; y < r; ++y)
    for (int x = 0; x < r; ++x) {
      const float* e = &data[(static_cast<size_t>(r - 1 - y) * r + x) * 4];  // GL rows bottom-up
      out.at(x, y, 0) = e[0];
      out.at(x, y, 1) = e[2] > 0.0f ? e[1] / e[2] : 0.0f;
    }
  return out;
}

}  // namespace penumbra::render
