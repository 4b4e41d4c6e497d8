// Running the bench: the reference, every run of the sweep timed in repetitions interleaved
// across runs (repetition 1 of every run, then repetition 2, ...), their errors against the
// reference, the speed ratios, and the files. Needs a current GL 4.5 context (the renderer).
#pragma once
#include <functional>
#include <string>
#include <vector>

#include "bench/bench_report.h"
#include "bench/sweep.h"
#include "core/image.h"
#include "render/renderer.h"
#include "scene/scene.h"

namespace penumbra::bench {

// Called after every step (and while a CPU trace runs) with the fraction done in [0, 1];
// returning false stops the bench: it throws core's Interrupted. May be empty.
using BenchProgress = std::function<bool(float fraction)>;

// One timed repetition of a run. ms.
struct RepetitionTimes {
  double precomputeMs = 0.0;  // GPU: renderer.precompute() from scratch; CPU: BVH and depth images
  double frameMs = 0.0;       // GPU: the median of `frames` after a warm-up; CPU: the tracing
  render::PrecomputeTimings parts;  // GPU: the renderer's own split (depth views, LAM merge)
};

// A GPU run's repetition: the precompute rebuilt from scratch (even when `s` is already set),
// a warm-up frame, then `frames` timed frames of `camera` at width x height.
RepetitionTimes timeGpuRepetition(render::Renderer& r, const shadow::ShadowSettings& s, const scene::Camera& camera,
                                  int width, int height, int frames);

// A CPU method's (raytrace, cbrt) trace of light 0 from the renderer's G-buffer through a
// freshly built Embree scene: the factor (ATT, or the irradiance ratio; Y and A, row 0 at the
// top; unshadowed where covered if the plan traces no light 0) and its times.
struct CpuTrace {
  Image factor;
  RepetitionTimes times;
};
CpuTrace traceCpu(const scene::Scene& scene, render::Renderer& r, const shadow::ShadowSettings& s,
                  const scene::Camera& camera, int width, int height, bool irradianceRatio,
                  const std::function<bool()>& keepGoing = {});

// A row's timing columns from its repetitions: medians, q1 and q3 (core/percentile.h).
void setTimes(BenchRow& row, const std::vector<RepetitionTimes>& reps);

// One scene's bench.
struct SceneBench {
  std::vector<BenchRow> rows;        // one per run, in the runs' order
  SpeedRatios ratios;                // when config.ratios
  double referenceMs = 0.0;          // the reference's ATT trace
  double referenceError = 0.0;       // its own estimated mae (referenceErrorEstimate)
  // Empty, or how the reference traced light 0 where the plan gave it hard shadows (one ray per
  // pixel to its centre, shadow::LightPlan::centreRay), with the plan's reason.
  std::string referenceNote;
  std::vector<size_t> order;         // the run index of every timed repetition, in the order timed
};
// Steps a scene takes (for the progress fraction): the references, every run's repetitions,
// the ratios'.
int sceneSteps(size_t runs, const BenchConfig& config);

// Counts finished steps against a total and reports the fraction to a BenchProgress.
class StepCounter {
 public:
  StepCounter(BenchProgress progress, int total);
  // One more step finished; throws Interrupted when the progress callback returns false.
  void done();
  // Polls the callback at the current fraction (during a long step): false to stop.
  bool keepGoing() const;
  int count() const { return done_; }

 private:
  BenchProgress progress_;
  int total_, done_ = 0;
};

// Benches `scene` (named `name` in rows and file names) over `runs`: the references first,
// then config.repetitions rounds, each timing every run once (and the ratios' measurements),
// so that a slow spell of the machine spreads over all runs instead of shifting one. Errors and
// the difference image come from the first repetition (every method is deterministic). With
// `diffFolder` not empty, writes each run's difference image there (4x |method - reference|,
// PNG) as <name>__<method>_<params>.png, appends its path to `written` (if given) as soon as it
// is written, and row.diff is "diff/" + that name. `steps` (may be null) counts each step and
// stops the bench (Interrupted) when its callback says so.
SceneBench benchScene(const scene::Scene& scene, const std::string& name, const std::vector<BenchRun>& runs,
                      const BenchConfig& config, const std::string& diffFolder = {}, StepCounter* steps = nullptr,
                      std::vector<std::string>* written = nullptr);

// Every scene in turn; after each, results.csv, results.md, ratios.md and plot_<name>.svg in
// `outFolder` (created, with diff/ in it). An interruption (progress returned false) keeps the
// scenes finished and removes the unfinished one's images (and the folders it created when
// none finished), then throws Interrupted saying so.
struct BenchResult {
  std::vector<BenchRow> rows;
  std::vector<SpeedRatios> ratios;
  BenchInfo info;
};
BenchResult runBench(const std::vector<scene::Scene>& scenes, const std::vector<std::string>& names,
                     const std::vector<BenchRun>& runs, const BenchConfig& config, const std::string& outFolder,
                     const BenchProgress& progress = {});

}  // namespace penumbra::bench
