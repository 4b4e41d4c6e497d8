// Which runs `penumbra bench` makes: every method at its accuracy knobs (the sweep), the
// reference, the repetitions, and the names its files get. No GL.
#pragma once
#include <string>
#include <vector>

#include <utility>

#include "bench/bench_metrics.h"
#include "shadow/settings.h"

namespace penumbra::bench {

// One method at one setting: what the table's method and params columns say.
struct BenchRun {
  shadow::ShadowSettings settings;
  std::string params;  // its accuracy knobs, e.g. "N=64 size=512"; unique per method
};

// Settings for one run: light samples N (lam, accum), LAM size, K x K light cells (raytrace,
// cbrt).
shadow::ShadowSettings benchSettings(shadow::Method m, int samples = 64, int lamSize = 512, int cells = 16);

// The runs, in order: the full sweep, or --quick's subset (tests/bench/sweep_test.cpp and
// tests/app/bench_test.cpp list the quick ones by name).
std::vector<BenchRun> benchRuns(bool quick);

// Timed repetitions of every run, interleaved (repetition 1 of every run, then 2, ...): the
// medians and quartiles in the CSV are over these. Issue #14 asks for at least 5, quick too.
inline constexpr int kRepetitions = 5;

// How a bench is run; benchConfig gives --quick's and the full one's.
struct BenchConfig {
  int width = 640, height = 360;  // the runs' images
  int frames = 5;                 // timed frames per GPU repetition, after a warm-up: their median
  int repetitions = kRepetitions;
  int referenceCells = 32;        // the reference: raytrace with K x K cells
  bool ratios = true;             // measure the speed ratios (bench_report.h's SpeedRatios) too
  int ratioWidth = 1280, ratioHeight = 720;
  // The ratios' measurements run in the first ratioRepetitions repetitions (at most
  // `repetitions`), interleaved with the runs': all of them in the full bench; only the first
  // in --quick, where five LAM precomputes at N = 256 would take most of the smoke test's time
  // (the CSV's rows are repeated `repetitions` times either way).
  int ratioRepetitions = kRepetitions;
  bool quick = false;
};
BenchConfig benchConfig(bool quick, int width, int height, int frames);

// The reference's settings: raytrace K x K, seed 1 (the second reference uses seed 2).
shadow::ShadowSettings referenceSettings(int cells);

// A run's params, the accuracy knobs its method reads: "N=64 size=512" (lam, accum; with
// " weighting=irradiance" for irradiance-weighted samples), "size=512" (hard, pcss), "K=8" (raytrace, cbrt),
// "" (none). The sweep names its runs with it, and the previewer finds its own settings' row.
std::string runParams(const shadow::ShadowSettings& s);
// "N=64 size=512" -> {{"N", "64"}, {"size", "512"}}: the knobs, in order.
std::vector<std::pair<std::string, std::string>> paramKnobs(const std::string& params);

// The series a run is plotted in: the method, "lam (irradiance)" for irradiance-weighted votes
// (and "accum (irradiance)" for weighted accumulation).
std::string seriesOf(const shadow::ShadowSettings& s);
inline std::string seriesOf(const BenchRun& run) { return seriesOf(run.settings); }
// What a run's image estimates (so what it is scored against): the irradiance ratio for
// irradiance-weighted samples (lam, accum: the renderer weights both), ATT otherwise.
Quantity estimatesOf(const shadow::ShadowSettings& s);

// "N=64 size=512" -> "N64_size512": the params part of a difference image's file name.
std::string slug(const std::string& s);

// Scene names for file names: each path's stem (slugged; "scene" if empty), made unique by a
// suffix where stems repeat ("boxes", "boxes-2").
std::vector<std::string> sceneNames(const std::vector<std::string>& paths);

}  // namespace penumbra::bench
