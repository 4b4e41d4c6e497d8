// Writers of `penumbra bench`'s tables and plot: CSV, Markdown and a hand-written SVG.
#include "bench/bench_report.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <sstream>
#include <tuple>

#include "core/atomic_file.h"
#include "core/error.h"
#include "core/text.h"

namespace penumbra::bench {

namespace {

std::string printf1(const char* fmt, double v) {
  char buf[64];
  std::snprintf(buf, sizeof buf, fmt, v);
  return buf;
}

// Milliseconds with about three significant digits, never in exponent form.
std::string fmtMs(double ms) {
  double a = std::abs(ms);
  return printf1(a >= 100 ? "%.0f" : a >= 10 ? "%.1f" : a >= 1 ? "%.2f" : "%.3f", ms);
}

std::string fmtErr(double e) { return printf1("%.4f", e); }

// Whether a range's two ends were measured (kNoQuartile is NaN).
bool measured(double lo, double hi) { return std::isfinite(lo) && std::isfinite(hi); }

// "8.12-9.40": a range in ms (quartiles or extremes), or "n/a" when it was not measured.
std::string fmtRange(double lo, double hi) { return measured(lo, hi) ? fmtMs(lo) + "-" + fmtMs(hi) : "n/a"; }

// "11.0-14.0 (10.2-15.1)": quartiles, then extremes where measured.
std::string fmtSpread(double q1, double q3, double lo, double hi) {
  const std::string quartiles = fmtRange(q1, q3);
  return measured(lo, hi) ? quartiles + " (" + fmtRange(lo, hi) + ")" : quartiles;
}

// "12.3x", or "n/a" when the denominator was not measured.
std::string fmtRatio(double num, double den, const char* suffix = "x") {
  if (!(den > 0.0) || !std::isfinite(num / den)) return "n/a";
  double r = num / den;
  return printf1(r >= 100 ? "%.0f" : r >= 10 ? "%.1f" : "%.2f", r) + suffix;
}

std::string csvField(const std::string& s) {
  if (s.find_first_of(",\"\n") == std::string::npos) return s;
  std::string q = "\"";
  for (char c : s) q += c == '"' ? std::string("\"\"") : std::string(1, c);
  return q + "\"";
}

std::vector<BenchRow> rowsOf(const std::vector<BenchRow>& rows, const std::string& scene) {
  std::vector<BenchRow> out;
  for (const BenchRow& r : rows)
    if (r.scene == scene) out.push_back(r);
  return out;
}

std::vector<std::string> scenesOf(const std::vector<BenchRow>& rows) {
  std::vector<std::string> out;
  for (const BenchRow& r : rows)
    if (std::find(out.begin(), out.end(), r.scene) == out.end()) out.push_back(r.scene);
  return out;
}

std::string runName(const BenchRow& r) { return r.method + " " + r.params; }

}  // namespace

const char* scoreErrorName(const BenchRow& r) { return r.estimates == Quantity::kIrradianceRatio ? "irr mae" : "mae"; }
const char* scoreAgainst(const BenchRow& r) {
  return r.estimates == Quantity::kIrradianceRatio ? "the irradiance ratio" : "ATT";
}

std::string describeRun(const BenchRow& r) {
  return runName(r) + ": " + fmtMs(r.frameMs) + " ms (q1-q3 " + fmtRange(r.frameMsQ1, r.frameMsQ3) + ", min-max " +
         fmtRange(r.frameMsMin, r.frameMsMax) + "), " +
         scoreErrorName(r) + " " + fmtErr(scoreError(r)) + " against " + scoreAgainst(r);
}

std::string csvNumber(double v) { return printf1("%.6g", v); }
double asPrinted(double v) { return std::strtod(csvNumber(v).c_str(), nullptr); }

namespace {

// The range of a median: [lo, hi] where both are measured, else [q1, q3], else the median alone.
MsRange rangeOf(double median, double lo, double hi, double q1, double q3) {
  const double m = asPrinted(median);
  if (measured(lo, hi)) return {std::min(asPrinted(lo), m), std::max(asPrinted(hi), m)};
  if (measured(q1, q3)) return {std::min(asPrinted(q1), m), std::max(asPrinted(q3), m)};
  return {m, m};
}

}  // namespace

MsRange frameRange(const BenchRow& r) {
  return rangeOf(r.frameMs, r.frameMsMin, r.frameMsMax, r.frameMsQ1, r.frameMsQ3);
}
bool hasFrameSpread(const BenchRow& r) {
  return measured(r.frameMsMin, r.frameMsMax) || measured(r.frameMsQ1, r.frameMsQ3);
}

bool clearlyFaster(const BenchRow& a, const BenchRow& b) { return frameRange(a).hi < frameRange(b).lo; }
bool tieWithinNoise(const BenchRow& a, const BenchRow& b) { return !clearlyFaster(a, b) && !clearlyFaster(b, a); }

std::vector<size_t> paretoFront(const std::vector<BenchRow>& rows) {
  std::vector<size_t> front;
  for (size_t i = 0; i < rows.size(); ++i) {
    const double ei = asPrinted(scoreError(rows[i]));
    bool dominated = false;
    for (size_t j = 0; j < rows.size() && !dominated; ++j) {
      const double ej = asPrinted(scoreError(rows[j]));
      dominated = j != i && ej <= ei && !clearlyFaster(rows[i], rows[j]) &&
                  (clearlyFaster(rows[j], rows[i]) || ej < ei);
    }
    if (!dominated) front.push_back(i);
  }
  std::sort(front.begin(), front.end(), [&](size_t a, size_t b) {
    double ta = asPrinted(rows[a].frameMs), tb = asPrinted(rows[b].frameMs);
    return ta != tb ? ta < tb : asPrinted(scoreError(rows[a])) < asPrinted(scoreError(rows[b]));
  });
  return front;
}

namespace {

// Unresolved rows score as the reference's error itself: no better than each other.
double budgetScore(const BenchRow& r) { return r.resolved ? scoreError(r) : kResolvedFactor * r.refMae; }

}  // namespace

int bestWithinBudget(const std::vector<BenchRow>& rows, double budgetMs) {
  int best = -1;
  for (size_t i = 0; i < rows.size(); ++i) {
    if (rows[i].frameMs > budgetMs) continue;
    const double si = budgetScore(rows[i]);
    if (best < 0 || si < budgetScore(rows[best]) ||
        (si == budgetScore(rows[best]) && rows[i].frameMs < rows[best].frameMs))
      best = static_cast<int>(i);
  }
  return best;
}

std::vector<size_t> tiesWithinBudget(const std::vector<BenchRow>& rows, double budgetMs, int best) {
  std::vector<size_t> ties;
  if (best < 0) return ties;
  const BenchRow& b = rows[static_cast<size_t>(best)];
  for (size_t i = 0; i < rows.size(); ++i)
    if (static_cast<int>(i) != best && rows[i].frameMs <= budgetMs && budgetScore(rows[i]) == budgetScore(b) &&
        tieWithinNoise(rows[i], b))
      ties.push_back(i);
  return ties;
}

std::string formatCsv(const std::vector<BenchRow>& rows) {
  std::ostringstream o;
  o << "scene,method,params,samples,width,height,frames,repetitions,precompute_ms,precompute_ms_q1,"
       "precompute_ms_q3,frame_ms,frame_ms_q1,frame_ms_q3,total_ms,mae,rmse,p99,"
       "penumbra_mae,irr_mae,pixels,penumbra_pixels,layers_mean,ref_mae,resolved,device,clock,diff,series,estimates,"
       "frame_ms_min,frame_ms_max,precompute_ms_min,precompute_ms_max\n";
  for (const BenchRow& r : rows) {
    o << csvField(r.scene) << ',' << csvField(r.method) << ',' << csvField(r.params) << ',' << r.samples << ','
      << r.width << ',' << r.height << ',' << r.frames << ',' << r.repetitions << ',' << csvNumber(r.precomputeMs)
      << ',' << csvNumber(r.precomputeMsQ1) << ',' << csvNumber(r.precomputeMsQ3) << ',' << csvNumber(r.frameMs)
      << ',' << csvNumber(r.frameMsQ1) << ',' << csvNumber(r.frameMsQ3) << ',' << csvNumber(r.totalMs) << ','
      << csvNumber(r.err.mae) << ','
      << csvNumber(r.err.rmse) << ',' << csvNumber(r.err.p99) << ',' << csvNumber(r.err.penumbraMae) << ','
      << csvNumber(r.err.irrMae) << ',' << r.err.pixels << ',' << r.err.penumbraPixels << ','
      << csvNumber(r.layersMean) << ',' << csvNumber(r.refMae) << ',' << (r.resolved ? 1 : 0) << ','
      << csvField(r.device) << ',' << csvField(r.clock) << ','
      << csvField(r.diff) << ',' << csvField(r.series) << ',' << quantityName(r.estimates) << ','
      << csvNumber(r.frameMsMin) << ',' << csvNumber(r.frameMsMax) << ',' << csvNumber(r.precomputeMsMin) << ','
      << csvNumber(r.precomputeMsMax) << '\n';
  }
  return o.str();
}

std::vector<BenchRow> rowsFromCsv(const std::vector<std::string>& header,
                                  const std::vector<std::vector<std::string>>& rows) {
  std::vector<BenchRow> out;
  for (const std::vector<std::string>& fields : rows) {
    auto has = [&](const char* name) { return std::find(header.begin(), header.end(), name) != header.end(); };
    auto text = [&](const char* name) -> std::string {
      const size_t i = std::find(header.begin(), header.end(), name) - header.begin();
      return i < fields.size() ? fields[i] : std::string();
    };
    // A number column: as printed; `missing` when the file has no such column or field.
    auto number = [&](const char* name, double missing) {
      const std::string t = text(name);
      return t.empty() ? missing : std::strtod(t.c_str(), nullptr);
    };
    auto integer = [&](const char* name, int missing) { return static_cast<int>(number(name, missing)); };
    BenchRow r;
    r.scene = text("scene");
    r.method = text("method");
    r.params = text("params");
    r.series = has("series") ? text("series") : r.method;
    r.estimates = parseQuantity(text("estimates"));
    r.samples = integer("samples", 0);
    r.width = integer("width", 0);
    r.height = integer("height", 0);
    r.frames = integer("frames", 0);
    r.repetitions = integer("repetitions", 1);
    r.precomputeMs = number("precompute_ms", 0.0);
    r.precomputeMsQ1 = number("precompute_ms_q1", kNoQuartile);
    r.precomputeMsQ3 = number("precompute_ms_q3", kNoQuartile);
    r.frameMs = number("frame_ms", 0.0);
    r.frameMsQ1 = number("frame_ms_q1", kNoQuartile);
    r.frameMsQ3 = number("frame_ms_q3", kNoQuartile);
    r.frameMsMin = number("frame_ms_min", kNoQuartile);
    r.frameMsMax = number("frame_ms_max", kNoQuartile);
    r.precomputeMsMin = number("precompute_ms_min", kNoQuartile);
    r.precomputeMsMax = number("precompute_ms_max", kNoQuartile);
    r.totalMs = number("total_ms", 0.0);
    r.err.mae = number("mae", 0.0);
    r.err.rmse = number("rmse", 0.0);
    r.err.p99 = number("p99", 0.0);
    r.err.penumbraMae = number("penumbra_mae", 0.0);
    r.err.irrMae = number("irr_mae", 0.0);
    r.err.pixels = static_cast<int64_t>(number("pixels", 0.0));
    r.err.penumbraPixels = static_cast<int64_t>(number("penumbra_pixels", 0.0));
    r.layersMean = number("layers_mean", 0.0);
    r.refMae = number("ref_mae", 0.0);
    r.resolved = text("resolved") != "0";
    r.device = text("device");
    r.clock = text("clock");
    r.diff = text("diff");
    out.push_back(std::move(r));
  }
  return out;
}

std::string formatRatios(const std::vector<SpeedRatios>& ratios, const BenchInfo& info) {
  std::ostringstream o;
  for (const SpeedRatios& s : ratios) {
    o << "## Speed ratios: " << s.scene << "\n\n"
      << "Measured side by side at " << s.width << "x" << s.height << ", LAM " << s.lamSize << " x " << s.lamSize
      << ", median of " << s.frames << " frames after a warm-up"
      << (s.repetitions > 1 ? ", then the median over " + std::to_string(s.repetitions) +
                                  " repetitions interleaved with the runs'"
                            : std::string(", in the runs' first repetition only"))
      << "; device: " << info.device
      << "; clock: " << info.clock << ".\n\n"
      << "| measure | value | detail |\n| --- | --- | --- |\n";
    o << "| shadowless frame / the pipeline's floor | " << fmtRatio(s.noneFrameMs, s.floorFrameMs) << " | "
      << fmtMs(s.noneFrameMs) << " ms (method none) / " << fmtMs(s.floorFrameMs)
      << " ms (the same targets and draws, constant fragment shaders) |\n";
    o << "| LAM frame / shadowless frame | " << fmtRatio(s.lamFrameMs64, s.noneFrameMs) << " | "
      << fmtMs(s.lamFrameMs64) << " ms (N=64) / " << fmtMs(s.noneFrameMs) << " ms (method none) |\n";
    o << "| accum frame / LAM frame, N=64 | " << fmtRatio(s.accumFrameMs64, s.lamFrameMs64) << " | "
      << fmtMs(s.accumFrameMs64) << " ms / " << fmtMs(s.lamFrameMs64) << " ms |\n";
    o << "| accum frame / LAM frame, N=256 | " << fmtRatio(s.accumFrameMs256, s.lamFrameMs256) << " | "
      << fmtMs(s.accumFrameMs256) << " ms / " << fmtMs(s.lamFrameMs256) << " ms |\n";
    struct Pre { int n; double total, views, merge; };
    for (const Pre& p : {Pre{64, s.lamPrecomputeMs64, s.lamViewsMs64, s.lamMergeMs64},
                         Pre{256, s.lamPrecomputeMs256, s.lamViewsMs256, s.lamMergeMs256}})
      o << "| LAM precompute / (N x one depth view), N=" << p.n << " | " << fmtRatio(p.total, p.n * s.depthViewMs, "")
        << " | " << fmtMs(p.total) << " ms / (" << p.n << " x " << fmtMs(s.depthViewMs) << " ms); of it views "
        << fmtMs(p.views) << " ms, peel + votes " << fmtMs(p.merge) << " ms |\n";
    for (auto [n, pre, paperS] :
         {std::tuple{64, s.lamPrecomputeMs64, 7.7}, std::tuple{256, s.lamPrecomputeMs256, 29.4}})
      o << "| LAM precompute, N=" << n << " | " << fmtMs(pre) << " ms | paper (2000): " << printf1("%.1f", paperS)
        << " s; " << fmtRatio(paperS * 1000.0, pre) << " faster |\n";
    o << "| LAM display | " << (s.lamFrameMs64 > 0 ? printf1("%.0f", 1000.0 / s.lamFrameMs64) : "n/a")
      << " fps | " << fmtMs(s.lamFrameMs64) << " ms per frame at " << s.width << "x" << s.height
      << "; paper (2000): 5-10 fps |\n\n";
  }
  return o.str();
}

std::string formatMarkdown(const std::vector<BenchRow>& rows, const std::vector<SpeedRatios>& ratios,
                           const BenchInfo& info) {
  std::ostringstream o;
  o << "# penumbra bench\n\n"
    << "Device: " << info.device << "; clock: " << info.clock << ". Images " << info.width << "x"
    << info.height << "; every run timed in " << info.repetitions << " repetitions, interleaved (repetition 1 of "
    << "every run, then 2, ...): times are the medians over them, with their quartiles (q1-q3) and extremes "
    << "(min-max, the fastest and slowest repetition); a GPU repetition's frame is the median of " << info.frames
    << " frames after a warm-up, a CPU method's the tracing time. A run is called faster than another only when "
    << "every one of its repetitions is faster than every one of the other's (its frame min-max lies wholly "
    << "below the other's); overlapping ranges are a tie within noise. Errors in ATT units over covered pixels against the "
    << "reference, " << info.reference
    << "; irr mae against its irradiance ratio. Penumbra: reference ATT in (" << kPenumbraLow << ", "
    << kPenumbraHigh << "). Runs are ranked (Pareto front, best per budget) by the error against what they "
    << "estimate: mae for ATT, irr mae for the irradiance-weighted runs (lam (irradiance)), which estimate "
    << "the irradiance ratio.\n\n";
  for (const std::string& scene : scenesOf(rows)) {
    std::vector<BenchRow> sr = rowsOf(rows, scene);
    std::stable_sort(sr.begin(), sr.end(), [](const BenchRow& a, const BenchRow& b) { return a.frameMs < b.frameMs; });
    o << "## " << scene << "\n\n";
    for (const auto& [name, ms] : info.referenceMs)
      if (name == scene) o << "Reference: " << info.reference << ", traced in " << fmtMs(ms) << " ms.";
    for (const auto& [name, note] : info.referenceNote)
      if (name == scene) o << " For this scene's light it traced " << note << ".";
    for (const auto& [name, e] : info.referenceError)
      if (name == scene)
        o << " Its own error, estimated from a second reference with independent jitter: mae " << fmtErr(e)
          << "; runs within " << printf1("%.0f", kResolvedFactor) << "x of it are marked \"within reference error\" "
          << "and not ranked against each other.";
    o << "\n\n";
    o
      << "| method | params | frame ms | frame q1-q3 (min-max) | precompute ms | precompute q1-q3 (min-max) | total ms | mae | rmse | "
         "p99 | penumbra mae | irr mae |\n"
      << "| --- | --- | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: | ---: |\n";
    for (const BenchRow& r : sr) {
      // The score error's cell says when it is within the reference's error.
      const char* unresolved = r.resolved ? "" : " (within reference error)";
      const bool irr = r.estimates == Quantity::kIrradianceRatio;
      o << "| " << r.method << " | " << r.params << " | " << fmtMs(r.frameMs) << " | "
        << fmtSpread(r.frameMsQ1, r.frameMsQ3, r.frameMsMin, r.frameMsMax) << " | " << fmtMs(r.precomputeMs) << " | "
        << fmtSpread(r.precomputeMsQ1, r.precomputeMsQ3, r.precomputeMsMin, r.precomputeMsMax) << " | "
        << fmtMs(r.totalMs) << " | " << fmtErr(r.err.mae)
        << (irr ? "" : unresolved) << " | " << fmtErr(r.err.rmse) << " | " << fmtErr(r.err.p99) << " | "
        << fmtErr(r.err.penumbraMae) << " | " << fmtErr(r.err.irrMae) << (irr ? unresolved : "") << " |\n";
    }
    o << "\nBest method per frame budget (lowest error against what it estimates whose median frame fits; runs "
         "of equal error, or both within the reference error, whose frame min-max overlap are a tie within "
         "noise):\n\n";
    int previous = -1;
    double previousBudget = 0.0;
    for (double budget : kFrameBudgetsMs) {
      int b = bestWithinBudget(sr, budget);
      o << "- " << fmtMs(budget) << " ms: ";
      if (b < 0) {
        o << "nothing fits\n";
        continue;
      }
      const BenchRow& r = sr[b];
      o << runName(r) << " (" << scoreErrorName(r) << " " << fmtErr(scoreError(r))
        << (r.resolved ? "" : ", within reference error") << ", " << fmtMs(r.frameMs) << " ms)";
      const std::vector<size_t> ties = tiesWithinBudget(sr, budget, b);
      if (!ties.empty()) {
        o << "; a tie within noise with";
        for (size_t k = 0; k < ties.size(); ++k) o << (k ? ", " : " ") << runName(sr[ties[k]]);
        o << " (frame min-max overlap)";
      }
      if (hasFrameSpread(r) && frameRange(r).hi > budget)
        o << "; fits within noise only: its frame range reaches " << fmtMs(frameRange(r).hi) << " ms";
      if (previous >= 0 && previous != b && !r.resolved && !sr[previous].resolved)
        o << "; as accurate as the reference can tell, like the " << fmtMs(previousBudget) << " ms pick";
      else if (previous >= 0 && previous != b)
        o << "; " << fmtRatio(scoreError(sr[previous]), scoreError(r)) << " lower error than the "
          << fmtMs(previousBudget) << " ms pick";
      else if (previous == b)
        o << "; no gain over the " << fmtMs(previousBudget) << " ms pick";
      o << "\n";
      previous = b;
      previousBudget = budget;
    }
    o << "\nPlot: plot_" << scene << ".svg\n\n";
  }
  o << formatRatios(ratios, info);
  return o.str();
}

Decades decadesCovering(const std::vector<double>& values) {
  double lo = INFINITY, hi = -INFINITY;
  for (double v : values)
    if (v > 0.0 && std::isfinite(v)) lo = std::min(lo, v), hi = std::max(hi, v);
  if (!std::isfinite(lo)) return {0, 1};
  const int a = static_cast<int>(std::floor(std::log10(lo))), b = static_cast<int>(std::ceil(std::log10(hi)));
  return {a, std::max(b, a + 1)};
}

std::string decadeLabel(int k) {
  if (k >= 0 && k <= 6) return printf1("%.0f", std::pow(10.0, k));
  if (k < 0 && k >= -4) return printf1(("%." + std::to_string(-k) + "f").c_str(), std::pow(10.0, k));
  return "1e" + std::to_string(k);
}

uint32_t seriesColourRgb(size_t i) {
  static const uint32_t palette[] = {0x1f77b4, 0xff7f0e, 0x2ca02c, 0xd62728, 0x9467bd,
                                     0x8c564b, 0xe377c2, 0x7f7f7f, 0xbcbd22, 0x17becf};
  return palette[i % (sizeof palette / sizeof *palette)];
}

std::vector<std::string> seriesOrder(const std::vector<BenchRow>& rows) {
  std::vector<std::string> series;
  for (const BenchRow& r : rows)
    if (std::find(series.begin(), series.end(), r.series) == series.end()) series.push_back(r.series);
  return series;
}

std::string formatSvgPlot(const std::string& scene, const std::vector<BenchRow>& rows) {
  const double W = 760, H = 500, left = 80, right = 200, top = 40, bottom = 60;
  const double pw = W - left - right, ph = H - top - bottom;
  // Decades covering the positive values (the frame ranges included); non-positive
  // ones sit on the lower edge.
  std::vector<double> times, errors;
  for (const BenchRow& r : rows) {
    const MsRange range = frameRange(r);
    times.insert(times.end(), {range.lo, asPrinted(r.frameMs), range.hi});
    errors.push_back(asPrinted(scoreError(r)));
  }
  const bool anyIrradiance = std::any_of(rows.begin(), rows.end(), [](const BenchRow& r) {
    return r.estimates == Quantity::kIrradianceRatio;
  });
  const auto [x0, x1] = decadesCovering(times);
  const auto [y0, y1] = decadesCovering(errors);
  auto px = [&](double v) {
    double l = v > 0.0 ? std::clamp(std::log10(v), double(x0), double(x1)) : x0;
    return left + (l - x0) / (x1 - x0) * pw;
  };
  auto py = [&](double v) {
    double l = v > 0.0 ? std::clamp(std::log10(v), double(y0), double(y1)) : y0;
    return top + ph - (l - y0) / (y1 - y0) * ph;
  };
  auto num = [](double v) { return printf1("%.1f", v); };
  // A row's point: its median frame time and its score error, as printed.
  auto xOf = [&](const BenchRow& r) { return px(asPrinted(r.frameMs)); };
  auto yOf = [&](const BenchRow& r) { return py(asPrinted(scoreError(r))); };
  auto errText = [](const BenchRow& r) {
    return std::string(scoreErrorName(r)) + " " + fmtErr(scoreError(r)) + " against " + scoreAgainst(r);
  };

  std::ostringstream o;
  o << "<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n"
    << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << W << "\" height=\"" << H << "\" viewBox=\"0 0 " << W
    << " " << H << "\" font-family=\"sans-serif\" font-size=\"12\">\n"
    << "<rect x=\"0\" y=\"0\" width=\"" << W << "\" height=\"" << H << "\" fill=\"white\"/>\n"
    << "<text x=\"" << left << "\" y=\"24\" font-size=\"15\">" << xmlEscape(scene)
    << ": error against frame time" << (anyIrradiance ? " (each run against the quantity it estimates)" : "")
    << "</text>\n";
  // Axes and decade ticks with grid lines.
  auto line = [&](double xa, double ya, double xb, double yb) {
    o << "<line x1=\"" << num(xa) << "\" y1=\"" << num(ya) << "\" x2=\"" << num(xb) << "\" y2=\"" << num(yb)
      << "\"/>\n";
  };
  o << "<g stroke=\"#ddd\">\n";
  for (int k = x0; k <= x1; ++k) line(px(std::pow(10.0, k)), top, px(std::pow(10.0, k)), top + ph);
  for (int k = y0; k <= y1; ++k) line(left, py(std::pow(10.0, k)), left + pw, py(std::pow(10.0, k)));
  o << "</g>\n<rect x=\"" << left << "\" y=\"" << top << "\" width=\"" << pw << "\" height=\"" << ph
    << "\" fill=\"none\" stroke=\"black\"/>\n";
  for (int k = x0; k <= x1; ++k)
    o << "<text x=\"" << num(px(std::pow(10.0, k))) << "\" y=\"" << top + ph + 18 << "\" text-anchor=\"middle\">"
      << decadeLabel(k) << "</text>\n";
  for (int k = y0; k <= y1; ++k)
    o << "<text x=\"" << left - 6 << "\" y=\"" << num(py(std::pow(10.0, k)) + 4) << "\" text-anchor=\"end\">"
      << decadeLabel(k) << "</text>\n";
  o << "<text x=\"" << left + pw / 2 << "\" y=\"" << H - 15
    << "\" text-anchor=\"middle\">frame time (ms, log)</text>\n<text transform=\"translate(20 " << top + ph / 2
    << ") rotate(-90)\" text-anchor=\"middle\">"
    << (anyIrradiance ? "error (log): mae vs ATT, irr mae vs irradiance ratio" : "mae (ATT, log)") << "</text>\n";

  // One colour per series, in order of first appearance.
  const std::vector<std::string> series = seriesOrder(rows);
  auto colour = [&](const std::string& s) {
    char hex[8];
    std::snprintf(hex, sizeof hex, "#%06x", seriesColourRgb(std::find(series.begin(), series.end(), s) - series.begin()));
    return std::string(hex);
  };
  // Error bars: the frame range over the repetitions (fastest to slowest, what rankings go by)
  // with end caps, and q1 to q3 drawn thick.
  size_t bars = 0;
  for (const BenchRow& r : rows) {
    if (!hasFrameSpread(r)) continue;
    const MsRange range = frameRange(r);
    const double y = yOf(r), xa = px(range.lo), xb = px(range.hi);
    o << "<g class=\"error-bar\" fill=\"none\" stroke=\"" << colour(r.series) << "\"><title>" << xmlEscape(runName(r))
      << ": frame min-max " << fmtRange(range.lo, range.hi) << " ms, q1-q3 "
      << fmtRange(r.frameMsQ1, r.frameMsQ3) << " ms</title><path stroke-width=\"1\" d=\"M" << num(xa) << " " << num(y)
      << " H" << num(xb) << " M" << num(xa) << " " << num(y - 5) << " V" << num(y + 5) << " M" << num(xb) << " "
      << num(y - 5) << " V" << num(y + 5) << "\"/>";
    if (measured(r.frameMsQ1, r.frameMsQ3))
      o << "<path stroke-width=\"3\" d=\"M" << num(px(std::max(asPrinted(r.frameMsQ1), range.lo))) << " " << num(y)
        << " H" << num(px(std::min(asPrinted(r.frameMsQ3), range.hi))) << "\"/>";
    o << "</g>\n";
    ++bars;
  }
  // Points: squares (circles mark the Pareto front only).
  for (const BenchRow& r : rows)
    o << "<rect x=\"" << num(xOf(r) - 4) << "\" y=\"" << num(yOf(r) - 4) << "\" width=\"8\" height=\"8\" fill=\""
      << colour(r.series) << "\"><title>" << xmlEscape(describeRun(r)) << "</title></rect>\n";
  // The Pareto front: the best error reachable within each frame time, a step line.
  std::vector<size_t> front = paretoFront(rows);
  if (!front.empty()) {
    o << "<path fill=\"none\" stroke=\"black\" stroke-dasharray=\"4 3\" d=\"M";
    for (size_t k = 0; k < front.size(); ++k) {
      const BenchRow& r = rows[front[k]];
      if (k == 0) o << num(xOf(r)) << " " << num(yOf(r));
      else o << " H" << num(xOf(r)) << " V" << num(yOf(r));
    }
    o << " H" << num(left + pw) << "\"/>\n";
    for (size_t i : front)
      o << "<circle cx=\"" << num(xOf(rows[i])) << "\" cy=\"" << num(yOf(rows[i]))
        << "\" r=\"8\" fill=\"none\" stroke=\"black\" stroke-width=\"1.5\"><title>Pareto: "
        << xmlEscape(runName(rows[i])) << ", " << errText(rows[i]) << "</title></circle>\n";
  }
  // Legend.
  double ly = top + 10;
  for (const std::string& s : series) {
    o << "<rect x=\"" << left + pw + 16 << "\" y=\"" << ly << "\" width=\"10\" height=\"10\" fill=\"" << colour(s)
      << "\"/><text x=\"" << left + pw + 32 << "\" y=\"" << ly + 9 << "\">" << xmlEscape(s) << "</text>\n";
    ly += 18;
    // A series scored against something other than ATT says so under its name.
    const auto first = std::find_if(rows.begin(), rows.end(), [&](const BenchRow& r) { return r.series == s; });
    if (first->estimates != Quantity::kAtt) {
      o << "<text class=\"scored-against\" x=\"" << left + pw + 32 << "\" y=\"" << ly + 6
        << "\" font-size=\"10\">error against " << scoreAgainst(*first) << "</text>\n";
      ly += 14;
    }
  }
  o << "<path d=\"M" << left + pw + 16 << " " << ly + 5 << " h10\" stroke=\"black\" stroke-dasharray=\"4 3\"/>"
    << "<text x=\"" << left + pw + 32 << "\" y=\"" << ly + 9 << "\">Pareto front (ringed)</text>\n";
  if (bars > 0)
    o << "<path d=\"M" << left + pw + 16 << " " << ly + 23 << " h10 M" << left + pw + 16 << " " << ly + 19 << " v8 M"
      << left + pw + 26 << " " << ly + 19 << " v8\" stroke=\"black\"/><text x=\"" << left + pw + 32 << "\" y=\""
      << ly + 27 << "\">frame time min-max, q1-q3 thick</text>\n";
  o << "</svg>\n";
  return o.str();
}

void writeTextFile(const std::string& path, const std::string& text) { writeTextAtomically(path, text); }

}  // namespace penumbra::bench
