// `penumbra compare` and `render --expect`: the CLI wiring of compare/ (exit 3 when images differ).
#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "compare/image_compare.h"
#include "compare/report.h"
#include "core/atomic_file.h"
#include "core/error.h"

namespace penumbra::app {

namespace {

constexpr int kExitDifferent = 3;

void addToleranceOptions(CLI::App& c, CompareFlags& f, const std::string& what) {
  c.add_option("--max-diff", f.options.maxDiff,
               "a pixel fails when it differs by more than D: abs in the image's units (PNG: [0, 1], "
               "one 8-bit level = 1/255), flip a FLIP value in [0, 1]" + what)
      ->check(CLI::Range(0.0, 1e30))->capture_default_str();
  c.add_option("--max-fraction", f.options.maxFraction, "the comparison fails when more than F of the pixels fail" + what)
      ->check(CLI::Range(0.0, 1.0))->capture_default_str();
  c.add_option("--metric", f.metric,
               "per-pixel difference: abs (largest over the channels) or flip (NVIDIA's LDR-FLIP of the "
               "R,G,B colour, PNG only)" + what)
      ->check(CLI::IsMember({"abs", "flip"}))->capture_default_str();
  c.add_option("--ppd", f.options.ppd,
               "flip: the observer's pixels per degree (default: 0.7 m from a 0.7 m wide 3840-pixel "
               "monitor)" + what)
      ->check(CLI::Range(compare::kFlipMinPpd, compare::kFlipMaxPpd))->capture_default_str();
  c.add_option("--channel", f.options.channels,
               "channels to compare, repeated or comma-separated (default: R,G,B, else Y, else all)" + what)
      ->delimiter(',');
  c.add_option("--mask", f.mask, "coverage: skip the pixels that are background (A = 0) in both" + what)
      ->check(CLI::IsMember({"coverage"}));
  c.add_option("--diff", f.diffPath, "write a heat-map PNG of the difference" + what);
  c.add_option("--report", f.reportPath, "write a self-contained HTML report" + what);
}

// Fails before any work when an output's folder does not exist or has the wrong extension.
void checkOutputPath(const std::string& path, const char* flag, const char* extension) {
  if (path.empty()) return;
  if (std::filesystem::path(path).extension() != extension)
    throw InputError(path + ": " + flag + " must end in " + extension);
  std::filesystem::path dir = std::filesystem::path(path).parent_path();
  if (!dir.empty() && !std::filesystem::is_directory(dir))
    throw InputError(path + ": no such directory " + dir.string());
}

void checkFlags(CompareFlags& f) {
  f.options.maskCoverage = f.mask == "coverage";
  f.options.metric = f.metric == "flip" ? compare::Metric::kFlip : compare::Metric::kAbs;
  checkOutputPath(f.diffPath, "--diff", ".png");
  checkOutputPath(f.reportPath, "--report", ".html");
}

int compareAndReport(const std::string& expected, const std::string& actual, const CompareFlags& f) {
  compare::FileComparison c = compare::compareFiles(expected, actual, f.options);
  if (!f.diffPath.empty()) compare::writeHeatMap(f.diffPath, c, f.options);
  if (!f.reportPath.empty()) compare::writeReport(f.reportPath, c, f.options);
  std::printf("%s\n", compare::summaryLine(c.result, f.options).c_str());
  return c.result.pass ? 0 : kExitDifferent;
}

}  // namespace

CLI::App* addCompareCommand(CLI::App& cli, CompareCommandOptions& o) {
  CLI::App* c = cli.add_subcommand(
      "compare", "compare ACTUAL with EXPECTED (PNG or EXR): exit 0 within tolerance, 3 when not");
  c->add_option("expected", o.expected, "the expected (golden) image, .png or .exr")->required();
  c->add_option("actual", o.actual, "the image to check, the same size, channels and format")->required();
  addToleranceOptions(*c, o.flags, "");
  return c;
}

int runCompare(CompareCommandOptions& o) {
  checkFlags(o.flags);
  return compareAndReport(o.expected, o.actual, o.flags);
}

void addExpectOptions(CLI::App& c, RenderOptions& o) {
  c.add_option("--expect", o.expectPath, "compare the image with this golden file; exit 3 when it differs");
  c.add_flag("--update-expected", o.updateExpected, "write the image to the --expect file instead of comparing");
  addToleranceOptions(c, o.expect, " (with --expect)");
}

void checkExpectOptions(RenderOptions& o) {
  if (o.expectPath.empty()) {
    if (o.updateExpected) throw InputError("--update-expected needs --expect FILE");
    return;
  }
  checkFlags(o.expect);
  if (std::filesystem::path(o.expectPath).extension() != std::filesystem::path(o.out).extension())
    throw InputError(o.expectPath + ": --expect must have the same extension as --out " + o.out);
  if (o.expect.options.metric == compare::Metric::kFlip && !o.updateExpected &&
      std::filesystem::path(o.expectPath).extension() == ".exr")
    throw InputError(o.expectPath + ": --metric flip compares display-referred sRGB images (PNG), not an EXR's "
                     "linear values (HDR-FLIP is not implemented)");
  if (!o.updateExpected && !std::filesystem::is_regular_file(o.expectPath))
    throw InputError(o.expectPath + ": no such file (--update-expected writes it)");
  std::filesystem::path dir = std::filesystem::path(o.expectPath).parent_path();
  if (o.updateExpected && !dir.empty() && !std::filesystem::is_directory(dir))
    throw InputError(o.expectPath + ": no such directory " + dir.string());
}

int finishExpect(const RenderOptions& o) {
  if (o.expectPath.empty()) return 0;
  if (o.updateExpected) {
    writeAtomically(o.expectPath, [&](const std::string& tmp) {
      std::error_code ec;
      std::filesystem::copy_file(o.out, tmp, std::filesystem::copy_options::overwrite_existing, ec);
      if (ec) throw InputError(o.expectPath + ": cannot write: " + ec.message());
    });
    std::printf("updated %s\n", o.expectPath.c_str());
    return 0;
  }
  return compareAndReport(o.expectPath, o.out, o.expect);
}

}  // namespace penumbra::app
