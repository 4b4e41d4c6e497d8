// The bench engine: references, interleaved repetitions, errors, ratios and files.
#include "bench/bench_runner.h"

#include <algorithm>
#include <filesystem>
#include <utility>

#include "bench/bench_metrics.h"
#include "core/error.h"
#include "core/image_io.h"
#include "core/percentile.h"
#include "core/timer.h"
#include "gpu/debug.h"
#include "gpu/timing.h"
#include "raytrace/embree_scene.h"
#include "raytrace/trace_light.h"
#include "render/cpu_pass.h"
#include "render/depth_views.h"
#include "shadow/light_view.h"

namespace penumbra::bench {

namespace {

namespace fs = std::filesystem;
using shadow::Method;
using shadow::ShadowSettings;

constexpr int kReferenceSteps = 3;  // its ATT, a second ATT (its own error), its irradiance ratio
constexpr int kRatioSteps = 6;      // none, lam 64/256, accum 64/256, one depth view (per repetition)

// One depth view of the scene from the light's centre at `size` texels: warm-up, median of 9. ms.
double timeOneDepthView(const render::Renderer& r, int size) {
  const scene::Light& light = r.scene().lights.at(0);
  std::vector<shadow::LightView> views = {shadow::fitLightView(light, light.position, r.gpuScene().bounds(), size)};
  render::DepthViews dv(size, 1);
  dv.render(r.gpuScene(), views, 0, 1);
  std::vector<double> ms;
  for (int k = 0; k < 9; ++k) ms.push_back(gpu::timeGpuMs([&] { dv.render(r.gpuScene(), views, 0, 1); }));
  return median(ms);
}

// The pipeline's floor (Renderer::renderFloorFrame) at the shadowless frame's size: the median
// of `frames` frames after a warm-up.
double timeFloorFrames(render::Renderer& r, const scene::Camera& camera, int width, int height, int frames) {
  r.renderFloorFrame(camera, width, height);  // warm-up: shader compile
  std::vector<double> ms;
  for (int k = 0; k < frames; ++k) ms.push_back(gpu::timeGpuMs([&] { r.renderFloorFrame(camera, width, height); }));
  return median(ms);
}

int ratioRepetitions(const BenchConfig& c) { return std::clamp(c.ratioRepetitions, 1, c.repetitions); }

}  // namespace

RepetitionTimes timeGpuRepetition(render::Renderer& r, const ShadowSettings& s, const scene::Camera& camera, int width,
                                  int height, int frames) {
  // A repetition measures the precompute from scratch: switch the method away and back, which
  // invalidates it (Renderer::setSettings), even when `s` is the settings already in force.
  ShadowSettings other = s;
  other.method = s.method == Method::kNone ? Method::kHard : Method::kNone;
  r.setSettings(other);
  r.setSettings(s);
  RepetitionTimes t;
  t.precomputeMs = gpu::timeGpuMs([&] { r.precompute(); });
  t.parts = r.precomputeTimings();
  r.renderFrame(camera, width, height);  // warm-up: shader compile, allocation
  std::vector<double> ms;
  for (int k = 0; k < frames; ++k) ms.push_back(gpu::timeGpuMs([&] { r.renderFrame(camera, width, height); }));
  t.frameMs = median(ms);
  return t;
}

CpuTrace traceCpu(const scene::Scene& scene, render::Renderer& r, const ShadowSettings& s, const scene::Camera& camera,
                  int width, int height, bool irradianceRatio, const std::function<bool()>& keepGoing) {
  PENUMBRA_CHECK(shadow::isCpuMethod(s.method), "traceCpu: not a CPU method");
  r.setSettings(s);
  Stopwatch bvh;
  raytrace::EmbreeScene embree(scene);
  raytrace::prepareForTracing(embree, s.method, s);
  const double bvhMs = bvh.elapsedMs();
  render::CpuPassResult traced;
  try {
    traced = render::runCpuPasses(r, embree, camera, width, height, [&](int) {
      return raytrace::ProgressCallback([&](float) { return !keepGoing || keepGoing(); });
    });
  } catch (const raytrace::Cancelled&) {
    throw Interrupted("interrupted");
  }
  const render::CpuShadow gathered = render::gatherCpuShadow(r, traced, irradianceRatio);
  CpuTrace out;
  out.times.precomputeMs = bvhMs + gathered.total.depthImagesMs;
  out.times.frameMs = gathered.total.tracingMs;
  out.factor = gathered.factors.at(0);  // light 0's (unshadowed where covered if not traced)
  return out;
}

void setTimes(BenchRow& row, const std::vector<RepetitionTimes>& reps) {
  std::vector<double> pre, frame, total;
  for (const RepetitionTimes& t : reps) {
    pre.push_back(t.precomputeMs);
    frame.push_back(t.frameMs);
    total.push_back(t.precomputeMs + t.frameMs);
  }
  const Quartiles p = quartiles(pre), f = quartiles(frame);
  row.repetitions = static_cast<int>(reps.size());
  row.precomputeMs = p.median;
  row.precomputeMsQ1 = p.q1;
  row.precomputeMsQ3 = p.q3;
  row.frameMs = f.median;
  row.frameMsQ1 = f.q1;
  row.frameMsQ3 = f.q3;
  row.precomputeMsMin = p.min;
  row.precomputeMsMax = p.max;
  row.frameMsMin = f.min;
  row.frameMsMax = f.max;
  row.totalMs = median(total);
}

int sceneSteps(size_t runs, const BenchConfig& config) {
  return kReferenceSteps + config.repetitions * static_cast<int>(runs) +
         (config.ratios ? ratioRepetitions(config) * kRatioSteps : 0);
}

StepCounter::StepCounter(BenchProgress progress, int total) : progress_(std::move(progress)), total_(total) {
  if (progress_) progress_(0.0f);  // draws the bar; a stop is seen at the first step
}

void StepCounter::done() {
  ++done_;
  if (!keepGoing()) throw Interrupted("interrupted");
}

bool StepCounter::keepGoing() const {
  if (!progress_) return true;
  return progress_(total_ > 0 ? std::min(1.0f, static_cast<float>(done_) / static_cast<float>(total_)) : 1.0f);
}

SceneBench benchScene(const scene::Scene& scene, const std::string& name, const std::vector<BenchRun>& runs,
                      const BenchConfig& config, const std::string& diffFolder, StepCounter* steps,
                      std::vector<std::string>* written) {
  PENUMBRA_CHECK(config.repetitions >= 1 && config.frames >= 1, "bench: repetitions and frames must be >= 1");
  if (scene.lights.empty()) throw InputError(name + ": the bench needs a scene with a light");
  auto step = [&] {
    if (steps) steps->done();
  };
  std::function<bool()> keepGoing = [&] { return !steps || steps->keepGoing(); };
  const scene::Camera& cam = scene.camera;
  const int w = config.width, h = config.height;
  render::Renderer renderer(scene);
  const std::string device = gpu::contextDescription(), clock = gpu::gpuClockName();

  // The reference, once, and a second with independent jitter: its own error.
  SceneBench out;
  const ShadowSettings ref = referenceSettings(config.referenceCells);
  CpuTrace refRun = traceCpu(scene, renderer, ref, cam, w, h, false, keepGoing);
  const Image refAtt = std::move(refRun.factor);
  out.referenceMs = refRun.times.frameMs;
  if (const shadow::LightPlan& lp = renderer.plan().lights.at(0); lp.centreRay)
    out.referenceNote = "one ray per pixel to the light's centre, not its cells (" + lp.why + ")";
  step();
  ShadowSettings ref2 = ref;
  ref2.seed = ref.seed + 1;
  const Image refAtt2 = traceCpu(scene, renderer, ref2, cam, w, h, false, keepGoing).factor;
  out.referenceError = referenceErrorEstimate(computeErrors(refAtt2, refAtt, refAtt).mae);
  step();
  const Image refIrr = traceCpu(scene, renderer, ref, cam, w, h, true, keepGoing).factor;
  step();

  // The rows' fixed columns; times come from the repetitions.
  for (const BenchRun& run : runs) {
    BenchRow row;
    row.scene = name;
    row.method = shadow::methodName(run.settings.method);
    row.params = run.params;
    row.series = seriesOf(run);
    row.estimates = estimatesOf(run.settings);
    row.width = w;
    row.height = h;
    row.device = device;
    row.clock = clock;
    row.refMae = out.referenceError;
    out.rows.push_back(row);
  }
  std::vector<std::vector<RepetitionTimes>> times(runs.size());
  // The ratios' measurements, per repetition.
  struct RatioRep {
    RepetitionTimes none, lam64, lam256, accum64, accum256;
    double floorFrameMs = 0.0, depthViewMs = 0.0;
  };
  std::vector<RatioRep> ratioReps;
  const int lamSize = 512;  // the paper's
  const int rw = config.ratioWidth, rh = config.ratioHeight;

  for (int rep = 0; rep < config.repetitions; ++rep) {
    for (size_t i = 0; i < runs.size(); ++i) {
      const BenchRun& run = runs[i];
      BenchRow& row = out.rows[i];
      Image factor;
      if (shadow::isCpuMethod(run.settings.method)) {
        CpuTrace cpu = traceCpu(scene, renderer, run.settings, cam, w, h, false, keepGoing);
        times[i].push_back(cpu.times);
        factor = std::move(cpu.factor);
        row.samples = renderer.plan().lights.at(0).centreRay ? 1 : run.settings.lightCells * run.settings.lightCells;
        row.frames = 1;
      } else {
        times[i].push_back(timeGpuRepetition(renderer, run.settings, cam, w, h, config.frames));
        if (rep == 0) {
          factor = renderer.readShadow();
          const bool sampled = run.settings.method == Method::kLam || run.settings.method == Method::kAccum;
          row.samples = sampled ? renderer.plan().lights.at(0).samples : 1;
          if (const render::Lam* lam = renderer.lam()) row.layersMean = lam->stats().layersMean;
        }
        row.frames = config.frames;
      }
      out.order.push_back(i);
      if (rep == 0) {  // every method is deterministic: the errors of one repetition are all of them
        if (!factor.allFinite()) throw InternalError(row.method + " " + row.params + ": a non-finite shadow factor");
        row.err = computeErrors(factor, refAtt, refIrr);
        row.resolved = isResolved(row, out.referenceError);
        if (!diffFolder.empty()) {
          const std::string file = name + "__" + row.method + "_" + slug(row.params) + ".png";
          row.diff = "diff/" + file;
          const std::string path = (fs::path(diffFolder) / file).string();
          writePng(path, differenceImage(factor, refAtt, 4.0f), PngEncoding::kLinearGrey);
          if (written) written->push_back(path);
        }
      }
      step();
    }
    if (!config.ratios || rep >= ratioRepetitions(config)) continue;
    RatioRep rr;
    rr.none = timeGpuRepetition(renderer, benchSettings(Method::kNone), cam, rw, rh, config.frames);
    rr.floorFrameMs = timeFloorFrames(renderer, cam, rw, rh, config.frames);  // beside it, in its step
    step();
    rr.lam64 = timeGpuRepetition(renderer, benchSettings(Method::kLam, 64, lamSize), cam, rw, rh, config.frames);
    step();
    rr.lam256 = timeGpuRepetition(renderer, benchSettings(Method::kLam, 256, lamSize), cam, rw, rh, config.frames);
    step();
    rr.accum64 = timeGpuRepetition(renderer, benchSettings(Method::kAccum, 64, lamSize), cam, rw, rh, config.frames);
    step();
    rr.accum256 = timeGpuRepetition(renderer, benchSettings(Method::kAccum, 256, lamSize), cam, rw, rh, config.frames);
    step();
    rr.depthViewMs = timeOneDepthView(renderer, lamSize);
    step();
    ratioReps.push_back(rr);
  }
  for (size_t i = 0; i < runs.size(); ++i) setTimes(out.rows[i], times[i]);

  if (config.ratios) {
    SpeedRatios& s = out.ratios;
    s.scene = name;
    s.width = rw;
    s.height = rh;
    s.lamSize = lamSize;
    s.frames = config.frames;
    s.repetitions = static_cast<int>(ratioReps.size());
    auto med = [&](auto get) {
      std::vector<double> v;
      for (const RatioRep& r : ratioReps) v.push_back(get(r));
      return median(v);
    };
    s.noneFrameMs = med([](const RatioRep& r) { return r.none.frameMs; });
    s.floorFrameMs = med([](const RatioRep& r) { return r.floorFrameMs; });
    s.lamFrameMs64 = med([](const RatioRep& r) { return r.lam64.frameMs; });
    s.lamPrecomputeMs64 = med([](const RatioRep& r) { return r.lam64.precomputeMs; });
    s.lamViewsMs64 = med([](const RatioRep& r) { return r.lam64.parts.viewsMs; });
    s.lamMergeMs64 = med([](const RatioRep& r) { return r.lam64.parts.mergeMs; });
    s.lamFrameMs256 = med([](const RatioRep& r) { return r.lam256.frameMs; });
    s.lamPrecomputeMs256 = med([](const RatioRep& r) { return r.lam256.precomputeMs; });
    s.lamViewsMs256 = med([](const RatioRep& r) { return r.lam256.parts.viewsMs; });
    s.lamMergeMs256 = med([](const RatioRep& r) { return r.lam256.parts.mergeMs; });
    s.accumFrameMs64 = med([](const RatioRep& r) { return r.accum64.frameMs; });
    s.accumFrameMs256 = med([](const RatioRep& r) { return r.accum256.frameMs; });
    s.depthViewMs = med([](const RatioRep& r) { return r.depthViewMs; });
  }
  return out;
}

BenchResult runBench(const std::vector<scene::Scene>& scenes, const std::vector<std::string>& names,
                     const std::vector<BenchRun>& runs, const BenchConfig& config, const std::string& outFolder,
                     const BenchProgress& progress) {
  PENUMBRA_CHECK(scenes.size() == names.size(), "runBench: one name per scene");
  const fs::path out(outFolder);
  std::error_code ec;
  const bool madeOut = !fs::exists(out), madeDiff = !fs::exists(out / "diff");
  fs::create_directories(out / "diff", ec);
  if (ec) throw InputError(outFolder + ": cannot create the output folder: " + ec.message());

  BenchResult result;
  BenchInfo& info = result.info;
  info.device = gpu::contextDescription();
  info.clock = gpu::gpuClockName();
  info.width = config.width;
  info.height = config.height;
  info.frames = config.frames;
  info.repetitions = config.repetitions;
  info.reference = "raytrace K=" + std::to_string(config.referenceCells) + " (" +
                   std::to_string(config.referenceCells * config.referenceCells) + " Embree shadow rays per pixel)";
  auto writeAll = [&] {
    writeTextFile((out / "results.csv").string(), formatCsv(result.rows));
    writeTextFile((out / "results.md").string(), formatMarkdown(result.rows, result.ratios, info));
    writeTextFile((out / "ratios.md").string(), formatRatios(result.ratios, info));
  };
  StepCounter steps(progress, static_cast<int>(scenes.size()) * sceneSteps(runs.size(), config));
  std::vector<std::string> sceneFiles;  // this scene's difference images, removed if it is cut short
  for (size_t si = 0; si < scenes.size(); ++si) try {
    sceneFiles.clear();
    SceneBench sb = benchScene(scenes[si], names[si], runs, config, (out / "diff").string(), &steps, &sceneFiles);
    info.referenceMs.emplace_back(names[si], sb.referenceMs);
    info.referenceError.emplace_back(names[si], sb.referenceError);
    if (!sb.referenceNote.empty()) info.referenceNote.emplace_back(names[si], sb.referenceNote);
    result.rows.insert(result.rows.end(), sb.rows.begin(), sb.rows.end());
    if (config.ratios) result.ratios.push_back(sb.ratios);
    writeTextFile((out / ("plot_" + names[si] + ".svg")).string(), formatSvgPlot(names[si], sb.rows));
    writeAll();  // after every scene, so a long run keeps what it finished
  } catch (const Interrupted&) {
    // An interrupted bench keeps the scenes it finished (written after each) and nothing else.
    for (const std::string& f : sceneFiles) fs::remove(f, ec);
    if (si == 0) {
      if (madeDiff) fs::remove(out / "diff", ec);
      if (madeOut) fs::remove(out, ec);
      throw Interrupted("interrupted: no scene finished, nothing written");
    }
    throw Interrupted("interrupted: " + std::to_string(si) + " of " + std::to_string(scenes.size()) +
                      " scenes finished; their results are in " + outFolder);
  }
  return result;
}

}  // namespace penumbra::bench
