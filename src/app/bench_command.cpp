// `penumbra bench`: every method over its accuracy knobs against a ray-traced reference, with
// timings, error metrics, speed ratios, tables, plots and difference images.
#include <unistd.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>

#include "bench/bench_metrics.h"
#include "bench/bench_report.h"
#include "app/commands.h"
#include "app/cpu_shadow.h"
#include "app/progress_bar.h"
#include "app/stats_json.h"
#include "core/error.h"
#include "core/image_io.h"
#include "gpu/debug.h"
#include "gpu/timing.h"
#include "platform/context.h"
#include "render/depth_views.h"
#include "render/renderer.h"
#include "scene/load.h"
#include "shadow/light_view.h"

namespace penumbra::app {

namespace {

namespace fs = std::filesystem;
using shadow::Method;
using namespace bench;
using shadow::ShadowSettings;

struct BenchOptions {
  std::vector<std::string> scenes;
  std::string out = "bench-out";
  int width = 640, height = 360;
  int frames = 5;
  bool quick = false;
  CLI::Option* widthOpt = nullptr;
  CLI::Option* heightOpt = nullptr;
};

BenchOptions& options() {
  static BenchOptions o;  // CLI11 writes here while parsing; runBench reads it
  return o;
}

// One method at one setting: what the table's method and params columns say.
struct BenchRun {
  ShadowSettings settings;
  std::string params;
};

ShadowSettings make(Method m, int samples = 64, int lamSize = 512, int cells = 16) {
  ShadowSettings s;
  s.method = m;
  s.lightSamples = samples;
  s.lamSize = lamSize;
  s.lightCells = cells;
  s.keepSamples = true;  // measure the N asked for, not the plan's reduced one
  return s;
}

// The runs, in order; the test (tests/app/bench_test.cpp) lists the quick ones by name.
std::vector<BenchRun> benchRuns(bool quick) {
  std::vector<BenchRun> runs;
  auto lam = [&](int n, int size) {
    runs.push_back({make(Method::kLam, n, size), "N=" + std::to_string(n) + " size=" + std::to_string(size)});
  };
  auto accum = [&](int n) { runs.push_back({make(Method::kAccum, n, 512), "N=" + std::to_string(n) + " size=512"}); };
  auto cells = [&](Method m, int k) { runs.push_back({make(m, 1, 512, k), "K=" + std::to_string(k)}); };
  runs.push_back({make(Method::kHard), "size=512"});
  runs.push_back({make(Method::kPcss), "size=512"});
  if (quick) {
    for (int size : {256, 512})
      for (int n : {16, 64}) lam(n, size);
    accum(16);
    cells(Method::kCbrt, 8);
    cells(Method::kRaytrace, 4);
    return runs;
  }
  for (int size : {256, 512, 1024})
    for (int n : {4, 16, 64, 256}) lam(n, size);
  ShadowSettings weighted = make(Method::kLam, 256, 512);
  weighted.weighting = shadow::LamWeighting::kIrradiance;
  runs.push_back({weighted, "N=256 size=512 weighting=irradiance"});
  for (int n : {4, 16, 64, 256}) accum(n);
  for (int k : {8, 16, 32}) cells(Method::kCbrt, k);
  for (int k : {4, 8, 16}) cells(Method::kRaytrace, k);
  return runs;
}

// "N=64 size=512" -> "N64_size512": the params part of a difference image's file name.
std::string slug(const std::string& s) {
  std::string o;
  for (char c : s)
    if (c == ' ') o += '_';
    else if (std::isalnum(static_cast<unsigned char>(c)) || c == '-' || c == '_') o += c;
  return o;
}

// Timings of one GPU run: precompute, then a warm-up frame, then the median of `frames`. ms.
struct GpuTimes {
  double precomputeMs = 0.0, frameMs = 0.0;
  render::PrecomputeTimings parts;  // the renderer's own split: depth views, LAM merge
};
GpuTimes timeGpuRun(render::Renderer& r, const ShadowSettings& s, const scene::Camera& cam, int w, int h, int frames) {
  r.setSettings(s);
  GpuTimes t;
  t.precomputeMs = gpu::timeGpuMs([&] { r.precompute(); });
  t.parts = r.precomputeTimings();
  r.renderFrame(cam, w, h);  // warm-up: shader compile, allocation
  std::vector<double> ms;
  for (int k = 0; k < frames; ++k) ms.push_back(gpu::timeGpuMs([&] { r.renderFrame(cam, w, h); }));
  t.frameMs = median(ms);
  return t;
}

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

// Counts finished steps for the one progress bar across all scenes and runs.
class Steps {
 public:
  Steps(ProgressBar& bar, int total) : bar_(bar), total_(total) { bar_.update(0.0f); }
  void done() {
    ++done_;
    if (!bar_.update(static_cast<float>(done_) / static_cast<float>(total_))) throw Interrupted("interrupted");
  }

 private:
  ProgressBar& bar_;
  int total_, done_ = 0;
};

constexpr int kReferenceSteps = 3;  // its ATT, a second ATT (its own error), its irradiance ratio
constexpr int kRatioSteps = 6;      // none, lam 64/256, accum 64/256, one depth view

SpeedRatios measureRatios(render::Renderer& r, const scene::Scene& scene, const std::string& name, bool quick,
                          int frames, Steps& steps) {
  SpeedRatios s;
  s.scene = name;
  s.width = quick ? 320 : 1280;
  s.height = quick ? 180 : 720;
  s.lamSize = 512;  // the paper's
  s.frames = frames;
  const scene::Camera& cam = scene.camera;
  s.noneFrameMs = timeGpuRun(r, make(Method::kNone), cam, s.width, s.height, frames).frameMs;
  steps.done();
  GpuTimes lam64 = timeGpuRun(r, make(Method::kLam, 64, s.lamSize), cam, s.width, s.height, frames);
  s.lamFrameMs64 = lam64.frameMs;
  s.lamPrecomputeMs64 = lam64.precomputeMs;
  s.lamViewsMs64 = lam64.parts.viewsMs;
  s.lamMergeMs64 = lam64.parts.mergeMs;
  steps.done();
  GpuTimes lam256 = timeGpuRun(r, make(Method::kLam, 256, s.lamSize), cam, s.width, s.height, frames);
  s.lamFrameMs256 = lam256.frameMs;
  s.lamPrecomputeMs256 = lam256.precomputeMs;
  s.lamViewsMs256 = lam256.parts.viewsMs;
  s.lamMergeMs256 = lam256.parts.mergeMs;
  steps.done();
  s.accumFrameMs64 = timeGpuRun(r, make(Method::kAccum, 64, s.lamSize), cam, s.width, s.height, frames).frameMs;
  steps.done();
  s.accumFrameMs256 = timeGpuRun(r, make(Method::kAccum, 256, s.lamSize), cam, s.width, s.height, frames).frameMs;
  steps.done();
  s.depthViewMs = timeOneDepthView(r, s.lamSize);
  steps.done();
  return s;
}

// Scene names for file names: the file's stem, made unique by a suffix where stems repeat.
std::vector<std::string> sceneNames(const std::vector<std::string>& paths) {
  std::vector<std::string> names;
  std::map<std::string, int> seen;
  for (const std::string& p : paths) {
    std::string stem = slug(fs::path(p).stem().string());
    if (stem.empty()) stem = "scene";
    int k = seen[stem]++;
    names.push_back(k == 0 ? stem : stem + "-" + std::to_string(k + 1));
  }
  return names;
}

// --out must be a folder (or one that can be made): checked before any scene is loaded.
void checkOutputFolder(const std::string& out) {
  std::error_code ec;
  if (out.empty()) throw InputError("--out: is empty");
  if (fs::exists(out, ec) && !fs::is_directory(out, ec)) throw InputError(out + ": --out is a file, not a folder");
  fs::path existing = fs::absolute(out, ec);
  while (!fs::exists(existing, ec) && existing.has_parent_path() && existing != existing.parent_path())
    existing = existing.parent_path();
  if (!fs::is_directory(existing, ec)) throw InputError(out + ": --out is inside " + existing.string() + ", not a folder");
  if (::access(existing.c_str(), W_OK | X_OK) != 0)
    throw InputError(out + ": --out cannot be written: " + existing.string() + " is not writable");
}

}  // namespace

CLI::App* addBenchCommand(CLI::App& cli) {
  BenchOptions& o = options();
  CLI::App* c = cli.add_subcommand("bench", "time and score every method against a ray-traced reference");
  c->add_option("scene", o.scenes, "scene files (.json, .gltf, .glb)")->required();
  c->add_option("--out", o.out, "output folder: results.csv, results.md, ratios.md, plots, diff/")
      ->capture_default_str();
  o.widthOpt = c->add_option("--width", o.width, "image width (pixels; --quick: 160)")
                   ->check(integerIn(1, 16384))->capture_default_str();
  o.heightOpt = c->add_option("--height", o.height, "image height (pixels; --quick: 90)")
                    ->check(integerIn(1, 16384))->capture_default_str();
  c->add_option("--frames", o.frames, "timed frames per GPU run (after one warm-up); the median is reported")
      ->check(integerIn(1, 1000))->capture_default_str();
  c->add_flag("--quick", o.quick, "a small subset of runs at 160x90 and a K=16 reference, for smoke tests");
  return c;
}

int runBench() {
  BenchOptions& o = options();
  if (o.quick) {
    if (o.widthOpt->count() == 0) o.width = 160;
    if (o.heightOpt->count() == 0) o.height = 90;
  }
  // Bad input fails before any work: the output folder can be made, every scene loads.
  checkOutputFolder(o.out);
  std::vector<scene::Scene> scenes;
  for (const std::string& p : o.scenes) scenes.push_back(scene::loadScene(p));
  const std::vector<std::string> names = sceneNames(o.scenes);
  std::error_code ec;
  const bool madeOut = !fs::exists(o.out), madeDiff = !fs::exists(fs::path(o.out) / "diff");
  fs::create_directories(fs::path(o.out) / "diff", ec);
  if (ec) throw InputError(o.out + ": cannot create the output folder: " + ec.message());

  auto context = platform::createHeadlessContext();
  BenchInfo info;
  info.device = gpu::contextDescription();
  info.clock = gpu::gpuClockName();
  info.width = o.width;
  info.height = o.height;
  info.frames = o.frames;
  const int refCells = o.quick ? 16 : 32;
  info.reference = "raytrace K=" + std::to_string(refCells) + " (" + std::to_string(refCells * refCells) +
                   " Embree shadow rays per pixel)";

  const std::vector<BenchRun> runs = benchRuns(o.quick);
  std::vector<BenchRow> rows;
  std::vector<SpeedRatios> ratios;
  const fs::path out(o.out);
  auto writeAll = [&] {
    writeTextFile((out / "results.csv").string(), formatCsv(rows));
    writeTextFile((out / "results.md").string(), formatMarkdown(rows, ratios, info));
    writeTextFile((out / "ratios.md").string(), formatRatios(ratios, info));
  };
  ProgressBar bar("bench");
  Steps steps(bar, static_cast<int>(scenes.size()) * (kReferenceSteps + static_cast<int>(runs.size()) + kRatioSteps));
  std::vector<std::string> sceneFiles;  // this scene's difference images, removed if it is cut short
  // An interrupted bench keeps the scenes it finished (written after each) and nothing else.
  auto interrupted = [&](size_t finished) {
    for (const std::string& f : sceneFiles) fs::remove(f, ec);
    if (finished == 0) {
      if (madeDiff) fs::remove(out / "diff", ec);
      if (madeOut) fs::remove(out, ec);
      return Interrupted("interrupted: no scene finished, nothing written");
    }
    return Interrupted("interrupted: " + std::to_string(finished) + " of " + std::to_string(scenes.size()) +
                       " scenes finished; their results are in " + o.out);
  };
  for (size_t si = 0; si < scenes.size(); ++si) try {
    sceneFiles.clear();
    const scene::Scene& scene = scenes[si];
    const scene::Camera& cam = scene.camera;
    render::Renderer renderer(scene);
    ShadowSettings ref = make(Method::kRaytrace, 1, 512, refCells);
    renderer.setSettings(ref);
    CpuShadowResult refRun = computeCpuShadow(scene, renderer, ref, cam, o.width, o.height, false);
    const Image refAtt = std::move(refRun.factor);
    info.referenceMs.emplace_back(names[si], refRun.traceMs);
    steps.done();
    // The reference checks itself: a second one with independent jitter.
    ShadowSettings ref2 = ref;
    ref2.seed = ref.seed + 1;
    renderer.setSettings(ref2);
    const Image refAtt2 = computeCpuShadow(scene, renderer, ref2, cam, o.width, o.height, false).factor;
    const double refMae = referenceErrorEstimate(computeErrors(refAtt2, refAtt, refAtt).mae);
    info.referenceError.emplace_back(names[si], refMae);
    renderer.setSettings(ref);
    steps.done();
    const Image refIrr = computeCpuShadow(scene, renderer, ref, cam, o.width, o.height, true).factor;
    steps.done();

    std::vector<BenchRow> sceneRows;
    for (const BenchRun& run : runs) {
      BenchRow row;
      row.scene = names[si];
      row.method = shadow::methodName(run.settings.method);
      row.params = run.params;
      const bool weighted = run.settings.weighting == shadow::LamWeighting::kIrradiance;
      row.series = weighted ? row.method + " (irradiance)" : row.method;
      row.width = o.width;
      row.height = o.height;
      row.device = info.device;
      row.clock = info.clock;
      Image factor;
      if (shadow::isCpuMethod(run.settings.method)) {
        renderer.setSettings(run.settings);
        CpuShadowResult cpu = computeCpuShadow(scene, renderer, run.settings, cam, o.width, o.height, false);
        factor = std::move(cpu.factor);
        row.precomputeMs = cpu.precomputeMs;
        row.frameMs = cpu.traceMs;
        row.totalMs = cpu.precomputeMs + cpu.traceMs;
        row.samples = run.settings.lightCells * run.settings.lightCells;
        row.frames = 1;
      } else {
        GpuTimes t = timeGpuRun(renderer, run.settings, cam, o.width, o.height, o.frames);
        factor = renderer.readShadow();
        row.precomputeMs = t.precomputeMs;
        row.frameMs = t.frameMs;
        row.totalMs = t.precomputeMs + t.frameMs;
        const bool sampled = run.settings.method == Method::kLam || run.settings.method == Method::kAccum;
        row.samples = sampled ? renderer.plan().lights[0].samples : 1;
        row.frames = o.frames;
        if (const render::Lam* lam = renderer.lam()) row.layersMean = lam->stats().layersMean;
      }
      if (!factor.allFinite()) throw InternalError(row.method + " " + row.params + ": a non-finite shadow factor");
      row.err = computeErrors(factor, refAtt, refIrr);
      row.refMae = refMae;
      row.resolved = row.err.mae > kResolvedFactor * refMae;
      row.diff = "diff/" + row.scene + "__" + row.method + "_" + slug(row.params) + ".png";
      sceneFiles.push_back((out / row.diff).string());
      writePng(sceneFiles.back(), differenceImage(factor, refAtt, 4.0f), PngEncoding::kLinearGrey);
      rows.push_back(row);
      sceneRows.push_back(row);
      steps.done();
    }
    ratios.push_back(measureRatios(renderer, scene, names[si], o.quick, o.frames, steps));
    writeTextFile((out / ("plot_" + names[si] + ".svg")).string(), formatSvgPlot(names[si], sceneRows));
    writeAll();  // after every scene, so a long run keeps what it finished
  } catch (const Interrupted&) {
    bar.finish();
    throw interrupted(si);
  }
  bar.finish();
  std::printf("%s", formatRatios(ratios, info).c_str());
  std::printf("wrote %s/results.csv, results.md, ratios.md, plot_*.svg, diff/ (%zu runs)\n", o.out.c_str(),
              rows.size());
  return 0;
}

}  // namespace penumbra::app
