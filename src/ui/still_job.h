// The previewer's still: every shadowed light's attenuation of the current view traced offline
// (cbrt or raytrace) on a worker thread, cancellable, while the window keeps drawing. Only the
// receivers are read on the GL thread; the worker touches no GL.
#pragma once
#include <atomic>
#include <memory>
#include <mutex>
#include <string>
#include <thread>

#include "core/image.h"
#include "raytrace/embree_scene.h"
#include "raytrace/receivers.h"
#include "render/cpu_pass.h"
#include "render/renderer.h"
#include "scene/scene.h"
#include "shadow/settings.h"

namespace penumbra::ui {

// The renderer's last G-buffer as receivers (row 0 at the top), with geometric normals as
// computeCpuShadow uses them. GL thread only.
raytrace::Receivers readReceivers(const render::Renderer& renderer);

struct StillRequest {
  shadow::Method method = shadow::Method::kCbrt;  // cbrt or raytrace
  shadow::ShadowSettings settings;  // light cells, depth images, tracer, coherence, seed
  scene::Light light;               // light 0 as edited
  std::vector<render::CpuTrace> traced;  // per light, as the still's plan traces it; empty:
                                         // every light with shadows (a point light by one ray)
  scene::Camera camera;             // the view the receivers were read at
  raytrace::Receivers receivers;
};

struct StillResult {
  StillRequest request;  // receivers emptied
  Image attenuation;     // light 0's: Y = ATT, A = coverage; row 0 at the top
  // Per light (0 as edited): the shade pass's factor (raytrace::VisibilityResult::visibleAbove),
  // empty for a light not traced ("shadows": false, no pass).
  std::vector<Image> lightFactors;
  Image rays;            // Y = shadow rays per pixel (light 0's)
  double precomputeMs = 0.0;  // BVH (first still only) and depth images
  double traceMs = 0.0;
  double raysPerPixel = 0.0;  // mean over shaded pixels
};

class StillJob {
 public:
  enum class Outcome { kNone, kDone, kCancelled, kFailed };

  // The scene must outlive the job and stay unchanged while a still runs.
  explicit StillJob(const scene::Scene& scene);
  ~StillJob();  // cancels a running still and waits for its worker
  StillJob(const StillJob&) = delete;
  StillJob& operator=(const StillJob&) = delete;

  // Starts tracing on a worker thread; a still already running is cancelled first.
  void start(StillRequest request);
  // Asks the worker to stop: the tracer's next progress call (<= ~100 ms) returns false.
  void cancel();
  bool running() const { return running_; }
  float progress() const { return progress_; }
  // Once per finished still: kDone fills `out`; kCancelled and kFailed fill `message`.
  Outcome poll(StillResult& out, std::string& message);
  // Blocks until the worker is idle (tests, shutdown).
  void wait();

 private:
  void work(StillRequest request);

  const scene::Scene& scene_;
  std::unique_ptr<raytrace::EmbreeScene> embree_;  // built by the first still's worker
  std::thread thread_;
  std::atomic<bool> cancel_{false}, running_{false};
  std::atomic<float> progress_{0.0f};
  std::mutex mutex_;  // guards the fields below
  Outcome outcome_ = Outcome::kNone;
  StillResult result_;
  std::string message_;
};

}  // namespace penumbra::ui
