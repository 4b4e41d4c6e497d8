// The accuracy panel's plot geometry (ui/accuracy_plot.h) against hand-computed positions: the
// log-log mapping, points and bars, the bench's Pareto front, and the current settings' marker
// (on a row the bench ran; interpolated between two measured N; not placed without rows).
#include "ui/accuracy_plot.h"

#include <gtest/gtest.h>

#include <cmath>

#include "bench/bench_report.h"
#include "ui/bench_job.h"

namespace penumbra::ui {
namespace {

using bench::BenchRow;

// The plot area used throughout: 300 x 200 px from (100, 50).
const PlotRect kRect{100.0f, 50.0f, 300.0f, 200.0f};

BenchRow row(const char* method, const char* params, double ms, double q1, double q3, double mae) {
  BenchRow r;
  r.scene = "s";
  r.method = method;
  r.series = method;
  r.params = params;
  r.frameMs = ms;
  r.frameMsQ1 = q1;
  r.frameMsQ3 = q3;
  r.err.mae = mae;
  return r;
}

// Frame times 1..1000 ms (decades 0 to 3: 100 px each across) and score errors 0.001..0.1
// (decades -3 to -1: 100 px each up, 0.1 at the top, y = 50; 0.001 at the bottom, y = 250).
//   0 hard  size=512      1 ms (no quartiles)   mae 0.1
//   1 lam   N=16 size=512 10 ms (5-20)          mae 0.1
//   2 lam   N=64 size=512 100 ms (50-200)       mae 0.001
//   3 lam (irradiance) N=256 size=512 weighting=irradiance, 1000 ms, ATT mae 0.9 but irr_mae 0.01
std::vector<BenchRow> handRows() {
  BenchRow w = row("lam", "N=256 size=512 weighting=irradiance", 1000, bench::kNoQuartile, bench::kNoQuartile, 0.9);
  w.series = "lam (irradiance)";
  w.estimates = bench::Quantity::kIrradianceRatio;
  w.err.irrMae = 0.01;
  return {row("hard", "size=512", 1, bench::kNoQuartile, bench::kNoQuartile, 0.1), row("lam", "N=16 size=512", 10, 5, 20, 0.1),
          row("lam", "N=64 size=512", 100, 50, 200, 0.001), w};
}

shadow::ShadowSettings lamSettings(int n, int size) {
  shadow::ShadowSettings s;
  s.method = shadow::Method::kLam;
  s.lightSamples = n;
  s.lamSize = size;
  return s;
}

TEST(AccuracyPlot, TheMappingIsLogLogWithEqualDecades) {
  const LogLogMap m{{0, 3}, {-3, -1}, kRect};
  // Each decade is 100 px across and 100 px up, wherever it lies.
  EXPECT_FLOAT_EQ(m.px(1.0), 100.0f);
  EXPECT_FLOAT_EQ(m.px(10.0) - m.px(1.0), 100.0f);
  EXPECT_FLOAT_EQ(m.px(1000.0) - m.px(100.0), 100.0f);
  EXPECT_FLOAT_EQ(m.py(0.1), 50.0f);
  EXPECT_FLOAT_EQ(m.py(0.001) - m.py(0.01), 100.0f);
  // sqrt(10) is halfway across its decade (linearly it would be 24% of the way).
  EXPECT_NEAR(m.px(std::sqrt(10.0)), 150.0f, 1e-3);
  // Non-positive at the lower edges, beyond the axes clamped.
  EXPECT_FLOAT_EQ(m.px(0.0), 100.0f);
  EXPECT_FLOAT_EQ(m.py(0.0), 250.0f);
  EXPECT_FLOAT_EQ(m.px(1e6), 400.0f);
}

TEST(AccuracyPlot, PointsAndBarsLandAtTheirTimesAndScoreErrors) {
  const AccuracyPlot p = layoutAccuracyPlot(handRows(), kRect, nullptr);
  EXPECT_EQ(p.map.x.lo, 0);
  EXPECT_EQ(p.map.x.hi, 3);
  EXPECT_EQ(p.map.y.lo, -3);
  EXPECT_EQ(p.map.y.hi, -1);
  ASSERT_EQ(p.xTicks.size(), 4u);
  EXPECT_FLOAT_EQ(p.xTicks[1].pos, 200.0f);
  EXPECT_EQ(p.xTicks[1].label, "10");
  ASSERT_EQ(p.yTicks.size(), 3u);
  EXPECT_FLOAT_EQ(p.yTicks[1].pos, 150.0f);
  EXPECT_EQ(p.yTicks[1].label, "0.01");
  ASSERT_EQ(p.points.size(), 4u);
  // hard: 1 ms, 0.1; no bar.
  EXPECT_FLOAT_EQ(p.points[0].x, 100.0f);
  EXPECT_FLOAT_EQ(p.points[0].y, 50.0f);
  EXPECT_FALSE(p.points[0].hasBar);
  // lam N=16: 10 ms with its bar from 5 to 20 ms: 100 + 100 log10(5) to 100 + 100 log10(20).
  EXPECT_FLOAT_EQ(p.points[1].x, 200.0f);
  EXPECT_TRUE(p.points[1].hasBar);
  EXPECT_NEAR(p.points[1].barLo, 169.897f, 1e-3);
  EXPECT_NEAR(p.points[1].barHi, 230.103f, 1e-3);
  // lam N=64: 100 ms, 0.001 at the bottom.
  EXPECT_FLOAT_EQ(p.points[2].x, 300.0f);
  EXPECT_FLOAT_EQ(p.points[2].y, 250.0f);
  // The irradiance run at its irr_mae (0.01: y = 150), not its ATT mae (0.9 would be above the
  // top), and its series says what it is scored against.
  EXPECT_FLOAT_EQ(p.points[3].x, 400.0f);
  EXPECT_FLOAT_EQ(p.points[3].y, 150.0f);
  ASSERT_EQ(p.seriesLabels.size(), 3u);
  EXPECT_EQ(p.seriesLabels[0], "hard");
  EXPECT_EQ(p.seriesLabels[2], "lam (irradiance): error against the irradiance ratio");
  EXPECT_EQ(p.points[1].rgb, p.points[2].rgb);  // one colour per series
  EXPECT_NE(p.points[1].rgb, p.points[3].rgb);
  // Hovering names the run.
  EXPECT_EQ(pointAt(p, 202.0f, 49.0f, 6.0f), 1);
  EXPECT_EQ(pointAt(p, 150.0f, 150.0f, 6.0f), -1);
}

TEST(AccuracyPlot, TheFrontIsTheBenchsFront) {
  const std::vector<BenchRow> rows = handRows();
  const AccuracyPlot p = layoutAccuracyPlot(rows, kRect, nullptr);
  // hard is clearly faster than lam N=16 at the same error; N=64 is the most accurate; the
  // irradiance run (0.01 at 1000 ms) is slower than N=64 and less accurate.
  EXPECT_EQ(p.front, (std::vector<size_t>{0, 2}));
  EXPECT_EQ(p.front, bench::paretoFront(rows));
  EXPECT_TRUE(p.points[0].front);
  EXPECT_FALSE(p.points[1].front);
  EXPECT_TRUE(p.points[2].front);
  EXPECT_FALSE(p.points[3].front);
  // Its step line: from hard across to N=64's time, down to its error, on to the right edge.
  const std::vector<std::array<float, 2>> line = {{100, 50}, {300, 50}, {300, 250}, {400, 250}};
  EXPECT_EQ(p.frontLine, line);
}

TEST(AccuracyPlot, TheMarkerForSettingsTheBenchRanSitsOnTheirRow) {
  CurrentRun now{lamSettings(64, 512), 0.0, 0};
  AccuracyPlot p = layoutAccuracyPlot(handRows(), kRect, &now);
  ASSERT_TRUE(p.marker.shown);
  EXPECT_TRUE(p.marker.estimate.measured);
  EXPECT_FALSE(p.marker.liveTime);  // no frame drawn yet: the bench's time
  EXPECT_FLOAT_EQ(p.marker.x, 300.0f);
  EXPECT_FLOAT_EQ(p.marker.y, 250.0f);
  EXPECT_EQ(p.marker.nearest, 2);
  EXPECT_NE(p.marker.label.find("measured by the bench"), std::string::npos) << p.marker.label;
  // With a live frame time of 10 ms it moves across to 10 ms, at the same error.
  now.liveFrameMs = 10.0;
  now.liveFrames = 12;
  p = layoutAccuracyPlot(handRows(), kRect, &now);
  EXPECT_TRUE(p.marker.liveTime);
  EXPECT_FLOAT_EQ(p.marker.x, 200.0f);
  EXPECT_FLOAT_EQ(p.marker.y, 250.0f);
  EXPECT_EQ(p.marker.nearest, 2);
  EXPECT_NE(p.marker.label.find("median of 12 frames"), std::string::npos) << p.marker.label;
  EXPECT_NEAR(p.marker.moreX, 100.0f + 100.0f * std::log10(20.0f), 1e-3);  // 10 ms more: 20 ms
  // The irradiance-weighted settings sit on the weighted row, at its irr_mae.
  shadow::ShadowSettings w = lamSettings(256, 512);
  w.weighting = shadow::LamWeighting::kIrradiance;
  CurrentRun weighted{w, 0.0, 0};
  p = layoutAccuracyPlot(handRows(), kRect, &weighted);
  ASSERT_TRUE(p.marker.shown);
  EXPECT_EQ(p.marker.nearest, 3);
  EXPECT_DOUBLE_EQ(p.marker.error, 0.01);
  EXPECT_NE(p.marker.label.find("irr mae 0.0100 against the irradiance ratio"), std::string::npos) << p.marker.label;
}

TEST(AccuracyPlot, BetweenTwoMeasuredNTheEstimateLiesBetweenThem) {
  // N = 32 is halfway from 16 to 64 in log: the estimate is the geometric mean of their errors,
  // sqrt(0.1 x 0.001) = 0.01, and of their times, sqrt(10 x 100) ms.
  CurrentRun now{lamSettings(32, 512), 0.0, 0};
  const AccuracyPlot p = layoutAccuracyPlot(handRows(), kRect, &now);
  const ErrorEstimate& e = p.marker.estimate;
  ASSERT_TRUE(p.marker.shown);
  EXPECT_FALSE(e.measured);
  EXPECT_FALSE(e.extrapolated);
  EXPECT_EQ(e.knob, "N");
  EXPECT_EQ(e.lower, 1);
  EXPECT_EQ(e.upper, 2);
  EXPECT_GT(e.error, 0.001);
  EXPECT_LT(e.error, 0.1);
  EXPECT_NEAR(e.error, 0.01, 1e-12);
  EXPECT_NEAR(e.frameMs, std::sqrt(1000.0), 1e-9);
  EXPECT_NEAR(p.marker.x, 250.0f, 1e-3);  // 100 + 100 x log10(sqrt(1000)) = 100 + 150
  EXPECT_NEAR(p.marker.y, 150.0f, 1e-3);
  EXPECT_NE(p.marker.label.find("estimated: interpolated in N from N=16 size=512 and N=64 size=512"), std::string::npos)
      << p.marker.label;
  // Drawn live at 10 ms it sits right under N=16's point: that is the nearest measured row.
  now.liveFrameMs = 10.0;
  EXPECT_EQ(layoutAccuracyPlot(handRows(), kRect, &now).marker.nearest, 1);
  // Beyond the measured N it is extrapolated along the same line: N = 256 is two steps of 4x
  // past 16, so 0.1 x 0.01^2.
  CurrentRun far{lamSettings(256, 512), 0.0, 0};
  const ErrorEstimate f = layoutAccuracyPlot(handRows(), kRect, &far).marker.estimate;
  EXPECT_TRUE(f.extrapolated);
  EXPECT_NEAR(f.error, 1e-5, 1e-15);
}

TEST(AccuracyPlot, AnotherKnobIsUsedWhenNHasNoNeighbours) {
  // Sizes 256 and 1024 at N = 64; the settings ask for 512, halfway in log: sqrt(0.04 x 0.01).
  const std::vector<BenchRow> rows = {row("lam", "N=64 size=256", 20, 18, 22, 0.04),
                                      row("lam", "N=64 size=1024", 80, 70, 90, 0.01)};
  const ErrorEstimate e = estimateError(rows, lamSettings(64, 512));
  ASSERT_TRUE(e.found);
  EXPECT_EQ(e.knob, "size");
  EXPECT_NEAR(e.error, 0.02, 1e-12);
  EXPECT_NEAR(e.frameMs, 40.0, 1e-9);
  // One accum run is no series to estimate N = 64 from: no marker, and the panel says why.
  shadow::ShadowSettings accum = lamSettings(64, 512);
  accum.method = shadow::Method::kAccum;
  CurrentRun now{accum, 30.0, 5};
  const std::vector<BenchRow> one = {row("accum", "N=16 size=512", 50, 40, 60, 0.02)};
  const AccuracyPlot p = layoutAccuracyPlot(one, kRect, &now);
  EXPECT_FALSE(p.marker.shown);
  EXPECT_NE(p.marker.label.find("the bench ran no accum run"), std::string::npos) << p.marker.label;
}

TEST(AccuracyPlot, ReadsTheCsvByColumnName) {
  // The bench's own CSV, parsed as the panel parses it, lays out as the rows do.
  const std::vector<BenchRow> rows = handRows();
  const CsvTable csv = parseCsv(bench::formatCsv(rows));
  const AccuracyPlot fromCsv = layoutAccuracyPlot(csv, kRect, nullptr);
  ASSERT_EQ(fromCsv.points.size(), 4u);
  EXPECT_FLOAT_EQ(fromCsv.points[3].y, 150.0f);  // estimates = irradiance_ratio: at irr_mae
  EXPECT_NEAR(fromCsv.points[1].barLo, 169.897f, 1e-3);
  // Columns in another order, some missing: found by name.
  const CsvTable shuffled = parseCsv("mae,params,frame_ms,method\n0.1,N=16 size=512,10,lam\n0.001,N=64 size=512,100,lam\n");
  const AccuracyPlot p = layoutAccuracyPlot(shuffled, kRect, nullptr);
  ASSERT_EQ(p.points.size(), 2u);
  EXPECT_EQ(p.rows[1].params, "N=64 size=512");
  EXPECT_EQ(p.rows[1].series, "lam");
  EXPECT_FLOAT_EQ(p.points[1].y - p.points[0].y, 200.0f);  // two decades of error, 100 px each
}

}  // namespace
}  // namespace penumbra::ui
