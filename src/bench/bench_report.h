// `penumbra bench`'s outputs: results.csv, results.md, ratios.md and plot_<scene>.svg.
#pragma once
#include <cmath>
#include <string>
#include <utility>
#include <vector>

#include "bench/bench_metrics.h"

namespace penumbra::bench {

// One method at one setting on one scene. Times in ms.
struct BenchRow {
  std::string scene;   // the scene file's stem
  std::string method;  // shadow::methodName
  std::string params;  // its accuracy knobs, e.g. "N=64 size=512"; unique per method
  std::string series;  // the plot's series: the method, "lam (irradiance)" for weighted votes
  int samples = 0;     // light samples voted (lam, accum) or K x K cells (raytrace, cbrt); 1 otherwise
  int width = 0, height = 0, frames = 0;
  double precomputeMs = 0.0;  // GPU: renderer.precompute(); CPU: BVH and depth images
  double frameMs = 0.0;       // GPU: median frame; CPU: tracing
  double totalMs = 0.0;       // precompute + one frame (or the trace)
  double layersMean = 0.0;    // LAM layers per covered texel (lam), else 0
  ErrorMetrics err;
  // The reference's own error on this scene (BenchInfo::referenceError), and whether this
  // run's mae is clearly above it (more than kResolvedFactor times): an unresolved run is as
  // close to the truth as the reference can tell, and is not ranked.
  double refMae = 0.0;
  bool resolved = true;
  std::string device, clock;
  std::string diff;  // the difference image, relative to the output folder
};

// The speed ratios of one scene, all measured in one run at width x height. Times in ms.
struct SpeedRatios {
  std::string scene;
  int width = 0, height = 0, lamSize = 0, frames = 0;
  double noneFrameMs = 0.0;
  double lamFrameMs64 = 0.0, lamFrameMs256 = 0.0;
  double accumFrameMs64 = 0.0, accumFrameMs256 = 0.0;
  double lamPrecomputeMs64 = 0.0, lamPrecomputeMs256 = 0.0;  // renderer.precompute() in full
  double lamViewsMs64 = 0.0, lamMergeMs64 = 0.0;    // its parts: N depth views, peel + votes
  double lamViewsMs256 = 0.0, lamMergeMs256 = 0.0;
  double depthViewMs = 0.0;  // one depth view at lamSize, median
};

// What the whole run used: printed atop results.md and ratios.md.
struct BenchInfo {
  std::string device, clock;
  int width = 0, height = 0, frames = 0;
  std::string reference;  // e.g. "raytrace K=32 (1024 Embree rays per pixel)"
  std::vector<std::pair<std::string, double>> referenceMs;  // per scene: the reference's ATT trace, ms
  // Per scene: the reference's estimated mean error, from two references with independent
  // cell jitter (seeds 1 and 2): mae(ref1, ref2) / sqrt(2), the mean error of one of them when
  // their errors are independent and alike.
  std::vector<std::pair<std::string, double>> referenceError;
};

// A run is ranked only when its mae exceeds this many times the reference's own error.
inline constexpr double kResolvedFactor = 2.0;
// The reference's error estimated from two independent references' mean difference.
inline double referenceErrorEstimate(double maeBetweenReferences) { return maeBetweenReferences / std::sqrt(2.0); }

// Numbers as the CSV writes them (6 significant digits), and the value read back from that.
std::string csvNumber(double v);
double asPrinted(double v);

// Indices of the rows no other row dominates (frame_ms and mae as printed, both no worse and
// one better), ordered by frame_ms then mae.
std::vector<size_t> paretoFront(const std::vector<BenchRow>& rows);

// The budgets the "best method per frame budget" list answers, ms.
inline const std::vector<double> kFrameBudgetsMs = {1.0, 10.0, 100.0, 1000.0};
// The lowest-mae row whose frame_ms fits `budgetMs`, or -1. Unresolved rows (within the
// reference's error) tie with each other: among them the fastest wins.
int bestWithinBudget(const std::vector<BenchRow>& rows, double budgetMs);

std::string formatCsv(const std::vector<BenchRow>& rows);
std::string formatRatios(const std::vector<SpeedRatios>& ratios, const BenchInfo& info);
std::string formatMarkdown(const std::vector<BenchRow>& rows, const std::vector<SpeedRatios>& ratios,
                           const BenchInfo& info);
// Log-log mae against frame_ms for the rows of one scene, with the Pareto front.
std::string formatSvgPlot(const std::string& scene, const std::vector<BenchRow>& rows);

// Writes `text` to `path` under a temporary name, then renames it into place.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace penumbra::bench
