// StillJob: raytrace::traceCbrt / traceReference on a std::thread with a cancelling progress.
#include "ui/still_job.h"

#include "core/error.h"
#include "core/timer.h"
#include "raytrace/primary_hits.h"
#include "raytrace/trace_light.h"
#include "render/cpu_pass.h"

namespace penumbra::ui {

raytrace::Receivers readReceivers(const render::Renderer& renderer) {
  return raytrace::receiversFromImages(renderer.readPositions(), renderer.readNormals());
}

StillJob::StillJob(const scene::Scene& scene) : scene_(scene) {}

StillJob::~StillJob() {
  cancel();
  wait();
}

void StillJob::cancel() { cancel_ = true; }

void StillJob::wait() {
  if (thread_.joinable()) thread_.join();
}

void StillJob::start(StillRequest request) {
  cancel();
  wait();
  cancel_ = false;
  progress_ = 0.0f;
  running_ = true;
  {
    std::lock_guard<std::mutex> lock(mutex_);
    outcome_ = Outcome::kNone;
  }
  thread_ = std::thread([this, r = std::move(request)]() mutable { work(std::move(r)); });
}

StillJob::Outcome StillJob::poll(StillResult& out, std::string& message) {
  if (running_) return Outcome::kNone;
  std::lock_guard<std::mutex> lock(mutex_);
  Outcome o = outcome_;
  outcome_ = Outcome::kNone;
  if (o == Outcome::kDone) out = std::move(result_);
  message = message_;
  return o;
}

void StillJob::work(StillRequest req) {
  StillResult res;
  Outcome outcome = Outcome::kDone;
  std::string message;
  try {
    Stopwatch setup;
    if (!embree_) embree_ = std::make_unique<raytrace::EmbreeScene>(scene_);
    raytrace::prepareForTracing(*embree_, req.method, req.settings);
    const double bvhMs = setup.elapsedMs();
    raytrace::refineReceivers(*embree_, req.camera, req.receivers);
    const size_t n = scene_.lights.size();
    std::vector<scene::Light> lights = scene_.lights;
    lights[0] = req.light;
    std::vector<render::CpuTrace> traced = req.traced;
    if (traced.size() != n) {
      traced.assign(n, render::CpuTrace::kNo);
      for (size_t l = 0; l < n; ++l)
        if (lights[l].shadows) traced[l] = lights[l].isArea() ? render::CpuTrace::kCells : render::CpuTrace::kCentre;
    }
    shadow::ShadowSettings ss = req.settings;
    ss.method = req.method;
    std::vector<render::CpuPassResult::Light> t =
        render::traceCpuLights(*embree_, scene_, lights, traced, req.receivers, ss, [this, n](int l) {
          return raytrace::ProgressCallback([this, l, n](float f) {
            progress_ = (static_cast<float>(l) + f) / static_cast<float>(n);
            return !cancel_.load();
          });
        });
    res.lightFactors.resize(n);
    res.precomputeMs = bvhMs;
    for (size_t l = 0; l < n; ++l) {
      if (!t[l].traced()) continue;
      res.lightFactors[l] = std::move(t[l].result.visibleAbove);
      res.precomputeMs += t[l].result.stats.depthImagesMs;
      res.traceMs += t[l].result.stats.tracingMs;
    }
    if (t[0].traced()) {
      res.attenuation = std::move(t[0].result.attenuation);
      res.rays = std::move(t[0].result.raysPerPixel);
      res.raysPerPixel = t[0].result.stats.raysPerPixelMean;
    }
    req.receivers = {};
    res.request = std::move(req);
  } catch (const raytrace::Cancelled&) {
    outcome = Outcome::kCancelled;
    message = "still cancelled";
  } catch (const std::exception& e) {
    outcome = Outcome::kFailed;
    message = std::string("still failed: ") + e.what();
  }
  {
    std::lock_guard<std::mutex> lock(mutex_);
    outcome_ = outcome;
    result_ = std::move(res);
    message_ = std::move(message);
  }
  progress_ = 1.0f;
  running_ = false;
}

}  // namespace penumbra::ui
