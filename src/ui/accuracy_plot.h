// The accuracy panel's plot as geometry, GL-free: bench rows -> log-log points, bars, front, marker.
//
// The previewer's "Accuracy vs time" panel draws `penumbra bench --quick`'s results.csv as the
// bench's SVG does (score error against frame time, log-log, each run's frame min-max bar, the
// Pareto front), plus a marker where the current settings sit: their live frame time across,
// their error up (the bench's row for the same method and params, or an estimate from the
// same series). Everything here is plain numbers in pixels; bench_panel.cpp draws it.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "bench/bench_report.h"
#include "shadow/settings.h"
#include "ui/bench_job.h"

namespace penumbra::ui {

// The plot's area in window pixels: x right, y down.
struct PlotRect {
  float x = 0.0f, y = 0.0f, w = 1.0f, h = 1.0f;
};

// A log-log mapping of [10^x.lo, 10^x.hi] ms across and [10^y.lo, 10^y.hi] error up onto a
// PlotRect: every decade the same length. Non-positive values sit on the lower edge; values
// outside are clamped to the edges.
struct LogLogMap {
  bench::Decades x, y;
  PlotRect rect;
  float px(double frameMs) const;
  float py(double error) const;
};

// A decade's grid line: its position along its axis (pixels) and label ("10", "0.01").
struct PlotTick {
  float pos = 0.0f;
  std::string label;
};

// One bench row drawn: its point at (median frame_ms, score error) and its frame range's bar
// (bench::frameRange: fastest to slowest repetition; barLo..barHi across, at y; hasBar false
// without a measured spread).
struct PlotPoint {
  size_t row = 0;  // index into AccuracyPlot::rows
  float x = 0.0f, y = 0.0f;
  float barLo = 0.0f, barHi = 0.0f;
  bool hasBar = false;
  uint32_t rgb = 0;  // its series' colour, 0xRRGGBB (bench::seriesColourRgb)
  bool front = false;
};

// The marker's budget line: this much more frame time than the current settings take, ms.
inline constexpr double kMoreMs = 10.0;

// The settings the previewer renders with, and how fast it draws them now.
struct CurrentRun {
  shadow::ShadowSettings settings;  // method and knobs as light 0's plan runs them (N, size)
  double liveFrameMs = 0.0;         // median interval of recent frames that drew the view; 0: none yet
  int liveFrames = 0;               // how many
};

// The current settings' error from the bench's rows: the row of the same series and params when
// the bench ran it (measured), else a log-log interpolation between the two rows of the series
// nearest along one knob (N, then size, then K) with the other knobs equal (extrapolated when
// the knob lies outside them). found false when neither exists.
struct ErrorEstimate {
  bool found = false;
  bool measured = false;      // a bench row has these settings: `lower` is it
  bool extrapolated = false;  // outside the measured rows' range of `knob`
  double error = 0.0;         // the score error (bench::scoreError)
  double frameMs = 0.0;       // the bench's frame time there (measured or estimated alike)
  std::string knob;           // the knob interpolated in ("N"), empty when measured
  int lower = -1, upper = -1; // rows used: the measured row, or the two interpolated between
};
ErrorEstimate estimateError(const std::vector<bench::BenchRow>& rows, const shadow::ShadowSettings& s);

// The marker for the current settings: at (live frame time, or the bench's frame time when no
// frame has been drawn at them yet; estimated error). nearest: the measured row closest to it on
// the plot, among its series' rows (any row when the series has none), -1 when no rows.
struct SettingsMarker {
  bool shown = false;        // an error was found; else `label` says why not
  float x = 0.0f, y = 0.0f;
  double frameMs = 0.0, error = 0.0;
  bool liveTime = false;     // x is the live frame time
  ErrorEstimate estimate;
  int nearest = -1;          // index into AccuracyPlot::rows
  // Where kMoreMs more per frame would reach: x of frameMs + kMoreMs ("what does 10 more ms
  // buy": the front's points left of it).
  float moreX = 0.0f;
  std::string label;         // one line: the run, its error and where each number comes from
};

// Everything the panel draws. rows: the CSV's, read by column name (bench::rowsFromCsv).
struct AccuracyPlot {
  std::vector<bench::BenchRow> rows;
  LogLogMap map;
  std::vector<PlotTick> xTicks, yTicks;
  std::vector<PlotPoint> points;          // one per row, in the rows' order
  std::vector<size_t> front;              // bench::paretoFront(rows): indices, by frame time
  std::vector<std::array<float, 2>> frontLine;  // its step line: right, then down, to the edge
  std::vector<std::string> series;        // in order of first appearance (bench::seriesOrder)
  std::vector<std::string> seriesLabels;  // "lam (irradiance): error against the irradiance ratio"
  SettingsMarker marker;
};

// Lays the plot out in `rect`; `current` may be null (no marker). The axes cover every row's
// frame q1..q3 and score error, and the marker with its budget line.
AccuracyPlot layoutAccuracyPlot(const std::vector<bench::BenchRow>& rows, const PlotRect& rect,
                                const CurrentRun* current);
// The same from a results.csv table.
AccuracyPlot layoutAccuracyPlot(const CsvTable& csv, const PlotRect& rect, const CurrentRun* current);

// The row whose point is within `radius` pixels of (x, y), the nearest; -1 if none. Its tooltip
// is bench::describeRun's, as in the SVG.
int pointAt(const AccuracyPlot& plot, float x, float y, float radius);

}  // namespace penumbra::ui
