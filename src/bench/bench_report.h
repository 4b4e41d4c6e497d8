// `penumbra bench`'s outputs: results.csv, results.md, ratios.md and plot_<scene>.svg.
#pragma once
#include <cmath>
#include <cstdint>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include "bench/bench_metrics.h"

namespace penumbra::bench {

// A quartile or extreme not measured.
inline constexpr double kNoQuartile = std::numeric_limits<double>::quiet_NaN();

// One method at one setting on one scene. Times in ms.
struct BenchRow {
  std::string scene;   // the scene file's stem
  std::string method;  // shadow::methodName
  std::string params;  // its accuracy knobs, e.g. "N=64 size=512"; unique per method
  std::string series;  // the plot's series: the method, "lam (irradiance)" for weighted votes
  Quantity estimates = Quantity::kAtt;  // what its image estimates: scored against that (scoreError)
  int samples = 0;     // light samples voted (lam, accum) or K x K cells (raytrace, cbrt); 1 otherwise
  int width = 0, height = 0, frames = 0;  // frames: timed per GPU repetition (1: a CPU trace)
  int repetitions = 1;        // timed repetitions, interleaved with the other runs'
  // Medians over the repetitions, each repetition's frame the median of its `frames`.
  double precomputeMs = 0.0;  // GPU: renderer.precompute(); CPU: BVH and depth images
  double frameMs = 0.0;       // GPU: median frame; CPU: tracing
  double totalMs = 0.0;       // precompute + one frame (or the trace), per repetition
  // The spread over the repetitions: first and third quartiles (core/percentile.h), and the
  // fastest and slowest repetition (the range rankings go by: frameRange). NaN when not
  // measured (a hand-made row, an older file): the median alone is then its range.
  double precomputeMsQ1 = kNoQuartile, precomputeMsQ3 = kNoQuartile;
  double frameMsQ1 = kNoQuartile, frameMsQ3 = kNoQuartile;
  double precomputeMsMin = kNoQuartile, precomputeMsMax = kNoQuartile;
  double frameMsMin = kNoQuartile, frameMsMax = kNoQuartile;
  double layersMean = 0.0;    // LAM layers per covered texel (lam), else 0
  ErrorMetrics err;
  // The reference's own error on this scene (BenchInfo::referenceError), and whether this
  // run's score error is clearly above it (more than kResolvedFactor times): an unresolved run
  // is as close to the truth as the reference can tell, and is not ranked. (The irradiance
  // ratio is traced with the reference's rays and cells: its own error is taken to be ATT's.)
  double refMae = 0.0;
  bool resolved = true;
  std::string device, clock;
  std::string diff;  // the difference image, relative to the output folder
};

// The speed ratios of one scene, all measured in one run at width x height. Times in ms.
struct SpeedRatios {
  std::string scene;
  int width = 0, height = 0, lamSize = 0, frames = 0;
  int repetitions = 1;  // each time below is the median over these, interleaved with the runs
  double noneFrameMs = 0.0;
  double floorFrameMs = 0.0;  // the pipeline's floor at the same size (Renderer::renderFloorFrame)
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
  int repetitions = 1;
  std::string reference;  // e.g. "raytrace K=32 (1024 Embree rays per pixel)"
  std::vector<std::pair<std::string, double>> referenceMs;  // per scene: the reference's ATT trace, ms
  // Per scene: the reference's estimated mean error, from two references with independent
  // cell jitter (seeds 1 and 2): mae(ref1, ref2) / sqrt(2), the mean error of one of them when
  // their errors are independent and alike.
  std::vector<std::pair<std::string, double>> referenceError;
  // Per scene, where the reference traced light 0 by one ray per pixel to its centre: why.
  std::vector<std::pair<std::string, std::string>> referenceNote;
};

// The error a row is plotted and ranked by, against the quantity it estimates: mae (against the
// reference's ATT) for an ATT run, irr_mae (against the reference's irradiance ratio) for one
// that estimates the irradiance ratio. scoreErrorName: "mae" | "irr mae"; scoreAgainst:
// "ATT" | "the irradiance ratio".
inline double scoreError(const BenchRow& r) { return errorAgainst(r.err, r.estimates); }
const char* scoreErrorName(const BenchRow& r);
const char* scoreAgainst(const BenchRow& r);

// A run is ranked only when its score error exceeds this many times the reference's own error.
inline constexpr double kResolvedFactor = 2.0;
// Whether a run is told apart from the reference: its score error above kResolvedFactor times
// the reference's own error (BenchRow::resolved).
inline bool isResolved(const BenchRow& r, double referenceError) { return scoreError(r) > kResolvedFactor * referenceError; }
// The reference's error estimated from two independent references' mean difference.
inline double referenceErrorEstimate(double maeBetweenReferences) { return maeBetweenReferences / std::sqrt(2.0); }

// A run's one-line description, as the plots' tooltips give it: "lam N=64 size=512: 12.3 ms
// (q1-q3 11.0-14.0, min-max 10.2-15.1), mae 0.0123 against ATT".
std::string describeRun(const BenchRow& r);

// Numbers as the CSV writes them (6 significant digits), and the value read back from that.
std::string csvNumber(double v);
double asPrinted(double v);

// Frame times within the noise: a row's frame range is the range of its repetitions
// [frame_ms_min, frame_ms_max] as printed; [frame_ms_q1, frame_ms_q3] for a file from before
// the extremes were written; the median alone when neither was measured. One row is faster
// than another only when its range lies wholly below the other's; rows whose ranges overlap
// are a tie within noise and never ranked by time.
// Why the extremes, not the quartiles: with 5 repetitions each, two runs of the same work have
// disjoint q1-q3 ranges 1 time in 5, but disjoint ranges only when all 5 of one run's
// repetitions are below all 5 of the other's, which happens 2 times in C(10, 5) = 252 (the
// Mann-Whitney test at its strictest outcome; tests/bench/sweep_report_test.cpp measures both).
struct MsRange {
  double lo = 0.0, hi = 0.0;
};
MsRange frameRange(const BenchRow& r);
bool hasFrameSpread(const BenchRow& r);  // frameRange is more than the median alone
bool clearlyFaster(const BenchRow& a, const BenchRow& b);  // a's frame range wholly below b's
bool tieWithinNoise(const BenchRow& a, const BenchRow& b);  // the frame ranges overlap

// Indices of the rows no other row dominates, ordered by frame_ms then score error. Row j
// dominates row i when j's score error (as printed) is no worse, j is not clearly slower, and
// j is either clearly faster or has a lower score error: a row is never dropped for a frame
// time within the noise of another's. With point ranges (no quartiles) this is the plain
// Pareto front. Pure: the bench's plot and the previewer's draw the same front.
std::vector<size_t> paretoFront(const std::vector<BenchRow>& rows);

// The budgets the "best method per frame budget" list answers, ms.
inline const std::vector<double> kFrameBudgetsMs = {1.0, 10.0, 100.0, 1000.0};
// The lowest-score-error row whose median frame_ms fits `budgetMs`, or -1. Unresolved rows (within the
// reference's error) tie with each other: among them the fastest median is returned, and
// tiesWithinBudget names the others it cannot be told apart from.
int bestWithinBudget(const std::vector<BenchRow>& rows, double budgetMs);
// The rows that fit `budgetMs`, score as `best` does (the same mae, or both unresolved) and
// whose frame ranges overlap best's: the budget's pick is a tie within noise with them.
std::vector<size_t> tiesWithinBudget(const std::vector<BenchRow>& rows, double budgetMs, int best);

// The plots' shared parts (plot_<scene>.svg and the previewer's accuracy panel): the decades
// [10^lo, 10^hi] covering the positive finite values (at least one decade; {0, 1} if none), a
// decade's tick label ("0.01", "100", "1e-5"), and series i's colour as 0xRRGGBB (series in
// order of first appearance).
struct Decades {
  int lo = 0, hi = 1;
};
Decades decadesCovering(const std::vector<double>& values);
std::string decadeLabel(int k);
uint32_t seriesColourRgb(size_t i);
// The series of `rows` in order of first appearance.
std::vector<std::string> seriesOrder(const std::vector<BenchRow>& rows);

// results.csv: one line per row; its last columns, series and estimates (quantityName), then
// frame_ms_min, frame_ms_max, precompute_ms_min and precompute_ms_max, came after the others,
// which keep their order (readers go by column name).
std::string formatCsv(const std::vector<BenchRow>& rows);
// The rows of a results.csv split into fields (a header and rows), read by column name: what
// formatCsv wrote, as printed. Columns it lacks keep BenchRow's defaults (an older file: series
// = the method, estimates = att); a row shorter than the header reads "" for the rest.
std::vector<BenchRow> rowsFromCsv(const std::vector<std::string>& header,
                                  const std::vector<std::vector<std::string>>& rows);
std::string formatRatios(const std::vector<SpeedRatios>& ratios, const BenchInfo& info);
std::string formatMarkdown(const std::vector<BenchRow>& rows, const std::vector<SpeedRatios>& ratios,
                           const BenchInfo& info);
// Log-log score error against frame_ms for the rows of one scene, with the Pareto front; each
// point has a horizontal error bar (an SVG group of class "error-bar"): a thin line with end
// caps over its frame range (the fastest to the slowest repetition), a thick one from q1 to q3.
// A series that estimates the irradiance ratio says so in the legend.
std::string formatSvgPlot(const std::string& scene, const std::vector<BenchRow>& rows);

// Writes `text` to `path` under a temporary name, then renames it into place.
void writeTextFile(const std::string& path, const std::string& text);

}  // namespace penumbra::bench
