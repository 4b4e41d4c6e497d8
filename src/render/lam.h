// The layered attenuation map (paper section 1): built on the GPU by depth-peeling the
// light-centre view and counting each entry's votes against N light-sample depth views,
// batch by batch (so the previewer can rebuild progressively); looked up per pixel by
// shaders/lam_lookup.glsl.
#pragma once
#include <climits>
#include <memory>
#include <vector>

#include "core/image.h"
#include "gpu/program.h"
#include "gpu/resources.h"
#include "render/depth_views.h"
#include "render/gpu_scene.h"
#include "scene/light.h"
#include "shadow/light_view.h"

namespace penumbra::render {

struct LamConfig {
  int samples = 64;       // N light-sample views
  int resolution = 512;   // texels per side
  int maxLayers = 4;      // layers per texel; deeper surfaces are dropped (see README)
  float epsilonRel = 0.0f;  // layer epsilon, fraction of centre-view depth (shadow/bias.h)
  float biasRel = 0.0f;     // shadow-compare tolerance, fraction of view depth
  bool weighted = false;    // irradiance-weighted votes
  uint32_t seed = 1;
};

struct LamStats {
  double viewsMs = 0.0;  // rendering the N depth views
  double mergeMs = 0.0;  // peeling the centre view and voting (the LAM's own work)
  int viewsDone = 0;
  int viewsTotal = 0;
  int layersUsed = 0;      // layers holding any entry
  double layersMean = 0.0; // per covered texel
  int layersMax = 0;
  size_t bytes = 0;        // GPU memory of the LAM itself (what display reads)
  size_t scratchBytes = 0; // depth-view batch and peel buffers used while building
  size_t fallbackBytes = 0; // the resident fallback views, read by display
};

class Lam {
 public:
  Lam(const scene::Light& light, const Bounds3& region, const LamConfig& config);

  // Continues the build: peels the centre view on the first call, then renders and votes up
  // to `maxViews` more sample views. Returns true once all N views have voted.
  bool build(const GpuScene& scene, int maxViews = INT_MAX);
  bool complete() const { return stats_.viewsDone == config_.samples; }
  // Binds the LAM at texture unit 5 and sets lam_lookup.glsl's uniforms on `program`.
  void bindForDisplay(const gpu::Program& program) const;

  const LamStats& stats() const { return stats_; }
  const LamConfig& config() const { return config_; }
  const shadow::LightView& centreView() const { return centre_; }
  const std::vector<glm::vec3>& samplePoints() const { return samples_; }
  // Layer k as an image (row 0 at the top): channels depth (metres, 0 empty) and ATT.
  Image readLayer(int k) const;

 private:
  void peel(const GpuScene& scene);
  void computeLayerStats();
  void finalize();

  LamConfig config_;
  scene::Light light_;
  shadow::LightView centre_;
  std::vector<glm::vec3> samples_;
  std::vector<shadow::LightView> views_;
  gpu::Buffer viewsSsbo_;
  std::unique_ptr<SampleViewsUniforms> sampleUniforms_;
  // The stratified subset of sample views kept resident for points the LAM cannot answer
  // (shaders/lam_lookup.glsl): indices into views_, ascending, and their depth maps.
  std::vector<int> fallback_;
  int fallbackDone_ = 0;
  gpu::Texture fallbackMaps_;
  std::unique_ptr<SampleViewsUniforms> fallbackUniforms_;
  std::unique_ptr<DepthViews> batch_;
  gpu::Texture peel_;      // RGBA32F array: (depth, normal) per layer
  gpu::Texture previous_;  // RGBA32F: the last peeled layer, read by the next peel pass
  gpu::Texture peelDepth_; // DEPTH32F for the peel passes
  gpu::Texture lam_;       // RGBA32F array: (depth, sum wV, sum w, packed normal), accumulating
  gpu::Texture display_;   // RG32UI array: the packed entries display reads (lam_finalize.comp)
  gpu::Framebuffer fbo_;
  gpu::Program peelProgram_;
  gpu::Program voteProgram_;
  gpu::Program finalizeProgram_;
  bool peeled_ = false;
  LamStats stats_;
};

}  // namespace penumbra::render
