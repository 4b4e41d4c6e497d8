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

// Every light gets the pass its plan (shadow/plan.h) names: area lights the method's soft
// pass each (a LAM, an accumulation or a CPU-traced factor per light), point lights and
// sub-pixel penumbrae shadow maps, lights with nothing to shadow or out of view none. Shading
// draws one pass for the lights without a soft input plus the first soft light, then one
// additive pass per further soft light (shaders/shade.frag).
class Renderer {
 public:
  // Uploads the scene; needs a current GL 4.5 context. The scene must outlive the renderer.
  explicit Renderer(const scene::Scene& scene);
  ~Renderer();

  // Changing the method or a precompute parameter invalidates the precompute; a camera
  // move never does.
  void setSettings(const shadow::ShadowSettings& settings);
  const shadow::ShadowSettings& settings() const { return settings_; }
  // Replaces light i (moved, resized, recoloured). Invalidates light i's precompute only:
  // its region and passes are rebuilt at once (a LAM with one view, precompute() votes the
  // rest, nearest-to-done first); every other light's LAM, accumulation and hard map is kept.
  void setLight(int i, const scene::Light& light);
  // The view the plan's view-dependent choices follow (a light out of view gets no pass, a
  // sub-pixel penumbra a shadow map). renderFrame sets it; set it before precompute() so that
  // no light out of view is precomputed. A change re-plans; a light's precompute, once built,
  // is kept while the plan asks for the same one (so a light that comes back into view does
  // not rebuild).
  void setView(const scene::Camera& camera, int width, int height);
  // The plan's view of `camera` at width x height (the frame's projection, shadow::PlanView).
  shadow::PlanView planViewOf(const scene::Camera& camera, int width, int height) const;
  // The plan these lights (and their regions, valid after precompute()) would get with other
  // settings, seen from `view` (may be null): what a still traced with `s` runs.
  shadow::RenderPlan planWith(const shadow::ShadowSettings& s, const shadow::PlanView* view) const;

  // Brings the precompute up to date: hard shadow maps and the LAMs; `maxLamViews` bounds the
  // LAM views voted in this call (progressive rebuild), spent on the LAM nearest to done
  // first. True when complete.
  bool precompute(int maxLamViews = INT_MAX);
  bool precomputeComplete() const;
  // The plan in force: valid after precompute().
  const shadow::RenderPlan& plan() const { return plan_; }
  // Accumulated precompute time since the last invalidation.
  const PrecomputeTimings& precomputeTimings() const { return precomputeTimings_; }

  // Renders one frame (G-buffer, the per-frame shadow passes, shading) at width x height.
  // Runs precompute() in full first if it was invalidated and not restarted since; a LAM
  // still being built progressively is used as it is (normalized by the views so far), and so
  // is one the camera's move has just added (one view voted: precompute() builds the rest).
  void renderFrame(const scene::Camera& camera, int width, int height);

  // How coarse the G-buffer's geometry may be: 0 (the default, every still and headless
  // frame) draws every mesh in full; p > 0 lets each mesh be drawn at its coarsest level of
  // detail (scene/lod.h) whose error, seen from the camera at the frame's height in pixels,
  // is at most p pixels (the previewer passes 0.5 while moving). Light views, the LAM and the
  // ray tracers always use the full meshes. The levels are built on the first frame that may
  // use them.
  void setGeometryDetail(float pixels) { detailPixels_ = pixels; }
  float geometryDetail() const { return detailPixels_; }
  // Triangles the last frame's G-buffer pass drew (at most triangleCount()).
  size_t trianglesDrawn() const { return trianglesDrawn_; }

  // The per-pixel path's floor: the G-buffer's targets, clears and draw calls and one shade
  // pass into the shade targets, as a shadowless frame at width x height, with a fragment
  // shader that writes constants (shaders/floor.frag). What a frame costs above it is the
  // per-pixel work (the bench's "shadowless frame / floor"). Leaves the targets' contents
  // meaningless; the next renderFrame rewrites them.
  void renderFloorFrame(const scene::Camera& camera, int width, int height);

  // For CPU passes (raytrace, cbrt): light `light`'s shadow factor per pixel (row 0 at the
  // top), used by the next renderFrame's shading: the visible fraction of the light's cells
  // above the receiver's horizon (raytrace::VisibilityResult::visibleAbove). The frame's size
  // must be set (renderFrame).
  void setShadowImage(int light, const Image& factor);
  // Which light's shadow factor readShadow() and shadowTexture() carry (default 0).
  void setShadowOutputLight(int light);
  int shadowOutputLight() const { return shadowLight_; }
  // G-buffer read-back (row 0 at the top): world position (X, Y, Z, A coverage) and the
  // shading (NX, NY, NZ) and geometric (GX, GY, GZ) unit normals, facing the camera.
  Image readPositions() const;
  Image readNormals() const;
  // Colour (R, G, B, A linear) and the output light's shadow factor (Y, A coverage), row 0
  // at the top.
  Image readColor() const;
  Image readShadow() const;
  GLuint colorTexture() const { return color_.id(); }
  // The last frame's other targets (GL names), for the previewer's debug views: the output
  // light's shadow factor (RG32F: factor, coverage), world positions (RGBA32F: XYZ, coverage)
  // and the octahedral normals (RGBA16F: shading, geometric); and their size in pixels.
  GLuint shadowTexture() const { return shadow_.id(); }
  GLuint positionTexture() const { return position_.id(); }
  GLuint normalTexture() const { return normal_.id(); }
  int frameWidth() const { return width_; }
  int frameHeight() const { return height_; }
  // False from an invalidation of every light (setSettings) until precompute() starts anew.
  bool precomputeValid() const { return precomputeValid_; }
  // Times a precompute started anew: every light's (the first precompute(), and each after an
  // invalidation) or one light's (setLight).
  int precomputeStarts() const { return precomputeStarts_; }

  // Names of the passes run since the last clearPassLog(), in order, each once.
  const std::vector<std::string>& passLog() const { return passLog_; }
  void clearPassLog() { passLog_.clear(); }
  // Light `light`'s LAM while the plan gives it one, else null; -1: the first light's that has one.
  const Lam* lam(int light = -1) const;
  // Views voted so far over every LAM the plan has (the progressive rebuild's progress).
  int lamViewsDone() const;
  // Pixels of the last frame whose LAM lookup matched no layer and was answered by the
  // resident sample views (shaders/lam_lookup.glsl), over every LAM light. Reads a GPU
  // counter back (a sync point): for --stats, not per frame in the previewer.
  uint32_t lamFallbackPixels() const;
  const scene::Scene& scene() const { return scene_; }
  const std::vector<scene::Light>& lights() const { return lights_; }
  const GpuScene& gpuScene() const { return *gpuScene_; }
  size_t triangleCount() const { return gpuScene_->triangleCount(); }
  // Epsilon in metres in use for light `light` (settings().bias, or the derived default once
  // precomputed).
  float epsilonMetres(int light = 0) const;

 private:
  void logPass(const std::string& name);
  void invalidate();
  // Plans every light from settings_, view_ and regions_; builds what changed (everything when
  // `rebuild`, else nothing when no light's passes changed).
  void replan(bool rebuild = false);
  void ensureTargets(int width, int height);
  void buildHardMaps();
  void runAccumulation(int light);
  // The LAM light's factor per pixel (Lam::display) into its shadowInput.
  void runLamDisplay(int light);
  const gpu::Program& shadeProgram(const std::string& defines);
  void uploadLights();
  // Per light, the shade pass that adds it (shadePasses_' index).
  std::vector<int> shadePassOfLights() const;
  void bindGbufferTargets(int width, int height);

  // Accumulation (per frame): per face of a light, its N sample views.
  struct AccumFace {
    std::vector<shadow::LightView> views;
    gpu::Buffer ssbo;
    std::unique_ptr<SampleViewsUniforms> uniforms;  // null for a side face (lam.h)
  };
  // One light's passes and what they were built for: kept across re-plans that ask for the
  // same (a camera move), rebuilt when the plan asks for a different one.
  struct LightPasses {
    float epsilon = 0.0f, epsilonRel = 0.0f;
    FaceOwners accumOwners;  // the accumulation's faces, as accum_vote.comp reads them
    bool accumPointFaces = false;  // votes from each light point's faces (shadow::votesFromPointFaces)
    std::unique_ptr<Lam> lam;
    int lamSamples = 0, lamResolution = 0;
    bool lamPointFaces = false;
    std::vector<AccumFace> accumFaces;
    gpu::Buffer accumFaceViews;  // the faces' centre views: which face a pixel belongs to
    std::unique_ptr<DepthViews> accumBatch;
    int accumSamples = 0, accumResolution = 0;
    gpu::Texture shadowInput;  // RG32F at the frame's size: accumulated or CPU-traced factor
  };
  // One shade pass: its defines and the soft light whose input it binds (-1: none).
  struct ShadePass {
    std::string defines;
    int softLight = -1;
  };

  const scene::Scene& scene_;
  std::vector<scene::Light> lights_;
  shadow::ShadowSettings settings_;
  std::unique_ptr<GpuScene> gpuScene_;
  float detailPixels_ = 0.0f;  // setGeometryDetail
  size_t trianglesDrawn_ = 0;
  std::vector<shadow::LightRegion> regions_;  // per light: what its views cover
  std::vector<int> lightVersion_;             // per light: setLight calls (the hard maps' key)
  int precomputeStarts_ = 0;

  // Precompute state.
  bool precomputeValid_ = false;
  bool haveView_ = false;
  shadow::PlanView view_;
  shadow::RenderPlan plan_;
  PrecomputeTimings precomputeTimings_;
  std::vector<LightPasses> passes_;  // per light
  std::vector<ShadePass> shadePasses_;
  std::unique_ptr<DepthViews> hardMaps_;
  std::vector<shadow::LightView> hardViews_;
  std::vector<int> hardSlot_;   // per light: its first hard map, -1 for none
  std::vector<int> hardFaces_;  // per light: its hard maps, one per face
  std::string hardKey_;         // which lights, faces and light versions hardMaps_ holds
  gpu::Buffer hardViewsBuffer_;  // hardViews_ as LightViewGpu: a uniform block, or past MAX_HARD_VIEWS a storage buffer
  bool hardViewsInSsbo_ = false;
  gpu::Program accumProgram_;
  gpu::Program accumPointProgram_;  // the same with POINT_FACES (shadow::votesFromPointFaces)

  // Frame targets.
  int width_ = 0, height_ = 0;
  int shadowLight_ = 0;
  gpu::Framebuffer gbufferFbo_, shadeFbo_;
  gpu::Texture position_, normal_, albedo_, depth_, color_, shadow_;
  gpu::Program gbufferProgram_, gbufferTexturedProgram_;
  gpu::Program floorGbufferProgram_, floorShadeProgram_;  // renderFloorFrame
  std::vector<std::pair<std::string, gpu::Program>> shadePrograms_;  // by defines
  gpu::Buffer lightsUbo_, outlinesUbo_;  // the shade pass's uniform blocks (shaders/bindings.h)
  // The LAM display's fallback list at the frame's size (lam_shadow.comp's LamFallbackList):
  // groups[3], count, counted (the frame's in-face fallback pixels, all LAM lights), pixels.
  gpu::Buffer lamFallbackList_;
  static constexpr GLintptr kLamCountedOffset = 16, kLamPixelsOffset = 20;
  gpu::VertexArray emptyVao_;
  std::vector<std::string> passLog_;
};

}  // namespace penumbra::render
