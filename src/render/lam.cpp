// Lam: GPU precompute (peel + batched votes) and display binding.
#include "render/lam.h"
#include "gpu/bindings.h"

#include <glm/gtc/type_ptr.hpp>

#include <algorithm>
#include <string>

#include "core/error.h"
#include "core/sampling.h"
#include "gpu/timing.h"

namespace penumbra::render {

namespace {

constexpr int kBatch = 32;      // sample views rendered per vote dispatch
constexpr int kFallbackGrid = 4;  // up to 4 x 4 = 16 resident views per face
static_assert(kFallbackGrid * kFallbackGrid <= LAM_RESIDENT_PER_FACE, "the resident views' uniform block");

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

// The texels [x0, x1) x [y0, y1) of a face's centre view (res^2) that the views of face kind
// `other` may send votes to (shadow::crossFacePoints), with a texel of margin each side; an
// empty rectangle where they reach nothing.
glm::ivec4 crossFaceRect(const scene::Light& light, const shadow::LightView& centre, shadow::FaceKind other,
                         const std::vector<Bounds3>& boxes, float scale, int res) {
  glm::vec2 lo(kInfinity), hi(-kInfinity);
  for (const glm::vec3& p : shadow::crossFacePoints(light, centre, other, boxes, scale)) {
    const glm::vec4 c = centre.viewProj * glm::vec4(p, 1.0f);
    const glm::vec2 t = (glm::vec2(c) / c.w * 0.5f + 0.5f) * static_cast<float>(res);
    lo = glm::min(lo, t), hi = glm::max(hi, t);
  }
  if (lo.x > hi.x) return glm::ivec4(0);
  return glm::clamp(glm::ivec4(glm::floor(lo) - 1.0f, glm::ceil(hi) + 1.0f), glm::ivec4(0), glm::ivec4(res));
}

}  // namespace

Lam::Lam(const scene::Light& light, const Bounds3& region, const LamConfig& config)
    : config_(config),
      light_(light),
      lightAxes_(light.right(), light.upOrtho(), light.direction),
      horizonExtent_(light.extentAlong(light.right()), light.extentAlong(light.upOrtho()),
                     light.extentAlong(light.direction)) {
  const int r = config.resolution, layers = config.maxLayers;
  samples_ = scene::lightSamples(light, config.samples, config.seed);
  std::vector<shadow::LightFace> faces = config.faces;
  if (faces.empty()) faces.push_back(shadow::singleFace(light));
  PENUMBRA_CHECK(faces.size() <= MAX_LIGHT_FACES, "at most MAX_LIGHT_FACES faces");
  const std::vector<int> subset = stratifiedSubset(config.samples, config.seed);
  std::vector<shadow::LightView> resident;
  PENUMBRA_CHECK(config.faceResolutions.empty() || config.faceResolutions.size() == faces.size(),
                 "one resolution per face");
  for (size_t i = 0; i < faces.size(); ++i) {
    const shadow::LightFace& lf = faces[i];
    Face f;
    f.face = lf;
    f.resolution = config.faceResolutions.empty() ? r : config.faceResolutions[i];
    PENUMBRA_CHECK(f.resolution >= 1 && f.resolution <= r, "a face's resolution is at most the LAM's");
    f.centre = shadow::fitLightView(light, lf, light.position, region, f.resolution);
    f.views = shadow::fitSampleViews(light, faces, i, samples_, region, config.regionParts, f.resolution, config.pointFaces);
    DepthViews::uploadViews(f.viewsSsbo, f.views);
    if (shadow::eyesOnViewPlane(lf))
      f.uniforms = std::make_unique<SampleViewsUniforms>(f.views, light.position);
    f.fallback = subset;
    f.fallbackFirst = static_cast<int>(resident.size());
    for (int i : f.fallback) resident.push_back(f.views[i]);
    faces_.push_back(std::move(f));
  }
  const int faceCount = static_cast<int>(faces_.size());
  const std::vector<Bounds3> boxes = config.regionParts.empty() ? std::vector<Bounds3>{region} : config.regionParts;
  // Each face's layers take all of its own views' votes, and, with votes from each light
  // point's faces, the other faces' within the band they can reach.
  for (const Face& f : faces_)
    for (const Face& g : faces_)
      voteRects_.push_back(&f == &g           ? glm::ivec4(0, 0, f.resolution, f.resolution)
                           : config.pointFaces ? crossFaceRect(light, f.centre, g.face.kind, boxes, region.diagonal(),
                                                               f.resolution)
                                               : glm::ivec4(0));
  DepthViews::uploadViews(fallbackUbo_, resident, MAX_LAM_RESIDENT);
  fallbackMaps_ = gpu::createTexture2DArray(GL_DEPTH_COMPONENT32F, r, r, static_cast<int>(resident.size()));
  batch_ = std::make_unique<DepthViews>(r, std::min(kBatch, config.samples));

  peel_ = gpu::createTexture2DArray(GL_RGBA32F, r, r, layers * faceCount);
  previous_ = gpu::createTexture2D(GL_RGBA32F, r, r);
  peelDepth_ = gpu::createTexture2D(GL_DEPTH_COMPONENT32F, r, r);
  lam_ = gpu::createTexture2DArray(GL_RGBA32F, r, r, layers * faceCount);
  display_ = gpu::createTexture2DArray(GL_RG32UI, r, r, layers * faceCount);
  GLuint fbo = 0;
  glCreateFramebuffers(1, &fbo);
  fbo_ = gpu::Framebuffer(fbo);
  glNamedFramebufferTexture(fbo, GL_DEPTH_ATTACHMENT, peelDepth_.id(), 0);
  peelProgram_ = gpu::Program::graphics("mesh.vert", "lam_peel.frag");
  voteProgram_ = gpu::Program::compute("lam_vote.comp", config.pointFaces ? std::vector<std::string>{"POINT_FACES"}
                                                                          : std::vector<std::string>{});
  if (config.pointFaces) FaceOwners(light, faces).apply(voteProgram_);  // what POINT_FACES reads
  finalizeProgram_ = gpu::Program::compute("lam_finalize.comp");
  const std::vector<std::string> faceDefine = {"LAM_FACES " + std::to_string(faceCount)};
  displayProgram_ = gpu::Program::compute("lam_shadow.comp", faceDefine);
  fallbackProgram_ = gpu::Program::compute("lam_fallback.comp", faceDefine);
  const float zero[4] = {0, 0, 0, 0};
  glClearTexImage(peel_.id(), 0, GL_RGBA, GL_FLOAT, zero);
  glClearTexImage(lam_.id(), 0, GL_RGBA, GL_FLOAT, zero);
  const GLuint zeroU[4] = {0, 0, 0, 0};
  glClearTexImage(display_.id(), 0, GL_RG_INTEGER, GL_UNSIGNED_INT, zeroU);

  stats_.faces = faceCount;
  stats_.viewsTotal = config.samples * faceCount;
  stats_.bytes = static_cast<size_t>(r) * r * layers * 8 * faceCount;
  stats_.scratchBytes = batch_->bytes() + static_cast<size_t>(r) * r * (2 * layers * faceCount * 16 + 16 + 4);
  stats_.fallbackBytes = static_cast<size_t>(r) * r * 4 * resident.size();
}

void Lam::peel(const GpuScene& scene, Face& f, int index) {
  const int r = f.resolution;
  const float zero[4] = {0, 0, 0, 0};
  GLint callerViewport[4];
  glGetIntegerv(GL_VIEWPORT, callerViewport);  // restored below
  glBindFramebuffer(GL_FRAMEBUFFER, fbo_.id());
  glViewport(0, 0, r, r);
  glEnable(GL_DEPTH_TEST);
  glDepthFunc(GL_GREATER);
  glDisable(GL_CULL_FACE);
  peelProgram_.set("uViewProj", f.centre.viewProj);
  peelProgram_.set("uEye", f.centre.eye);
  peelProgram_.set("uAxis", f.centre.axis);
  peelProgram_.set("uEpsRel", config_.epsilonRel);
  peelProgram_.use();
  glBindTextureUnit(BIND_TEX_PASS_INPUT, previous_.id());
  GLuint query = 0;
  glCreateQueries(GL_ANY_SAMPLES_PASSED, 1, &query);
  f.layersUsed = 0;
  const int slice0 = index * config_.maxLayers;
  for (int k = 0; k < config_.maxLayers; ++k) {
    // Layers 0 .. L-2 peel front to back; the last layer takes the farthest remaining
    // surface, so that where a texel holds more surfaces than layers, what is dropped is the
    // clutter in the middle, not the receiver at the back (usually the ground).
    const bool backMost = k > 0 && k == config_.maxLayers - 1;
    glDepthFunc(backMost ? GL_LESS : GL_GREATER);  // reversed Z: GREATER keeps the nearest
    glNamedFramebufferTextureLayer(fbo_.id(), GL_COLOR_ATTACHMENT0, peel_.id(), 0, slice0 + k);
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
    f.layersUsed = k + 1;
    if (k + 1 < config_.maxLayers)
      glCopyImageSubData(peel_.id(), GL_TEXTURE_2D_ARRAY, 0, 0, 0, slice0 + k, previous_.id(), GL_TEXTURE_2D, 0,
                         0, 0, 0, r, r, 1);
  }
  glDepthFunc(GL_GREATER);
  glClearDepthf(0.0f);
  glDeleteQueries(1, &query);
  glBindFramebuffer(GL_FRAMEBUFFER, 0);
  glViewport(callerViewport[0], callerViewport[1], callerViewport[2], callerViewport[3]);
  f.peeled = true;
  stats_.layersUsed = 0;
  for (const Face& g : faces_) stats_.layersUsed = std::max(stats_.layersUsed, g.layersUsed);
}

bool Lam::vote(int index, int viewFace, int first, int count) {
  const Face& f = faces_[index];
  const Face& views = faces_[viewFace];
  const int r = f.resolution;
  const glm::ivec4 rect = voteRects_[static_cast<size_t>(index) * faces_.size() + viewFace];
  if (rect.z <= rect.x || rect.w <= rect.y) return false;  // these views take none of the face's votes
  const gpu::Program& p = voteProgram_;
  p.set("uCentreInvView", glm::inverse(f.centre.view));
  p.set("uCentreView", f.centre.view);
  p.set("uCentreProj", glm::vec4(f.centre.proj[0][0], f.centre.proj[1][1], f.centre.proj[2][0], f.centre.proj[2][1]));
  p.set("uResolution", r);
  p.set("uLayers", std::max(f.layersUsed, 1));
  p.set("uViewFirst", first);
  p.set("uViewCount", count);
  p.set("uBiasRel", config_.biasRel);
  p.set("uWeighted", config_.weighted ? 1 : 0);
  p.set("uLightDir", light_.direction);
  p.set("uSliceFirst", index * config_.maxLayers);
  glProgramUniform4i(p.id(), p.location("uTexelRect"), rect.x, rect.y, rect.z, rect.w);
  p.set("uViewFace", viewFace);
  p.set("uOwnFace", index);
  p.set("uGeneral", views.uniforms ? 0 : 1);
  if (views.uniforms) views.uniforms->bind(p);
  p.use();
  glBindTextureUnit(BIND_TEX_PASS_INPUT, peel_.id());
  glBindTextureUnit(BIND_TEX_VIEW_MAPS, batch_->texture());
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BIND_SSBO_VIEWS, views.viewsSsbo.id());
  glBindImageTexture(BIND_IMAGE_OUTPUT, lam_.id(), 0, GL_TRUE, 0, GL_READ_WRITE, GL_RGBA32F);
  glDispatchCompute((rect.z - rect.x + 7) / 8, (rect.w - rect.y + 7) / 8, 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
  return true;
}

bool Lam::build(const GpuScene& scene, int maxViews) {
  int budget = maxViews;
  std::vector<char> touched(faces_.size(), 0);
  // Batch by batch, the face with the fewest views voted next: a progressive rebuild shows
  // every face partly built (normalized by its views so far) before any is complete.
  while (!complete() && budget > 0) {
    int index = 0;
    for (int i = 1; i < faceCount(); ++i)
      if (faces_[i].viewsDone < faces_[index].viewsDone) index = i;
    Face& f = faces_[index];
    // The face's layers before its votes; with votes from each light point's faces, every
    // face's, since a batch of one face's views votes into all of them.
    for (int i = 0; i < faceCount(); ++i)
      if (!faces_[i].peeled && (i == index || config_.pointFaces))
        stats_.mergeMs += gpu::timeGpuMs([&] { peel(scene, faces_[i], i); });
    const int first = f.viewsDone;
    const int count = std::min({batch_->capacity(), config_.samples - first, budget});
    stats_.viewsMs += gpu::timeGpuMs([&] {
      batch_->render(scene, f.views, first, count);
      // Keep the batch's views that belong to the resident subset.
      while (f.fallbackDone < static_cast<int>(f.fallback.size()) && f.fallback[f.fallbackDone] < first + count) {
        glCopyImageSubData(batch_->texture(), GL_TEXTURE_2D_ARRAY, 0, 0, 0, f.fallback[f.fallbackDone] - first,
                           fallbackMaps_.id(), GL_TEXTURE_2D_ARRAY, 0, 0, 0, f.fallbackFirst + f.fallbackDone,
                           f.resolution, f.resolution, 1);
        ++f.fallbackDone;
      }
    });
    stats_.mergeMs += gpu::timeGpuMs([&] {
      for (int i = 0; i < faceCount(); ++i)
        if (vote(i, index, first, count)) touched[i] = 1;
    });
    f.viewsDone += count;
    stats_.viewsDone += count;
    budget -= count;
  }
  for (int i = 0; i < faceCount(); ++i)
    if (touched[i]) stats_.mergeMs += gpu::timeGpuMs([&] { finalize(faces_[i], i); });
  if (complete() && stats_.layersMax == 0) computeLayerStats();
  return complete();
}

void Lam::finalize(const Face& f, int index) {
  const int r = f.resolution;
  finalizeProgram_.set("uResolution", r);
  finalizeProgram_.set("uLayers", std::max(f.layersUsed, 1));
  finalizeProgram_.set("uSliceFirst", index * config_.maxLayers);
  finalizeProgram_.use();
  glBindTextureUnit(BIND_TEX_PASS_INPUT, lam_.id());
  glBindImageTexture(BIND_IMAGE_OUTPUT, display_.id(), 0, GL_TRUE, 0, GL_WRITE_ONLY, GL_RG32UI);
  glDispatchCompute((r + 7) / 8, (r + 7) / 8, 1);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT);
}

void Lam::computeLayerStats() {
  // Read back the layer depths once (outside the timed precompute) to count layers.
  const int r = config_.resolution, layers = config_.maxLayers;
  const int slices = layers * faceCount();
  std::vector<float> data(static_cast<size_t>(r) * r * slices * 4);
  glGetTextureImage(peel_.id(), 0, GL_RGBA, GL_FLOAT, static_cast<GLsizei>(data.size() * 4), data.data());
  size_t covered = 0, total = 0;
  for (int f = 0; f < faceCount(); ++f)
    for (int y = 0; y < faces_[f].resolution; ++y)
      for (int x = 0; x < faces_[f].resolution; ++x) {
        int n = 0;
        for (int k = 0; k < layers; ++k)
          if (data[((static_cast<size_t>(f * layers + k) * r + y) * r + x) * 4] != 0.0f) n = k + 1;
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
  p.set("uLamFaces", faceCount());
  p.set("uLamSlices", config_.maxLayers);
  for (int f = 0; f < faceCount(); ++f) {
    const shadow::LightView& c = faces_[f].centre;
    const std::string i = "[" + std::to_string(f) + "]";
    auto set = [&](const char* name, const auto& value) { p.set((name + i).c_str(), value); };
    set("uLamViewProj", c.viewProj);
    set("uLamView", c.view);
    set("uLamParams", glm::vec4(c.nearPlane, c.farPlane, c.texelAngle, float(faces_[f].resolution)));
    set("uLamProj", glm::vec4(c.proj[0][0], c.proj[1][1], c.proj[2][0], c.proj[2][1]));
    set("uLamLayers", std::max(faces_[f].layersUsed, 1));
    set("uLamFallbackFirst", faces_[f].fallbackFirst);
    set("uLamFallbackCount", faces_[f].fallbackDone);
  }
  p.set("uLamEye", glm::vec4(light_.position, 1.0f));
  p.set("uLamLightAxes", lightAxes_);
  p.set("uLamHorizonExtent", horizonExtent_);
  p.set("uLamEpsRel", config_.epsilonRel);
  glBindTextureUnit(BIND_TEX_LAM_FALLBACK, fallbackMaps_.id());
  glBindBufferBase(GL_UNIFORM_BUFFER, BIND_UBO_LAM_RESIDENT, fallbackUbo_.id());
  p.set("uLamWeighted", config_.weighted ? 1 : 0);
  p.set("uLamLightDir", light_.direction);
}

void Lam::display(GLuint position, GLuint normal, GLuint factor, GLuint list, int width, int height) const {
  const GLuint reset[4] = {0, 1, 1, 0};  // no groups yet (y = z = 1), an empty list
  glNamedBufferSubData(list, 0, sizeof reset, reset);
  glBindTextureUnit(BIND_TEX_GBUFFER_POSITION, position);
  glBindTextureUnit(BIND_TEX_GBUFFER_NORMAL, normal);
  glBindImageTexture(BIND_IMAGE_OUTPUT, factor, 0, GL_FALSE, 0, GL_WRITE_ONLY, GL_RG32F);
  glBindBufferBase(GL_SHADER_STORAGE_BUFFER, BIND_SSBO_LAM_FALLBACK, list);
  // The layers, every pixel.
  bindForDisplay(displayProgram_);
  glProgramUniform2i(displayProgram_.id(), displayProgram_.location("uSize"), width, height);
  displayProgram_.use();
  glDispatchCompute((width + LAM_DISPLAY_GROUP_X - 1) / LAM_DISPLAY_GROUP_X,
                    (height + LAM_DISPLAY_GROUP_Y - 1) / LAM_DISPLAY_GROUP_Y, 1);
  glMemoryBarrier(GL_SHADER_STORAGE_BARRIER_BIT | GL_COMMAND_BARRIER_BIT);
  // The resident views, the listed pixels only.
  bindForDisplay(fallbackProgram_);
  fallbackProgram_.use();
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, list);
  glDispatchComputeIndirect(0);
  glBindBuffer(GL_DISPATCH_INDIRECT_BUFFER, 0);
  glMemoryBarrier(GL_TEXTURE_FETCH_BARRIER_BIT | GL_SHADER_IMAGE_ACCESS_BARRIER_BIT);
}

Image Lam::readLayer(int k, int face) const {
  const int r = faces_[face].resolution;
  std::vector<float> data(static_cast<size_t>(r) * r * 4);
  glGetTextureSubImage(lam_.id(), 0, 0, 0, face * config_.maxLayers + k, r, r, 1, GL_RGBA, GL_FLOAT,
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
