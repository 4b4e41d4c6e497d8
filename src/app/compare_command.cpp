// `penumbra compare` and `render --expect`: the CLI wiring of compare/ (exit 3 when images differ).
#include <cstdio>
#include <filesystem>

#include "app/commands.h"
#include "compare/image_compare.h"
#include "compare/report.h"
#include "core/atomic_file.h"
#include "core/error.h"
#include "core/text_file.h"

namespace penumbra::app {

namespace {

constexpr int kExitDifferent = 3;

void addToleranceOptions(CLI::App& c, CompareFlags& f, const std::string& what) {
  c.add_option("--max-diff", f.options.maxDiff,
               "a pixel fails when it differs by more than D: abs in the image's units (PNG: [0, 1], "
               "one 8-bit level = 1/255), flip a FLIP value in [0, 1]" + what)
      ->check(numberIn(0.0, 1e30))->capture_default_str();
  c.add_option("--max-fraction", f.options.maxFraction, "the comparison fails when more than F of the pixels fail" + what)
      ->check(numberIn(0.0, 1.0))->capture_default_str();
  c.add_option("--metric", f.metric,
               "per-pixel difference: abs (largest over the channels) or flip (NVIDIA's LDR-FLIP of the "
               "R,G,B colour, PNG only)" + what)
      ->check(CLI::IsMember({"abs", "flip"}))->capture_default_str();
  c.add_option("--ppd", f.options.ppd,
               "flip: the observer's pixels per degree (default: 0.7 m from a 0.7 m wide 3840-pixel "
               "monitor)" + what)
      ->check(numberIn(compare::kFlipMinPpd, compare::kFlipMaxPpd))->capture_default_str();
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

// The comparison's own files: the heat map and the report.
std::vector<OutputFile> reportOutputs(const CompareFlags& f) {
  std::vector<OutputFile> out;
  if (!f.diffPath.empty()) out.push_back({"--diff", f.diffPath});
  if (!f.reportPath.empty()) out.push_back({"--report", f.reportPath});
  return out;
}

std::vector<FileWrite> reportWrites(const compare::FileComparison& c, const CompareFlags& f) {
  std::vector<FileWrite> out;
  if (!f.diffPath.empty())
    out.push_back({f.diffPath, [&c, &f](const std::string& tmp) { compare::writeHeatMap(tmp, c, f.options); }});
  if (!f.reportPath.empty())
    out.push_back({f.reportPath, [&c, &f](const std::string& tmp) { compare::writeReport(tmp, c, f.options); }});
  return out;
}

int reportSummary(const compare::FileComparison& c, const CompareFlags& f) {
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
  checkOutputFiles(reportOutputs(o.flags), {o.expected, o.actual});  // never an input, nor each other
  const compare::FileComparison c = compare::compareFiles(o.expected, o.actual, o.flags.options);
  writeAllAtomically(reportWrites(c, o.flags));
  return reportSummary(c, o.flags);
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
  if (!o.updateExpected) {
    std::error_code ec;
    if (!std::filesystem::exists(std::filesystem::symlink_status(o.expectPath, ec)))
      throw InputError(o.expectPath + ": no such file (--update-expected writes it)");
    checkInputFile(o.expectPath);  // a folder, FIFO or device is refused unopened
  }
  std::filesystem::path dir = std::filesystem::path(o.expectPath).parent_path();
  if (o.updateExpected && !dir.empty() && !std::filesystem::is_directory(dir))
    throw InputError(o.expectPath + ": no such directory " + dir.string());
}

std::vector<std::string> expectInputs(const RenderOptions& o) {
  if (o.expectPath.empty() || o.updateExpected) return {};
  return {o.expectPath};
}

std::vector<OutputFile> expectOutputs(const RenderOptions& o) {
  if (o.expectPath.empty()) return {};
  if (o.updateExpected) return {{"--expect (with --update-expected)", o.expectPath}};
  return reportOutputs(o.expect);
}

void ExpectStep::compareWritten(const std::string& outTemporary) {
  if (o_.expectPath.empty() || o_.updateExpected) return;
  comparison_ = compare::compareFiles(o_.expectPath, outTemporary, o_.expect.options, o_.out);
  compared_ = true;
}

std::vector<FileWrite> ExpectStep::files(const std::function<void(const std::string&)>& writeOut) {
  if (o_.expectPath.empty()) return {};
  if (o_.updateExpected) return {{o_.expectPath, writeOut}};
  return reportWrites(comparison_, o_.expect);
}

int ExpectStep::finish() const {
  if (o_.expectPath.empty()) return 0;
  if (o_.updateExpected) {
    std::printf("updated %s\n", o_.expectPath.c_str());
    return 0;
  }
  PENUMBRA_CHECK(compared_, "--expect: the image was not compared");
  return reportSummary(comparison_, o_.expect);
}

}  // namespace penumbra::app
