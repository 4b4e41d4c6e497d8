// The bench library without the command line and without GL: which runs the sweep makes, the
// timing columns from repetitions, the noise-aware ranking, and the CSV and SVG it writes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <string>

#include "bench/bench_report.h"
#include "bench/bench_runner.h"
#include "bench/sweep.h"

using namespace penumbra;
using namespace penumbra::bench;

namespace {

size_t countOf(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

std::vector<std::string> names(const std::vector<BenchRun>& runs) {
  std::vector<std::string> out;
  for (const BenchRun& r : runs) out.push_back(std::string(shadow::methodName(r.settings.method)) + " " + r.params);
  return out;
}

// A row with frame time median `ms` and quartiles [q1, q3].
BenchRow timed(const char* params, double ms, double q1, double q3, double mae) {
  BenchRow r;
  r.scene = "s";
  r.method = "lam";
  r.series = "lam";
  r.params = params;
  r.frameMs = ms;
  r.frameMsQ1 = q1;
  r.frameMsQ3 = q3;
  r.err.mae = mae;
  return r;
}

// The same with its fastest and slowest repetitions.
BenchRow timed(const char* params, double ms, double q1, double q3, double lo, double hi, double mae) {
  BenchRow r = timed(params, ms, q1, q3, mae);
  r.frameMsMin = lo;
  r.frameMsMax = hi;
  return r;
}

}  // namespace

TEST(Sweep, QuickRuns) {
  const std::vector<BenchRun> runs = benchRuns(true);
  EXPECT_EQ(names(runs), (std::vector<std::string>{"hard size=512", "pcss size=512", "lam N=16 size=256",
                                                   "lam N=64 size=256", "lam N=16 size=512", "lam N=64 size=512",
                                                   "accum N=16 size=512", "cbrt K=8", "raytrace K=4"}));
  EXPECT_EQ(runs[3].settings.lightSamples, 64);
  EXPECT_EQ(runs[3].settings.lamSize, 256);
  EXPECT_EQ(runs[7].settings.lightCells, 8);
}

TEST(Sweep, FullRuns) {
  const std::vector<BenchRun> runs = benchRuns(false);
  const std::vector<std::string> n = names(runs);
  EXPECT_EQ(n.size(), 2u + 12u + 1u + 4u + 3u + 3u);
  EXPECT_EQ(std::set<std::string>(n.begin(), n.end()).size(), n.size()) << "(method, params) repeats";
  for (const char* want : {"lam N=4 size=1024", "lam N=256 size=256", "lam N=256 size=512 weighting=irradiance",
                           "accum N=256 size=512", "cbrt K=32", "raytrace K=16"})
    EXPECT_NE(std::find(n.begin(), n.end(), want), n.end()) << want;
  const auto weighted = std::find_if(runs.begin(), runs.end(), [](const BenchRun& r) {
    return r.settings.weighting == shadow::LamWeighting::kIrradiance;
  });
  ASSERT_NE(weighted, runs.end());
  EXPECT_EQ(seriesOf(*weighted), "lam (irradiance)");
  EXPECT_EQ(seriesOf(runs[0]), "hard");
}

TEST(Sweep, ConfigsRepeatAtLeastFiveTimes) {
  const BenchConfig quick = benchConfig(true, 160, 90, 5), full = benchConfig(false, 640, 360, 5);
  EXPECT_GE(quick.repetitions, 5);  // issue #14: medians over at least 5 repetitions
  EXPECT_GE(full.repetitions, 5);
  EXPECT_EQ(quick.ratioRepetitions, 1);  // the speed ratios: once in --quick, every repetition in full
  EXPECT_EQ(full.ratioRepetitions, full.repetitions);
  BenchConfig noRatios = quick;
  noRatios.ratios = false;
  EXPECT_EQ(sceneSteps(9, quick), 3 + 5 * 9 + 6);
  EXPECT_EQ(sceneSteps(9, full), 3 + 5 * 9 + 5 * 6);
  EXPECT_EQ(sceneSteps(9, noRatios), 3 + 5 * 9);
  EXPECT_EQ(quick.referenceCells, 16);
  EXPECT_EQ(full.referenceCells, 32);
  EXPECT_EQ(quick.ratioWidth, 320);
  EXPECT_EQ(full.ratioWidth, 1280);
  EXPECT_EQ(referenceSettings(16).method, shadow::Method::kRaytrace);
  EXPECT_EQ(referenceSettings(16).lightCells, 16);
}

TEST(Sweep, NamesAndSlugs) {
  EXPECT_EQ(slug("N=64 size=512"), "N64_size512");
  EXPECT_EQ(slug("N=256 size=512 weighting=irradiance"), "N256_size512_weightingirradiance");
  EXPECT_EQ(sceneNames({"a/boxes.json", "b/boxes.gltf", "c/+++.json"}),
            (std::vector<std::string>{"boxes", "boxes-2", "scene"}));
}

TEST(BenchTimes, MediansAndQuartilesOverRepetitions) {
  // Five repetitions; frames 9 7 8 30 6 -> sorted 6 7 8 9 30: q1 7, median 8, q3 9.
  // Precompute 1 2 3 4 5: q1 2, median 3, q3 4. Totals 10 9 11 34 11 -> median 11.
  std::vector<RepetitionTimes> reps(5);
  const double frame[] = {9, 7, 8, 30, 6}, pre[] = {1, 2, 3, 4, 5};
  for (int i = 0; i < 5; ++i) reps[i].frameMs = frame[i], reps[i].precomputeMs = pre[i];
  BenchRow r;
  setTimes(r, reps);
  EXPECT_EQ(r.repetitions, 5);
  EXPECT_EQ(r.frameMsQ1, 7.0);
  EXPECT_EQ(r.frameMs, 8.0);
  EXPECT_EQ(r.frameMsQ3, 9.0);
  EXPECT_EQ(r.precomputeMsQ1, 2.0);
  EXPECT_EQ(r.precomputeMs, 3.0);
  EXPECT_EQ(r.precomputeMsQ3, 4.0);
  EXPECT_EQ(r.totalMs, 11.0);
  EXPECT_EQ(r.frameMsMin, 6.0);
  EXPECT_EQ(r.frameMsMax, 30.0);
  EXPECT_EQ(r.precomputeMsMin, 1.0);
  EXPECT_EQ(r.precomputeMsMax, 5.0);
}

TEST(BenchRanking, OverlappingRangesAreATie) {
  const BenchRow a = timed("a", 10, 9, 12, 0.1), b = timed("b", 11, 10.5, 14, 0.1), c = timed("c", 20, 18, 22, 0.1);
  EXPECT_TRUE(tieWithinNoise(a, b));
  EXPECT_FALSE(clearlyFaster(a, b));
  EXPECT_FALSE(clearlyFaster(b, a));
  EXPECT_TRUE(clearlyFaster(a, c));  // 12 < 18: disjoint
  EXPECT_FALSE(tieWithinNoise(a, c));
  // Touching ranges (q3 == q1) overlap.
  EXPECT_TRUE(tieWithinNoise(timed("d", 5, 4, 6, 0.1), timed("e", 7, 6, 8, 0.1)));
  // Without quartiles the median is the range: the old comparison.
  BenchRow p = timed("p", 5, kNoQuartile, kNoQuartile, 0.1), q = timed("q", 6, kNoQuartile, kNoQuartile, 0.1);
  EXPECT_TRUE(clearlyFaster(p, q));
  // With the extremes measured they are the range: quartiles 9-10 and 11-12 are disjoint, but
  // a repetition of f (13) was slower than one of g (10.5), so it is a tie.
  const BenchRow f = timed("f", 9.5, 9, 10, 8, 13, 0.1), g = timed("g", 11.5, 11, 12, 10.5, 14, 0.1);
  EXPECT_TRUE(tieWithinNoise(f, g));
  EXPECT_EQ(frameRange(f).lo, 8.0);
  EXPECT_EQ(frameRange(f).hi, 13.0);
  // Every repetition of h below every one of g: faster.
  EXPECT_TRUE(clearlyFaster(timed("h", 7, 6.5, 7.5, 6, 8, 0.1), g));
}

// Two runs of the same work: how often does each rule call one faster than the other? Every
// run is 5 repetitions drawn from one distribution (log-normal, 20% spread, one repetition in
// 10 slowed 2x by a neighbour's burst), the rows built by setTimes as the bench builds them.
// For independent repetitions the min-max rule's rate is exactly 2 / C(10, 5) = 2 / 252 for
// any continuous distribution (the 5 lowest of the 10 all from one run); the q1-q3 rule the
// bench used before called the same work faster about 1 time in 5.
TEST(BenchRanking, IdenticalWorkIsCalledFasterAtTheRankTestsRateOnly) {
  std::mt19937_64 rng(14);
  std::normal_distribution<double> spread(0.0, 0.2);
  std::uniform_real_distribution<double> burst(0.0, 1.0);
  auto run = [&](double scale) {
    std::vector<RepetitionTimes> reps(5);
    for (RepetitionTimes& t : reps) t.frameMs = scale * std::exp(spread(rng)) * (burst(rng) < 0.1 ? 2.0 : 1.0);
    BenchRow r = timed("x", 0, 0, 0, 0.1);
    setTimes(r, reps);
    return r;
  };
  const int pairs = 20000;
  int byRange = 0, byQuartiles = 0, distinctCalled = 0;
  for (int i = 0; i < pairs; ++i) {
    BenchRow a = run(10.0), b = run(10.0);
    byRange += !tieWithinNoise(a, b);
    a.frameMsMin = a.frameMsMax = b.frameMsMin = b.frameMsMax = kNoQuartile;  // the quartiles alone
    byQuartiles += !tieWithinNoise(a, b);
    // Work 3x apart is told apart in most pairs: all but those where a burst slowed the faster
    // run past the slower one's fastest repetition.
    const BenchRow fast = run(10.0), slow = run(30.0);
    distinctCalled += clearlyFaster(fast, slow);
  }
  const double p = 2.0 / 252.0, sd = std::sqrt(pairs * p * (1.0 - p));
  EXPECT_NEAR(byRange, pairs * p, 5.0 * sd) << "min-max rule: " << byRange << " of " << pairs;
  EXPECT_GT(byQuartiles, pairs / 10) << "q1-q3 rule: " << byQuartiles << " of " << pairs;
  EXPECT_GT(distinctCalled, pairs * 80 / 100) << distinctCalled << " of " << pairs;
  std::printf("same work called apart: min-max rule %d, q1-q3 rule %d of %d pairs; 3x apart told apart: %d\n", byRange,
              byQuartiles, pairs, distinctCalled);
}

TEST(BenchRanking, ParetoFrontIgnoresTimeDifferencesWithinNoise) {
  // Same error, overlapping times: a's faster median is noise, so neither dominates the other
  // and both stay on the front (the plain Pareto front would drop b).
  std::vector<BenchRow> tie = {timed("a", 10, 9, 12, 0.05), timed("b", 11, 10, 13, 0.05)};
  EXPECT_EQ(paretoFront(tie).size(), 2u);
  // Same error, disjoint times: the faster one dominates.
  std::vector<BenchRow> apart = {timed("a", 10, 9, 11, 0.05), timed("b", 20, 18, 22, 0.05)};
  EXPECT_EQ(paretoFront(apart), (std::vector<size_t>{0}));
  // A lower error at a time within the other's noise dominates: b is as fast within noise
  // and more accurate.
  std::vector<BenchRow> better = {timed("a", 10, 9, 12, 0.05), timed("b", 11, 10, 13, 0.01)};
  EXPECT_EQ(paretoFront(better), (std::vector<size_t>{1}));
}

TEST(BenchRanking, BudgetPicksThatTieWithinNoiseSaySo) {
  // Both within the reference's error (unresolved): they score alike, the faster median is
  // picked, and with overlapping ranges it is named a tie, never "better".
  auto unresolved = [](const char* params, double ms, double q1, double q3) {
    BenchRow r = timed(params, ms, q1, q3, 0.001);
    r.method = "raytrace";
    r.series = "raytrace";
    r.refMae = 0.004;
    r.resolved = false;
    return r;
  };
  std::vector<BenchRow> overlap = {unresolved("K=8", 40, 35, 60), unresolved("K=16", 50, 45, 70)};
  EXPECT_EQ(bestWithinBudget(overlap, 100.0), 0);
  EXPECT_EQ(tiesWithinBudget(overlap, 100.0, 0), (std::vector<size_t>{1}));
  std::string md = formatMarkdown(overlap, {}, BenchInfo{});
  EXPECT_NE(md.find("raytrace K=8 (mae 0.0010, within reference error, 40.0 ms); a tie within noise with raytrace K=16"),
            std::string::npos)
      << md;
  // Disjoint ranges: the pick stands alone.
  std::vector<BenchRow> apart = {unresolved("K=8", 40, 35, 44), unresolved("K=16", 80, 70, 90)};
  EXPECT_EQ(bestWithinBudget(apart, 100.0), 0);
  EXPECT_TRUE(tiesWithinBudget(apart, 100.0, 0).empty());
  EXPECT_EQ(countOf(formatMarkdown(apart, {}, BenchInfo{}), "tie within noise with"), 0u);
  // A resolved, more accurate run is better on error, whatever its time's noise.
  std::vector<BenchRow> errors = {timed("N=16", 40, 35, 60, 0.02), timed("N=64", 50, 45, 70, 0.01)};
  EXPECT_EQ(bestWithinBudget(errors, 100.0), 1);
  EXPECT_TRUE(tiesWithinBudget(errors, 100.0, 1).empty());
  // A pick whose median fits but whose range does not is flagged.
  std::vector<BenchRow> edge = {timed("N=16", 9, 8, 9.5, 7, 12, 0.02)};
  EXPECT_NE(formatMarkdown(edge, {}, BenchInfo{}).find("fits within noise only: its frame range reaches 12.0 ms"),
            std::string::npos);
}

TEST(BenchReport, CsvHasTheSpreadColumnsBesideTheMedians) {
  BenchRow r = timed("N=64 size=512", 8.0, 7.0, 9.5, 0.01);
  r.repetitions = 5;
  r.precomputeMs = 100.0;
  r.precomputeMsQ1 = 90.0;
  r.precomputeMsQ3 = 120.0;
  r.frameMsMin = 6.5;
  r.frameMsMax = 11.0;
  r.precomputeMsMin = 85.0;
  r.precomputeMsMax = 150.0;
  const std::string csv = formatCsv({r});
  const std::string header = csv.substr(0, csv.find('\n'));
  EXPECT_NE(header.find(",repetitions,precompute_ms,precompute_ms_q1,precompute_ms_q3,frame_ms,frame_ms_q1,"
                        "frame_ms_q3,total_ms,"),
            std::string::npos)
      << header;
  // The old columns are all still there.
  for (const char* c : {"scene", "method", "params", "samples", "width", "height", "frames", "mae", "rmse", "p99",
                        "penumbra_mae", "irr_mae", "pixels", "penumbra_pixels", "layers_mean", "ref_mae", "resolved",
                        "device", "clock", "diff"})
    EXPECT_NE(("," + header + ",").find("," + std::string(c) + ","), std::string::npos) << c;
  EXPECT_NE(csv.find(",5,100,90,120,8,7,9.5,"), std::string::npos) << csv;
  // The extremes close the line, after series and estimates.
  EXPECT_NE(header.find(",series,estimates,frame_ms_min,frame_ms_max,precompute_ms_min,precompute_ms_max"),
            std::string::npos)
      << header;
  EXPECT_NE(csv.find(",att,6.5,11,85,150\n"), std::string::npos) << csv;
}

TEST(BenchReport, SvgDrawsOneErrorBarPerTimedRow) {
  std::vector<BenchRow> rows = {timed("a", 10, 9, 12, 0.05), timed("b", 100, 80, 130, 70, 200, 0.01),
                                timed("c", 1, kNoQuartile, kNoQuartile, 0.2)};
  const std::string svg = formatSvgPlot("s", rows);
  EXPECT_EQ(countOf(svg, "class=\"error-bar\""), 2u);  // c has no spread: no bar
  EXPECT_NE(svg.find("frame min-max 70.0-200 ms, q1-q3 80.0-130 ms"), std::string::npos);
  EXPECT_NE(svg.find("frame time min-max, q1-q3 thick"), std::string::npos);  // the legend
  // b's thin bar spans min to max, its thick one q1 to q3, on the log axis (decades 1 to 1000
  // over 480 px from x = 80).
  auto px = [](double ms) { return 80 + std::log10(ms) / 3 * 480; };
  char want[96];
  std::snprintf(want, sizeof want, "M%.1f", px(70));
  const size_t thinAt = svg.find(std::string("<path stroke-width=\"1\" d=\"") + want);
  EXPECT_NE(thinAt, std::string::npos) << want;
  std::snprintf(want, sizeof want, " H%.1f ", px(200));
  EXPECT_NE(svg.find(want, thinAt), std::string::npos) << want;
  std::snprintf(want, sizeof want, "<path stroke-width=\"3\" d=\"M%.1f", px(80));
  const size_t thickAt = svg.find(want);
  EXPECT_NE(thickAt, std::string::npos) << want;
  std::snprintf(want, sizeof want, " H%.1f\"", px(130));
  EXPECT_NE(svg.find(want, thickAt), std::string::npos) << want;
  // a, from an older file (quartiles only): its range is q1-q3.
  std::snprintf(want, sizeof want, "<path stroke-width=\"1\" d=\"M%.1f", px(9));
  EXPECT_NE(svg.find(want), std::string::npos) << want;
}

namespace {

// An irradiance-weighted run (series "lam (irradiance)") with its ATT mae and its irr_mae.
BenchRow weighted(double ms, double q1, double q3, double mae, double irrMae) {
  BenchRow r = timed("N=256 size=512 weighting=irradiance", ms, q1, q3, mae);
  r.series = "lam (irradiance)";
  r.estimates = Quantity::kIrradianceRatio;
  r.err.irrMae = irrMae;
  return r;
}

// Splits CSV lines without quoted fields (the hand-made rows here have none).
std::vector<std::vector<std::string>> splitCsv(const std::string& text) {
  std::vector<std::vector<std::string>> lines;
  size_t p = 0;
  while (p < text.size()) {
    const size_t nl = text.find('\n', p);
    const std::string line = text.substr(p, nl - p);
    std::vector<std::string> fields(1);
    for (char c : line)
      if (c == ',') fields.emplace_back();
      else fields.back() += c;
    lines.push_back(fields);
    p = nl == std::string::npos ? text.size() : nl + 1;
  }
  return lines;
}

}  // namespace

TEST(Sweep, ParamsAndWhatEachRunEstimates) {
  shadow::ShadowSettings s = benchSettings(shadow::Method::kLam, 32, 1024);
  EXPECT_EQ(runParams(s), "N=32 size=1024");
  EXPECT_EQ(estimatesOf(s), Quantity::kAtt);
  s.weighting = shadow::LamWeighting::kIrradiance;
  EXPECT_EQ(runParams(s), "N=32 size=1024 weighting=irradiance");
  EXPECT_EQ(estimatesOf(s), Quantity::kIrradianceRatio);
  EXPECT_EQ(seriesOf(s), "lam (irradiance)");
  EXPECT_EQ(runParams(benchSettings(shadow::Method::kCbrt, 1, 512, 8)), "K=8");
  EXPECT_EQ(runParams(benchSettings(shadow::Method::kPcss, 1, 256)), "size=256");
  // The weighting means nothing to the other methods.
  shadow::ShadowSettings hard = benchSettings(shadow::Method::kHard);
  hard.weighting = shadow::LamWeighting::kIrradiance;
  EXPECT_EQ(estimatesOf(hard), Quantity::kAtt);
  EXPECT_EQ(paramKnobs("N=64 size=512"),
            (std::vector<std::pair<std::string, std::string>>{{"N", "64"}, {"size", "512"}}));
  EXPECT_TRUE(paramKnobs("").empty());
  // Exactly one run of the full sweep estimates the irradiance ratio: the weighted LAM.
  int irradiance = 0;
  for (const BenchRun& r : benchRuns(false)) {
    EXPECT_EQ(r.params, runParams(r.settings));
    irradiance += estimatesOf(r.settings) == Quantity::kIrradianceRatio;
  }
  EXPECT_EQ(irradiance, 1);
}

TEST(BenchScore, EachRunIsScoredAgainstWhatItEstimates) {
  const BenchRow att = timed("a", 10, 9, 11, 0.05), irr = weighted(20, 18, 22, 0.30, 0.01);
  EXPECT_EQ(scoreError(att), 0.05);
  EXPECT_EQ(scoreError(irr), 0.01);
  EXPECT_STREQ(scoreErrorName(irr), "irr mae");
  // Resolved against the reference's error by the score: 0.01 > 2 x 0.004, 0.001 is not.
  EXPECT_TRUE(isResolved(irr, 0.004));
  EXPECT_FALSE(isResolved(weighted(20, 18, 22, 0.30, 0.001), 0.004));
}

TEST(BenchScore, AnIrradianceRunAccurateInItsQuantityIsOnTheFrontAndPicked) {
  // a: 10 ms, mae 0.05. w: clearly slower (18-22 ms), a large ATT mae (0.30: it does not
  // estimate ATT) but irr_mae 0.01. Scored by what it estimates, w is more accurate than a and
  // not dominated; by ATT it would be (a is faster and 0.05 < 0.30).
  const std::vector<BenchRow> rows = {timed("a", 10, 9, 11, 0.05), weighted(20, 18, 22, 0.30, 0.01)};
  EXPECT_EQ(paretoFront(rows), (std::vector<size_t>{0, 1}));
  EXPECT_EQ(bestWithinBudget(rows, 100.0), 1);
  EXPECT_EQ(bestWithinBudget(rows, 15.0), 0);  // w's 20 ms does not fit
  const std::string md = formatMarkdown(rows, {}, BenchInfo{});
  EXPECT_NE(md.find("- 100 ms: lam N=256 size=512 weighting=irradiance (irr mae 0.0100, 20.0 ms); 5.00x lower error"),
            std::string::npos)
      << md;
}

TEST(BenchScore, AnIrradianceRunWithALowAttErrorOnlyIsNotOnTheFront) {
  // The opposite: w's ATT mae is low (0.01) but its irr_mae, what it estimates, is 0.30. a is
  // clearly faster and more accurate (0.05 < 0.30): w is dominated and never the pick.
  const std::vector<BenchRow> rows = {timed("a", 10, 9, 11, 0.05), weighted(20, 18, 22, 0.01, 0.30)};
  EXPECT_EQ(paretoFront(rows), (std::vector<size_t>{0}));
  EXPECT_EQ(bestWithinBudget(rows, 100.0), 0);
}

TEST(BenchScore, SvgPlotsTheIrradianceRunAtItsIrradianceError) {
  const std::vector<BenchRow> rows = {timed("a", 10, 9, 11, 0.05), weighted(20, 18, 22, 0.30, 0.01)};
  const std::string svg = formatSvgPlot("s", rows);
  // Frame times 9..22 ms span decades 1 to 100 over 480 px from x = 80; the score errors 0.05
  // and 0.01 span 0.01 to 0.1 over 400 px from y = 40 (0.01 at the bottom, y = 440). w's square
  // is 8 px, centred on (80 + log10(20) / 2 x 480, 440).
  char want[96];
  std::snprintf(want, sizeof want, "<rect x=\"%.1f\" y=\"%.1f\"", 80 + std::log10(20.0) / 2 * 480 - 4, 440.0 - 4);
  EXPECT_NE(svg.find(want), std::string::npos) << want << "\n" << svg;
  // a's, at 0.05: 440 - (log10(0.05) + 2) x 400.
  std::snprintf(want, sizeof want, "<rect x=\"%.1f\" y=\"%.1f\"", 80 + 1.0 / 2 * 480 - 4,
                440 - (std::log10(0.05) + 2) * 400 - 4);
  EXPECT_NE(svg.find(want), std::string::npos) << want;
  // It says what it is scored against: tooltip, legend, axis.
  EXPECT_NE(svg.find("irr mae 0.0100 against the irradiance ratio"), std::string::npos);
  EXPECT_NE(svg.find("mae 0.0500 against ATT"), std::string::npos);
  EXPECT_EQ(countOf(svg, "class=\"scored-against\""), 1u);
  EXPECT_NE(svg.find(">error against the irradiance ratio</text>"), std::string::npos);
  EXPECT_NE(svg.find("irr mae vs irradiance ratio"), std::string::npos);
  EXPECT_EQ(countOf(svg, "<circle"), 2u);  // both on the front
}

TEST(BenchReport, CsvNamesWhatEachRunEstimatesAndReadsBack) {
  BenchRow a = timed("N=64 size=512", 8.0, 7.0, 9.5, 6.25, 12.0, 0.01);
  a.precomputeMsMin = 3.5;
  a.err.irrMae = 0.02;
  a.refMae = 0.004;
  a.resolved = true;
  BenchRow w = weighted(20, 18, 22, 0.30, 0.0125);
  w.resolved = false;
  const std::string csv = formatCsv({a, w});
  const std::vector<std::vector<std::string>> lines = splitCsv(csv);
  ASSERT_EQ(lines.size(), 3u);
  const std::vector<std::string>& header = lines[0];
  // The new columns come last; the old ones keep their places (scene first, diff before them).
  ASSERT_GE(header.size(), 3u);
  EXPECT_EQ(header[0], "scene");
  EXPECT_EQ(header[header.size() - 7], "diff");
  EXPECT_EQ(header[header.size() - 6], "series");
  EXPECT_EQ(header[header.size() - 5], "estimates");
  EXPECT_EQ(header.back(), "precompute_ms_max");
  EXPECT_EQ(lines[1][header.size() - 5], "att");
  EXPECT_EQ(lines[2][header.size() - 5], "irradiance_ratio");
  EXPECT_EQ(lines[2][header.size() - 6], "lam (irradiance)");
  // Read back by column name: what was written, as printed.
  const std::vector<BenchRow> back = rowsFromCsv(header, {lines[1], lines[2]});
  ASSERT_EQ(back.size(), 2u);
  EXPECT_EQ(back[0].params, "N=64 size=512");
  EXPECT_EQ(back[0].estimates, Quantity::kAtt);
  EXPECT_EQ(back[0].frameMsQ3, 9.5);
  EXPECT_EQ(back[0].frameMsMin, 6.25);
  EXPECT_EQ(back[0].frameMsMax, 12.0);
  EXPECT_EQ(back[0].precomputeMsMin, 3.5);
  EXPECT_TRUE(std::isnan(back[0].precomputeMsMax));  // not measured: written "nan", read back NaN
  EXPECT_TRUE(std::isnan(back[1].frameMsMin));
  EXPECT_EQ(back[0].err.irrMae, 0.02);
  EXPECT_EQ(back[0].refMae, 0.004);
  EXPECT_TRUE(back[0].resolved);
  EXPECT_EQ(back[1].series, "lam (irradiance)");
  EXPECT_EQ(back[1].estimates, Quantity::kIrradianceRatio);
  EXPECT_EQ(scoreError(back[1]), 0.0125);
  EXPECT_FALSE(back[1].resolved);
  // An older file without the new columns: series is the method, estimates ATT; missing
  // quartiles are not measured.
  const std::vector<BenchRow> old = rowsFromCsv({"method", "params", "frame_ms", "mae"}, {{"lam", "N=4", "3", "0.5"}});
  ASSERT_EQ(old.size(), 1u);
  EXPECT_EQ(old[0].series, "lam");
  EXPECT_EQ(old[0].estimates, Quantity::kAtt);
  EXPECT_EQ(old[0].frameMs, 3.0);
  EXPECT_TRUE(std::isnan(old[0].frameMsQ1));
}
