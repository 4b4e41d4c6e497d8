// `penumbra bench`: the quick run's files checked as a user reads them, and its metrics and
// Pareto front on hand-made inputs.

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <map>
#include <set>
#include <sstream>

#include "bench/bench_metrics.h"
#include "bench/bench_report.h"

namespace fs = std::filesystem;
using namespace penumbra;
using namespace penumbra::bench;

namespace {

fs::path tempDir() {
  fs::path d = fs::temp_directory_path() / ("penumbra_bench_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The shell command that runs build/penumbra with `args` (shell words) from `dir`, without a
// display, its output in dir/stdout<suffix> and dir/stderr<suffix>.
std::string penumbraCommand(const fs::path& dir, const std::string& args, const std::string& suffix = "") {
  return "cd '" + dir.string() + "' && env -u DISPLAY '" PENUMBRA_BINARY_DIR "/penumbra' " + args + " >'" +
         (dir / ("stdout" + suffix)).string() + "' 2>'" + (dir / ("stderr" + suffix)).string() + "'";
}

// Runs build/penumbra with `args` (shell words) from the temp dir, without a display; the exit code.
int runPenumbra(const std::string& args, std::string* err = nullptr) {
  fs::path dir = tempDir();
  int status = std::system(penumbraCommand(dir, args).c_str());
  if (err) *err = slurp(dir / "stderr");
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

// Runs penumbra twice at the same time, with args[0] and args[1] (two processes, so both share
// whatever load the machine has), from the temp dir; both exit codes and stderrs.
struct TwoRuns {
  int rc[2] = {-1, -1};
  std::string err[2];
};
TwoRuns runPenumbraTwiceAtOnce(const std::string (&args)[2]) {
  const fs::path dir = tempDir();
  std::string cmd;
  for (int i = 0; i < 2; ++i) {
    const std::string k = std::to_string(i);
    cmd += "(" + penumbraCommand(dir, args[i], k) + "; echo $? >'" + (dir / ("rc" + k)).string() + "') & ";
  }
  cmd += "wait";
  (void)std::system(cmd.c_str());
  TwoRuns out;
  for (int i = 0; i < 2; ++i) {
    const std::string rc = slurp(dir / ("rc" + std::to_string(i)));
    out.rc[i] = rc.empty() ? -1 : std::atoi(rc.c_str());
    out.err[i] = slurp(dir / ("stderr" + std::to_string(i)));
  }
  return out;
}

// RFC 4180 lines: fields split at commas outside double quotes, "" inside quotes is one ".
std::vector<std::vector<std::string>> parseCsv(const std::string& text) {
  std::vector<std::vector<std::string>> rows(1);
  std::string field;
  bool quoted = false;
  for (size_t i = 0; i < text.size(); ++i) {
    char c = text[i];
    if (quoted) {
      if (c == '"' && i + 1 < text.size() && text[i + 1] == '"') field += '"', ++i;
      else if (c == '"') quoted = false;
      else field += c;
    } else if (c == '"') {
      quoted = true;
    } else if (c == ',') {
      rows.back().push_back(field), field.clear();
    } else if (c == '\n') {
      rows.back().push_back(field), field.clear();
      rows.emplace_back();
    } else {
      field += c;
    }
  }
  if (rows.back().empty()) rows.pop_back();
  return rows;
}

size_t countOf(const std::string& text, const std::string& what) {
  size_t n = 0;
  for (size_t p = text.find(what); p != std::string::npos; p = text.find(what, p + 1)) ++n;
  return n;
}

// The tiny scene (tests/bench/tiny.json): a ground plane, a thin box occluder 1 m up, a 1 m
// square light 3 m up.
fs::path writeTinyScene() { return fs::path(PENUMBRA_SOURCE_DIR) / "tests/bench/tiny.json"; }

// What --quick promises: (method, params) once each.
const std::vector<std::pair<std::string, std::string>> kQuickRuns = {
    {"hard", "size=512"},          {"pcss", "size=512"},          {"lam", "N=16 size=256"},
    {"lam", "N=64 size=256"},      {"lam", "N=16 size=512"},      {"lam", "N=64 size=512"},
    {"accum", "N=16 size=512"},    {"cbrt", "K=8"},               {"raytrace", "K=4"}};

const std::vector<std::string> kNumberColumns = {"precompute_ms", "frame_ms", "total_ms", "mae",
                                                 "rmse", "p99", "penumbra_mae", "irr_mae",
                                                 "frame_ms_q1", "frame_ms_q3", "precompute_ms_q1",
                                                 "precompute_ms_q3", "frame_ms_min", "frame_ms_max",
                                                 "precompute_ms_min", "precompute_ms_max"};

// One quick run's folder, checked as a user reads it: every row there once, finite, inside its
// spread; the markdown, ratios, plot and difference images consistent with the CSV.
void checkQuickRun(const fs::path& out) {
  auto csv = parseCsv(slurp(out / "results.csv"));
  ASSERT_GE(csv.size(), 2u);
  std::map<std::string, size_t> col;
  for (size_t i = 0; i < csv[0].size(); ++i) col[csv[0][i]] = i;
  for (const char* c : {"scene", "method", "params", "precompute_ms", "frame_ms", "total_ms", "mae", "rmse", "p99",
                        "penumbra_mae", "irr_mae", "device", "repetitions", "frame_ms_q1", "frame_ms_q3",
                        "precompute_ms_q1", "precompute_ms_q3", "series", "estimates"})
    ASSERT_TRUE(col.count(c)) << "missing column " << c;
  std::vector<std::vector<std::string>> rows(csv.begin() + 1, csv.end());
  ASSERT_EQ(rows.size(), kQuickRuns.size());

  std::map<std::pair<std::string, std::string>, int> seen;
  std::map<std::pair<std::string, std::string>, double> mae;
  std::vector<bench::BenchRow> parsed;
  for (const auto& r : rows) {
    ASSERT_EQ(r.size(), csv[0].size());
    auto key = std::pair{r[col["method"]], r[col["params"]]};
    ++seen[key];
    std::map<std::string, double> v;
    for (const std::string& c : kNumberColumns) {
      v[c] = std::strtod(r[col[c]].c_str(), nullptr);
      EXPECT_TRUE(std::isfinite(v[c]) && v[c] >= 0.0) << c << " of " << key.first << " " << key.second;
    }
    EXPECT_LE(v["mae"], 1.0);
    EXPECT_LE(v["p99"], 1.0);
    EXPECT_GE(v["rmse"], v["mae"] * (1.0 - 1e-5)) << key.first << " " << key.second;
    EXPECT_FALSE(r[col["device"]].empty());
    // Every run timed in 5 interleaved repetitions: the medians sit inside their quartiles, and
    // those inside the extremes.
    EXPECT_EQ(r[col.at("repetitions")], "5") << key.first << " " << key.second;
    EXPECT_LE(v["frame_ms_min"], v["frame_ms_q1"]) << key.first << " " << key.second;
    EXPECT_LE(v["frame_ms_q3"], v["frame_ms_max"]) << key.first << " " << key.second;
    EXPECT_LE(v["precompute_ms_min"], v["precompute_ms_q1"]) << key.first << " " << key.second;
    EXPECT_LE(v["precompute_ms_q3"], v["precompute_ms_max"]) << key.first << " " << key.second;
    EXPECT_LE(v["frame_ms_q1"], v["frame_ms"]) << key.first << " " << key.second;
    EXPECT_LE(v["frame_ms"], v["frame_ms_q3"]) << key.first << " " << key.second;
    EXPECT_LE(v["precompute_ms_q1"], v["precompute_ms"]) << key.first << " " << key.second;
    EXPECT_LE(v["precompute_ms"], v["precompute_ms_q3"]) << key.first << " " << key.second;
    // No quick run weights its samples by irradiance: every one estimates ATT, in its method's
    // series, and is scored by its mae.
    EXPECT_EQ(r[col.at("estimates")], "att") << key.first << " " << key.second;
    EXPECT_EQ(r[col.at("series")], r[col.at("method")]);
    const double score = r[col.at("estimates")] == "irradiance_ratio" ? v["irr_mae"] : v["mae"];
    // The reference's own error was measured (two independent references differ in the
    // penumbra) and each run is marked resolved exactly when its score is clearly above it.
    const double refMae = std::strtod(r[col.at("ref_mae")].c_str(), nullptr);
    EXPECT_GT(refMae, 0.0);
    EXPECT_LT(refMae, 0.05);
    EXPECT_EQ(r[col.at("resolved")] == "1", score > bench::kResolvedFactor * refMae) << key.first << " " << key.second;
    mae[key] = v["mae"];
    bench::BenchRow b;
    b.frameMs = v["frame_ms"];
    b.frameMsMin = v["frame_ms_min"];
    b.frameMsMax = v["frame_ms_max"];
    b.err.mae = score;  // the error it is ranked by
    parsed.push_back(b);
  }
  for (const auto& k : kQuickRuns) EXPECT_EQ(seen[k], 1) << k.first << " " << k.second;
  // The quick reference (raytrace K=16) is not a row.
  EXPECT_EQ(seen.count(std::pair<std::string, std::string>("raytrace", "K=16")), 0u);
  // Soft shadows beat hard shadows against a soft reference.
  const double hardMae = mae[{"hard", "size=512"}], lamMae = mae[{"lam", "N=64 size=512"}];
  EXPECT_GT(hardMae, lamMae);

  std::string md = slurp(out / "results.md");
  for (const auto& r : rows)
    EXPECT_NE(md.find("| " + r[col["method"]] + " | " + r[col["params"]] + " |"), std::string::npos)
        << r[col["method"]] << " " << r[col["params"]];
  EXPECT_NE(md.find("Best method per frame budget"), std::string::npos);
  const std::string ratios = slurp(out / "ratios.md");
  EXPECT_NE(ratios.find("LAM frame / shadowless frame"), std::string::npos);
  // The pipeline's floor is measured beside the shadowless frame: a ratio, not "n/a".
  const size_t floorRow = ratios.find("| shadowless frame / the pipeline's floor | ");
  ASSERT_NE(floorRow, std::string::npos);
  EXPECT_NE(ratios.compare(floorRow + std::strlen("| shadowless frame / the pipeline's floor | "), 3, "n/a"), 0);

  std::string svg = slurp(out / "plot_tiny.svg");
  EXPECT_NE(svg.find("<svg"), std::string::npos);
  EXPECT_NE(svg.find("</svg>"), std::string::npos);
  // The Pareto front recomputed here from the CSV, by its definition: j dominates i when its
  // score error (mae for an ATT run) is no worse, its frame range (fastest to slowest
  // repetition) is not wholly above i's, and it is either wholly below (clearly faster) or has a
  // lower score. Frame times within each other's noise never decide.
  size_t front = 0;
  for (size_t i = 0; i < parsed.size(); ++i) {
    bool dominated = false;
    for (size_t j = 0; j < parsed.size(); ++j) {
      const bench::BenchRow &a = parsed[i], &b = parsed[j];
      const double ei = a.err.mae, ej = b.err.mae;
      const bool jFaster = b.frameMsMax < a.frameMsMin;
      const bool jSlower = a.frameMsMax < b.frameMsMin;
      dominated |= j != i && ej <= ei && !jSlower && (jFaster || ej < ei);
    }
    front += !dominated;
  }
  EXPECT_GE(front, 1u);
  EXPECT_EQ(countOf(svg, "<circle"), front);
  // Every run's frame time spread is drawn as an error bar.
  EXPECT_EQ(countOf(svg, "class=\"error-bar\""), rows.size());

  for (const auto& r : rows) {
    fs::path png = out / r[col["diff"]];
    std::string bytes = slurp(png);
    EXPECT_EQ(bytes.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8)) << png;
  }
}

// The rows of a results.csv by (method, params), each a column -> field map.
std::map<std::pair<std::string, std::string>, std::map<std::string, std::string>> rowsByRun(const fs::path& csvPath) {
  const auto csv = parseCsv(slurp(csvPath));
  std::map<std::pair<std::string, std::string>, std::map<std::string, std::string>> out;
  if (csv.empty()) return out;
  for (size_t r = 1; r < csv.size(); ++r) {
    std::map<std::string, std::string> fields;
    for (size_t c = 0; c < csv[0].size() && c < csv[r].size(); ++c) fields[csv[0][c]] = csv[r][c];
    out[{fields["method"], fields["params"]}] = fields;
  }
  return out;
}

}  // namespace

// Two quick benches of the same scene, run at the same time: each writes consistent files, and
// they agree per row. The errors are deterministic, so equal to the digit. A time agrees when
// the two runs' ranges (fastest to slowest repetition, what the bench ranks by) overlap: the
// bench's own rule does not call the run faster than itself. For independent repetitions that
// rule parts the same work 2 times in 252 (sweep_report_test measures it), so of the 18 times
// compared here (frame and precompute of 9 runs) 3 or more part by chance 4 times in 10,000;
// that is the limit. It fails where the bench's numbers do not repeat: errors that change
// from run to run, or a noise rule that tells the same work apart more often than chance.
TEST(Bench, TwoQuickRunsAtOnceAreConsistentAndAgreePerRow) {
  const fs::path scene = writeTinyScene(), dir = tempDir();
  const fs::path out[2] = {dir / "out0", dir / "out1"};
  for (const fs::path& o : out) fs::remove_all(o);
  const TwoRuns runs = runPenumbraTwiceAtOnce({"bench --quick --out '" + out[0].string() + "' '" + scene.string() + "'",
                                               "bench --quick --out '" + out[1].string() + "' '" + scene.string() + "'"});
  for (int i = 0; i < 2; ++i) ASSERT_EQ(runs.rc[i], 0) << runs.err[i];
  for (int i = 0; i < 2; ++i) {
    SCOPED_TRACE(out[i].string());
    ASSERT_NO_FATAL_FAILURE(checkQuickRun(out[i]));
  }

  const auto a = rowsByRun(out[0] / "results.csv"), b = rowsByRun(out[1] / "results.csv");
  ASSERT_EQ(a.size(), kQuickRuns.size());
  ASSERT_EQ(b.size(), kQuickRuns.size());
  int parted = 0, compared = 0;
  for (const auto& [run, ra] : a) {
    const std::string name = run.first + " " + run.second;
    ASSERT_TRUE(b.count(run)) << name;
    const auto& rb = b.at(run);
    for (const char* c : {"mae", "rmse", "p99", "penumbra_mae", "irr_mae", "ref_mae", "pixels", "resolved"})
      EXPECT_EQ(ra.at(c), rb.at(c)) << c << " of " << name;
    for (const std::string t : {"frame_ms", "precompute_ms"}) {
      auto num = [&](const std::map<std::string, std::string>& r, const std::string& c) {
        return std::strtod(r.at(c).c_str(), nullptr);
      };
      const double loA = num(ra, t + "_min"), hiA = num(ra, t + "_max"), loB = num(rb, t + "_min"),
                   hiB = num(rb, t + "_max");
      ASSERT_TRUE(std::isfinite(loA) && std::isfinite(hiA) && std::isfinite(loB) && std::isfinite(hiB)) << name;
      EXPECT_LE(loA, num(ra, t + "_q1"));
      EXPECT_GE(hiA, num(ra, t + "_q3"));
      ++compared;
      if (hiA < loB || hiB < loA) {
        ++parted;
        std::printf("parted: %s %s %g-%g against %g-%g ms\n", name.c_str(), t.c_str(), loA, hiA, loB, hiB);
      }
    }
  }
  EXPECT_EQ(compared, 18);
  EXPECT_LE(parted, 2) << "of " << compared << " times, " << parted << " told the same work apart";
  if (!HasFailure()) fs::remove_all(dir);  // kept for a look when something failed
}

TEST(Bench, MissingSceneIsExitTwoWithOneLine) {
  std::string err;
  EXPECT_EQ(runPenumbra("bench --quick --out x /nonexistent/scene.json", &err), 2);
  EXPECT_EQ(std::count(err.begin(), err.end(), '\n'), 1) << err;
  EXPECT_NE(err.find("/nonexistent/scene.json"), std::string::npos) << err;
}

TEST(BenchMetrics, PercentileIsNearestRank) {
  std::vector<double> v;
  for (int i = 1; i <= 100; ++i) v.push_back(i);
  EXPECT_EQ(penumbra::nearestRankPercentile(v, 0.99), 99.0);
  EXPECT_EQ(penumbra::nearestRankPercentile(v, 1.0), 100.0);
  EXPECT_EQ(penumbra::nearestRankPercentile({5.0}, 0.99), 5.0);
  EXPECT_EQ(penumbra::nearestRankPercentile({}, 0.99), 0.0);
}

TEST(BenchMetrics, ErrorsCountOnlyPixelsCoveredInBoth) {
  // 4 pixels: reference ATT 0, 0.5, 1, 0.5 (the last uncovered in the method's image).
  Image ref(4, 1, {"Y", "A"}), irr(4, 1, {"Y", "A"}), m(4, 1, {"Y", "A"});
  const float refV[] = {0.0f, 0.5f, 1.0f, 0.5f}, mV[] = {0.1f, 0.3f, 1.0f, 0.0f};
  for (int x = 0; x < 4; ++x) {
    ref.at(x, 0, 0) = refV[x], ref.at(x, 0, 1) = 1.0f;
    irr.at(x, 0, 0) = refV[x] + 0.1f, irr.at(x, 0, 1) = 1.0f;
    m.at(x, 0, 0) = mV[x], m.at(x, 0, 1) = x < 3 ? 1.0f : 0.0f;
  }
  bench::ErrorMetrics e = bench::computeErrors(m, ref, irr);
  EXPECT_EQ(e.pixels, 3);
  EXPECT_NEAR(e.mae, (0.1 + 0.2 + 0.0) / 3, 1e-6);
  EXPECT_NEAR(e.rmse, std::sqrt((0.01 + 0.04) / 3), 1e-6);
  EXPECT_NEAR(e.p99, 0.2, 1e-6);
  EXPECT_NEAR(e.max, 0.2, 1e-6);
  EXPECT_EQ(e.penumbraPixels, 1);  // only the 0.5 pixel is inside (0.02, 0.98)
  EXPECT_NEAR(e.penumbraMae, 0.2, 1e-6);
  EXPECT_NEAR(e.irrMae, (0.0 + 0.3 + 0.1) / 3, 1e-6);
  const bench::ErrorMetrics noIrr = bench::computeErrors(m, ref);  // the previewer's still error
  EXPECT_EQ(noIrr.pixels, 3);
  EXPECT_EQ(noIrr.mae, e.mae);
  EXPECT_EQ(noIrr.max, e.max);
  EXPECT_EQ(noIrr.irrMae, 0.0);
  Image d = bench::differenceImage(m, ref, 4.0f);
  EXPECT_NEAR(d.at(1, 0, 0), 0.8f, 1e-6);
  EXPECT_EQ(d.at(3, 0, 0), 0.0f);
}

TEST(BenchReport, ParetoFrontAndBudgets) {
  auto row = [](const char* params, double ms, double mae) {
    bench::BenchRow r;
    r.scene = "s";
    r.method = "lam";
    r.series = "lam";
    r.params = params;
    r.frameMs = ms;
    r.err.mae = mae;
    return r;
  };
  // b is dominated by a (slower and worse); d ties c's time with a worse error.
  std::vector<bench::BenchRow> rows = {row("a", 1.0, 0.1), row("b", 2.0, 0.2), row("c", 5.0, 0.01),
                                     row("d", 5.0, 0.05), row("e", 0.5, 0.3)};
  std::vector<size_t> front = bench::paretoFront(rows);
  EXPECT_EQ(front, (std::vector<size_t>{4, 0, 2}));
  EXPECT_EQ(bench::bestWithinBudget(rows, 1.0), 0);
  EXPECT_EQ(bench::bestWithinBudget(rows, 10.0), 2);
  EXPECT_EQ(bench::bestWithinBudget(rows, 0.1), -1);
  std::string svg = bench::formatSvgPlot("s", rows);
  EXPECT_EQ(countOf(svg, "<circle"), 3u);
  std::string csv = bench::formatCsv(rows);
  EXPECT_EQ(countOf(csv, "\n"), rows.size() + 1);
}

TEST(BenchReport, RunsWithinTheReferenceErrorAreNotRanked) {
  // The reference's own error is 0.004: c (0.001) and d (0.006) cannot be told apart from the
  // truth or from each other, so the faster one wins the budget and both are marked.
  auto row = [](const char* params, double ms, double mae) {
    bench::BenchRow r;
    r.scene = "s";
    r.method = "raytrace";
    r.params = params;
    r.frameMs = ms;
    r.err.mae = mae;
    r.refMae = 0.004;
    r.resolved = mae > bench::kResolvedFactor * r.refMae;
    return r;
  };
  std::vector<bench::BenchRow> rows = {row("a", 1.0, 0.05), row("c", 50.0, 0.001), row("d", 20.0, 0.006)};
  EXPECT_TRUE(rows[0].resolved);
  EXPECT_FALSE(rows[1].resolved);
  EXPECT_FALSE(rows[2].resolved);
  EXPECT_EQ(bench::bestWithinBudget(rows, 10.0), 0);
  EXPECT_EQ(bench::bestWithinBudget(rows, 100.0), 2);  // not c: 0.001 vs 0.006 is reference noise
  bench::BenchInfo info;
  info.referenceError = {{"s", 0.004}};
  std::string md = bench::formatMarkdown(rows, {}, info);
  EXPECT_EQ(countOf(md, "(within reference error)"), 2u);
  EXPECT_NE(md.find("Its own error, estimated from a second reference"), std::string::npos);
  std::string csv = bench::formatCsv(rows);
  EXPECT_NE(csv.find("ref_mae,resolved"), std::string::npos);
  // An independent pair of references: their mean difference is sqrt(2) times one's error.
  EXPECT_NEAR(bench::referenceErrorEstimate(0.004 * std::sqrt(2.0)), 0.004, 1e-12);
}
