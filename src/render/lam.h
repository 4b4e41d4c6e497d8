// The layered attenuation map (paper section 1): built on the GPU by depth-peeling the
// light-centre view and counting each entry's votes against N light-sample depth views,
// batch by batch (so the previewer can rebuild progressively); looked up per pixel by
// shaders/lam_lookup.glsl. A light whose region needs several faces (a room: a hemicube,
// shadow/light_view.h) gets one LAM per face, each with its own centre view, N sample views
// and resident fallback views, in slices of the same textures.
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
  std::vector<shadow::LightFace> faces;  // the light's faces (shadow::lightFaces); empty: its single face
  // The region's parts (shadow::lightRegion): under several faces, each face's sample views
  // are fitted to all of them (shadow::fitSampleViews). Empty: the region.
  std::vector<Bounds3> regionParts;
  // Votes from each light point's own faces (shadow::votesFromPointFaces); the centre's otherwise.
  bool pointFaces = false;
  // Texels per side of each face (the plan's faceResolutions, each <= resolution; the textures
  // are resolution^2 and a face uses their lower-left corner); empty: resolution for every face.
  std::vector<int> faceResolutions;
};

struct LamStats {
  double viewsMs = 0.0;  // rendering the N depth views
  double mergeMs = 0.0;  // peeling the centre view and voting (the LAM's own work)
  int viewsDone = 0;
  int viewsTotal = 0;      // faces x N
  int faces = 1;
  int layersUsed = 0;      // layers holding any entry (the most of any face)
  double layersMean = 0.0; // per covered texel
  int layersMax = 0;
  size_t bytes = 0;        // GPU memory of the LAM itself (what display reads)
  size_t scratchBytes = 0; // depth-view batch and peel buffers used while building
  size_t fallbackBytes = 0; // the resident fallback views, read by display
};

class Lam {
 public:
  Lam(const scene::Light& light, const Bounds3& region, const LamConfig& config);

  // Continues the build, a batch at a time on the face with the fewest views so far: peels
  // the face's centre view before its first batch, then renders and votes its sample views,
  // up to `maxViews` views in this call. True once every face's N views have voted.
  bool build(const GpuScene& scene, int maxViews = INT_MAX);
  bool complete() const { return stats_.viewsDone == stats_.viewsTotal; }
  // Binds the LAM at texture unit 5 and sets lam_lookup.glsl's uniforms on `program`.
  void bindForDisplay(const gpu::Program& program) const;
  // The display pass, once per frame: the light's factor at every covered G-buffer pixel
  // (`position`, `normal`) into `factor` (RG32F at width x height, stored as (factor, 1)):
  // lam_shadow.comp from the layers, listing the pixels they cannot answer in `list`
  // (BIND_SSBO_LAM_FALLBACK's layout, room for width x height pixels; its dispatch arguments
  // and count are reset here, its `counted` word is the caller's), then lam_fallback.comp
  // from the resident views over those pixels alone.
  void display(GLuint position, GLuint normal, GLuint factor, GLuint list, int width, int height) const;

  const LamStats& stats() const { return stats_; }
  const LamConfig& config() const { return config_; }
  // Face 0's centre view (the single face of an open scene).
  const shadow::LightView& centreView() const { return faces_[0].centre; }
  int faceCount() const { return static_cast<int>(faces_.size()); }
  const shadow::LightView& centreView(int face) const { return faces_[face].centre; }
  const shadow::LightFace& face(int f) const { return faces_[f].face; }
  int faceResolution(int f) const { return faces_[f].resolution; }
  const std::vector<glm::vec3>& samplePoints() const { return samples_; }
  // Layer k of face `face` as an image of its resolution (row 0 at the top): channels depth
  // (metres, 0 empty) and ATT.
  Image readLayer(int k, int face = 0) const;

 private:
  // One face's views and build state. Slices face * maxLayers .. + maxLayers of the peel,
  // LAM and display textures are its layers.
  struct Face {
    shadow::LightFace face;
    int resolution = 0;  // texels per side (its views'), <= config.resolution
    shadow::LightView centre;
    std::vector<shadow::LightView> views;  // N sample views
    gpu::Buffer viewsSsbo;
    // The shared-frame form of the views (sample_views.glsl); null for a side face, whose
    // eyes are off its view plane (its views are tested through their own matrices).
    std::unique_ptr<SampleViewsUniforms> uniforms;
    // The stratified subset of sample views kept resident for points the LAM cannot answer
    // (shaders/lam_lookup.glsl): indices into views, ascending; slots fallbackFirst.. of the
    // resident maps.
    std::vector<int> fallback;
    int fallbackFirst = 0;
    int fallbackDone = 0;
    int viewsDone = 0;
    int layersUsed = 0;
    bool peeled = false;
  };
  void peel(const GpuScene& scene, Face& f, int index);
  // Votes views first.. first + count - 1 of face `viewFace` (in the batch) into the layers of
  // face `index`: each layer point takes the votes of the light points from which that face
  // holds it (shaders/lam_vote.comp). False where they can reach none (nothing dispatched).
  bool vote(int index, int viewFace, int first, int count);
  // Per pair (face index x faceCount + view face): the texels [x0, x1) x [y0, y1) of the face's
  // centre view that the view face's votes may reach (shadow::crossFacePoints); the whole face
  // for its own views, an empty rectangle where they reach nothing.
  std::vector<glm::ivec4> voteRects_;
  void computeLayerStats();
  void finalize(const Face& f, int index);

  LamConfig config_;
  scene::Light light_;
  std::vector<glm::vec3> samples_;
  std::vector<Face> faces_;
  // lamHorizon's plane test (shaders/lam_lookup.glsl): the light's right, up and emitting
  // direction, and how far the light reaches from its centre along each (metres,
  // Light::extentAlong), which bounds every resident eye (they are points of the light).
  glm::mat3 lightAxes_;
  glm::vec3 horizonExtent_;
  gpu::Texture fallbackMaps_;  // DEPTH32F array: every face's resident views
  gpu::Buffer fallbackUbo_;    // their LightViewGpu, same order (BIND_UBO_LAM_RESIDENT's block)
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
  gpu::Program displayProgram_;   // lam_shadow.comp, the face count compiled in
  gpu::Program fallbackProgram_;  // lam_fallback.comp, the same
  LamStats stats_;
};

}  // namespace penumbra::render
