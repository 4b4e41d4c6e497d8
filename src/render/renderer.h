// The renderer: runs the passes a scene and method call for (G-buffer, light views, LAM,
// accumulation, shading) into offscreen targets, and reads the images back.
#pragma once
#include <climits>
#include <memory>
#include <string>
#include <vector>

#include "core/image.h"
#include "gpu/program.h"
#include "gpu/resources.h"
#include "render/depth_views.h"
#include "render/gpu_scene.h"
#include "render/lam.h"
#include "scene/scene.h"
#include "shadow/plan.h"
#include "shadow/settings.h"
#include "shadow/shadow_region.h"

namespace penumbra::render {

struct PrecomputeTimings {
  double viewsMs = 0.0;  // depth views from light samples (LAM) or hard shadow maps
  double mergeMs = 0.0;  // LAM peel + votes
  double totalMs() const { return viewsMs + mergeMs; }
};

class Renderer {
 public:
  // Uploads the scene; needs a current GL 4.5 context. The scene must outlive the renderer.
  explicit Renderer(const scene::Scene& scene);
  ~Renderer();

  // Changing the method or a precompute parameter invalidates the precompute; a camera
  // move never does.
  void setSettings(const shadow::ShadowSettings& settings);
  const shadow::ShadowSettings& settings() const { return settings_; }
  // Replaces light i (moved, resized, recoloured): invalidates that light's precompute.
  void setLight(int i, const scene::Light& light);

  // Brings the precompute up to date: hard shadow maps and, for lam, the LAM; `maxLamViews`
  // bounds the LAM views voted in this call (progressive rebuild). True when complete.
  bool precompute(int maxLamViews = INT_MAX);
  bool precomputeComplete() const;
  // The plan in force: valid after precompute().
  const shadow::RenderPlan& plan() const { return plan_; }
  // Accumulated precompute time since the last invalidation.
  const PrecomputeTimings& precomputeTimings() const { return precomputeTimings_; }

  // Renders one frame (G-buffer, the per-frame shadow passes, shading) at width x height.
  // Runs precompute() in full first if it was invalidated and not restarted since; a LAM
  // still being built progressively is used as it is (normalized by the views so far).
  void renderFrame(const scene::Camera& camera, int width, int height);

  // For CPU methods (raytrace, cbrt): light 0's shadow factor per pixel (row 0 at the top),
  // used by the next renderFrame's shading.
  void setShadowImage(const Image& factor);
  // G-buffer read-back (row 0 at the top): world position (X, Y, Z, A coverage) and the
  // shading (NX, NY, NZ) and geometric (GX, GY, GZ) unit normals, facing the camera.
  Image readPositions() const;
  Image readNormals() const;
  // Colour (R, G, B, A linear) and light 0's shadow factor (Y, A coverage), row 0 at the top.
  Image readColor() const;
  Image readShadow() const;
  GLuint colorTexture() const { return color_.id(); }
  // The last frame's other targets (GL names), for the previewer's debug views: light 0's
  // shadow factor (RG32F: factor, coverage), world positions (RGBA32F: XYZ, coverage) and the
  // octahedral normals (RGBA16F: shading, geometric); and their size in pixels.
  GLuint shadowTexture() const { return shadow_.id(); }
  GLuint positionTexture() const { return position_.id(); }
  GLuint normalTexture() const { return normal_.id(); }
  int frameWidth() const { return width_; }
  int frameHeight() const { return height_; }
  // False from an invalidation (setSettings, setLight) until precompute() starts anew.
  bool precomputeValid() const { return precomputeValid_; }

  // Names of the passes run since the last clearPassLog(), in order, each once.
  const std::vector<std::string>& passLog() const { return passLog_; }
  void clearPassLog() { passLog_.clear(); }
  const Lam* lam() const { return lam_.get(); }
  const scene::Scene& scene() const { return scene_; }
  const GpuScene& gpuScene() const { return *gpuScene_; }
  size_t triangleCount() const { return gpuScene_->triangleCount(); }
  // Epsilon in metres in use (settings().bias, or the derived default once precomputed).
  float epsilonMetres() const { return epsilon_; }

 private:
  void logPass(const std::string& name);
  void invalidate();
  void ensureTargets(int width, int height);
  void buildHardMaps();
  void runAccumulation();
  const gpu::Program& shadeProgram();
  void uploadLights();

  const scene::Scene& scene_;
  std::vector<scene::Light> lights_;
  shadow::ShadowSettings settings_;
  std::unique_ptr<GpuScene> gpuScene_;
  Bounds3 region_;  // what light 0's views cover: shadow::shadowRegion (valid after precompute)
  std::vector<shadow::LightRegion> regions_;  // every light's (regions_[0].bounds == region_)

  // Precompute state.
  bool precomputeValid_ = false;
  shadow::RenderPlan plan_;
  PrecomputeTimings precomputeTimings_;
  float epsilon_ = 0.0f;
  float epsilonRel_ = 0.0f;
  std::unique_ptr<Lam> lam_;
  std::unique_ptr<DepthViews> hardMaps_;
  std::vector<shadow::LightView> hardViews_;
  std::vector<int> hardSlot_;   // per light: its first hard map, -1 for none
  std::vector<int> hardFaces_;  // per light: its hard maps, one per face
  gpu::Buffer hardViewsSsbo_;

  // Accumulation (per frame): per face of light 0, its N sample views.
  struct AccumFace {
    std::vector<shadow::LightView> views;
    gpu::Buffer ssbo;
    std::unique_ptr<SampleViewsUniforms> uniforms;  // null for a side face (lam.h)
  };
  std::vector<AccumFace> accumFaces_;
  gpu::Buffer accumFaceViewsSsbo_;  // the faces' centre views: which face a pixel belongs to
  std::unique_ptr<DepthViews> accumBatch_;
  gpu::Program accumProgram_;

  // Frame targets.
  int width_ = 0, height_ = 0;
  gpu::Framebuffer gbufferFbo_, shadeFbo_;
  gpu::Texture position_, normal_, albedo_, depth_, color_, shadow_, shadowInput_;
  gpu::Program gbufferProgram_, gbufferTexturedProgram_;
  gpu::Program shadeProgram_;
  int shadeProgramMethod_ = -1;
  gpu::Buffer lightsSsbo_, outlinesSsbo_;
  gpu::VertexArray emptyVao_;
  glm::vec3 eye_{0.0f};
  std::vector<std::string> passLog_;
};

}  // namespace penumbra::render
