// The accuracy panel's plot geometry (accuracy_plot.h): the bench's ranking, laid out in pixels.
#include "ui/accuracy_plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <limits>

#include "bench/sweep.h"

namespace penumbra::ui {

using bench::BenchRow;

namespace {

// The fraction of the way from 10^d.lo to 10^d.hi that v lies at, in log; non-positive at 0.
float logFraction(const bench::Decades& d, double v) {
  if (!(v > 0.0)) return 0.0f;
  const double l = std::clamp(std::log10(v), static_cast<double>(d.lo), static_cast<double>(d.hi));
  return static_cast<float>((l - d.lo) / (d.hi - d.lo));
}

// From a at t = 0 to b at t = 1 along a straight line in log-log (t itself a log fraction);
// linear when either is not positive.
double logLerp(double a, double b, double t) {
  if (a > 0.0 && b > 0.0) return std::exp(std::log(a) + t * (std::log(b) - std::log(a)));
  return a + t * (b - a);
}

double number(const std::string& s) { return std::strtod(s.c_str(), nullptr); }

std::string printf1(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// Milliseconds with about three significant digits, never in exponent form.
std::string fmtMs(double ms) { return printf1(ms >= 100.0 ? "%.0f" : "%.3g", ms); }

}  // namespace

float LogLogMap::px(double frameMs) const { return rect.x + logFraction(x, frameMs) * rect.w; }
float LogLogMap::py(double error) const { return rect.y + rect.h - logFraction(y, error) * rect.h; }

ErrorEstimate estimateError(const std::vector<BenchRow>& rows, const shadow::ShadowSettings& s) {
  ErrorEstimate e;
  const std::string series = bench::seriesOf(s), params = bench::runParams(s);
  for (size_t i = 0; i < rows.size(); ++i)
    if (rows[i].series == series && rows[i].params == params) {
      e.found = e.measured = true;
      e.error = bench::scoreError(rows[i]);
      e.frameMs = rows[i].frameMs;
      e.lower = static_cast<int>(i);
      return e;
    }
  const auto want = bench::paramKnobs(params);
  for (size_t k = 0; k < want.size(); ++k) {
    const double v = number(want[k].second);
    if (!(v > 0.0)) continue;  // not a numeric knob (weighting=irradiance)
    // The series' rows that differ from these settings in knob k alone: (its value, row).
    std::vector<std::pair<double, int>> along;
    for (size_t i = 0; i < rows.size(); ++i) {
      if (rows[i].series != series) continue;
      const auto knobs = bench::paramKnobs(rows[i].params);
      bool same = knobs.size() == want.size();
      for (size_t j = 0; same && j < knobs.size(); ++j)
        same = knobs[j].first == want[j].first && (j == k || knobs[j].second == want[j].second);
      if (same && number(knobs[k].second) > 0.0) along.emplace_back(number(knobs[k].second), static_cast<int>(i));
    }
    std::stable_sort(along.begin(), along.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    along.erase(std::unique(along.begin(), along.end(), [](const auto& a, const auto& b) { return a.first == b.first; }),
                along.end());
    if (along.size() < 2) continue;
    // The two around v, or the two at the end it lies beyond.
    size_t b = 1;
    while (b + 1 < along.size() && along[b].first < v) ++b;
    const auto [ka, ia] = along[b - 1];
    const auto [kb, ib] = along[b];
    const double t = (std::log(v) - std::log(ka)) / (std::log(kb) - std::log(ka));
    e.found = true;
    e.extrapolated = v < along.front().first || v > along.back().first;
    e.error = logLerp(bench::scoreError(rows[ia]), bench::scoreError(rows[ib]), t);
    e.frameMs = logLerp(rows[ia].frameMs, rows[ib].frameMs, t);
    e.knob = want[k].first;
    e.lower = ia;
    e.upper = ib;
    return e;
  }
  return e;
}

AccuracyPlot layoutAccuracyPlot(const std::vector<BenchRow>& rows, const PlotRect& rect, const CurrentRun* current) {
  AccuracyPlot p;
  p.rows = rows;
  SettingsMarker& m = p.marker;
  BenchRow now;  // the current settings as a run, for its name and score's name
  if (current) {
    now.method = shadow::methodName(current->settings.method);
    now.params = bench::runParams(current->settings);
    now.series = bench::seriesOf(current->settings);
    now.estimates = bench::estimatesOf(current->settings);
    m.estimate = estimateError(rows, current->settings);
    m.shown = m.estimate.found;
    m.liveTime = current->liveFrameMs > 0.0;
    m.frameMs = m.liveTime ? current->liveFrameMs : m.estimate.frameMs;
    m.error = m.estimate.error;
  }

  // Axes: every row's frame range and score error, and the marker.
  std::vector<double> times, errors;
  for (const BenchRow& r : rows) {
    const bench::MsRange range = bench::frameRange(r);
    times.insert(times.end(), {range.lo, r.frameMs, range.hi});
    errors.push_back(bench::scoreError(r));
  }
  if (m.shown) {
    times.insert(times.end(), {m.frameMs, m.frameMs + kMoreMs});
    errors.push_back(m.error);
  }
  p.map = {bench::decadesCovering(times), bench::decadesCovering(errors), rect};
  for (int k = p.map.x.lo; k <= p.map.x.hi; ++k) p.xTicks.push_back({p.map.px(std::pow(10.0, k)), bench::decadeLabel(k)});
  for (int k = p.map.y.lo; k <= p.map.y.hi; ++k) p.yTicks.push_back({p.map.py(std::pow(10.0, k)), bench::decadeLabel(k)});

  p.series = bench::seriesOrder(rows);
  for (const std::string& s : p.series) {
    const auto first = std::find_if(rows.begin(), rows.end(), [&](const BenchRow& r) { return r.series == s; });
    p.seriesLabels.push_back(first->estimates == bench::Quantity::kAtt
                                 ? s
                                 : s + ": error against " + bench::scoreAgainst(*first));
  }
  for (size_t i = 0; i < rows.size(); ++i) {
    const BenchRow& r = rows[i];
    PlotPoint pt;
    pt.row = i;
    pt.x = p.map.px(r.frameMs);
    pt.y = p.map.py(bench::scoreError(r));
    pt.hasBar = bench::hasFrameSpread(r);
    const bench::MsRange range = bench::frameRange(r);
    pt.barLo = pt.hasBar ? p.map.px(range.lo) : pt.x;
    pt.barHi = pt.hasBar ? p.map.px(range.hi) : pt.x;
    pt.rgb = bench::seriesColourRgb(std::find(p.series.begin(), p.series.end(), r.series) - p.series.begin());
    p.points.push_back(pt);
  }

  // The front, as the bench ranks it, and its step line (the best error within each time).
  p.front = bench::paretoFront(rows);
  for (size_t k = 0; k < p.front.size(); ++k) {
    PlotPoint& pt = p.points[p.front[k]];
    pt.front = true;
    if (k > 0) p.frontLine.push_back({pt.x, p.frontLine.back()[1]});
    p.frontLine.push_back({pt.x, pt.y});
  }
  if (!p.frontLine.empty()) p.frontLine.push_back({rect.x + rect.w, p.frontLine.back()[1]});

  if (!current) return p;
  const std::string run = now.params.empty() ? now.method : now.method + " " + now.params;
  if (!m.shown) {
    m.label = "now: " + run + ": the bench ran no " + now.series + " run to place it by";
  } else {
    m.x = p.map.px(m.frameMs);
    m.y = p.map.py(m.error);
    m.moreX = p.map.px(m.frameMs + kMoreMs);
    // The measured row it sits on, else the nearest on the plot of its series (any row if none).
    const bool seriesHasRows = std::any_of(rows.begin(), rows.end(), [&](const BenchRow& r) { return r.series == now.series; });
    float best = std::numeric_limits<float>::infinity();
    for (size_t i = 0; i < rows.size() && !m.estimate.measured; ++i) {
      if (seriesHasRows && rows[i].series != now.series) continue;
      const float dx = p.points[i].x - m.x, dy = p.points[i].y - m.y, d = dx * dx + dy * dy;
      if (d < best) best = d, m.nearest = static_cast<int>(i);
    }
    if (m.estimate.measured) m.nearest = m.estimate.lower;
    const ErrorEstimate& e = m.estimate;
    std::string source = "measured by the bench";
    if (!e.measured)
      source = std::string(e.extrapolated ? "estimated: extrapolated" : "estimated: interpolated") + " in " + e.knob +
               " from " + rows[e.lower].params + " and " + rows[e.upper].params;
    m.label = "now: " + run + ", " +
              (m.liveTime ? fmtMs(m.frameMs) + " ms live" + " (median of " + std::to_string(current->liveFrames) +
                                " frames)"
                          : fmtMs(m.frameMs) + " ms by the bench" + " (no frame drawn at these settings yet)") +
              "; " + bench::scoreErrorName(now) + printf1(" %.4f", m.error) + " against " + bench::scoreAgainst(now) +
              ", " + source;
  }
  return p;
}

AccuracyPlot layoutAccuracyPlot(const CsvTable& csv, const PlotRect& rect, const CurrentRun* current) {
  return layoutAccuracyPlot(bench::rowsFromCsv(csv.header, csv.rows), rect, current);
}

int pointAt(const AccuracyPlot& plot, float x, float y, float radius) {
  int best = -1;
  float bestD = radius * radius;
  for (const PlotPoint& pt : plot.points) {
    const float dx = pt.x - x, dy = pt.y - y, d = dx * dx + dy * dy;
    if (d <= bestD) bestD = d, best = static_cast<int>(pt.row);
  }
  return best;
}

}  // namespace penumbra::ui
