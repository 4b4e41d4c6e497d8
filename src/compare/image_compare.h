// Comparing two images pixel by pixel against stated tolerances (penumbra compare, render --expect).
#pragma once
#include <cstdint>
#include <string>
#include <vector>

#include "compare/flip.h"
#include "core/image.h"

namespace penumbra::compare {

// The per-pixel difference: kAbs, the largest absolute difference over the channels compared,
// in the image's own units; kFlip, LDR-FLIP (compare/flip.h) of the R, G, B colour, in [0, 1]
// (0: identical, 1: the largest difference), for display-referred (PNG) images only.
enum class Metric { kAbs, kFlip };

struct CompareOptions {
  // A pixel fails when its difference is above maxDiff: with kAbs in the image's own units (PNG
  // values in [0, 1], so one 8-bit level is 1/255; EXR values as stored), with kFlip a FLIP value.
  double maxDiff = 0.0;
  // The comparison fails when more than this fraction (in [0, 1]) of the pixels fail.
  double maxFraction = 0.0;
  // The channels compared; empty: R, G, B when present, else Y, else every channel. kFlip
  // compares R, G, B (empty, or exactly those three).
  std::vector<std::string> channels;
  // Skip the pixels that are background (A == 0) in both images; where only one is covered,
  // the coverage difference |A_expected - A_actual| counts too.
  bool maskCoverage = false;
  Metric metric = Metric::kAbs;
  // kFlip: the observer's pixels per degree of visual angle, in [kFlipMinPpd, kFlipMaxPpd].
  double ppd = kFlipDefaultPpd;
};

// The tolerances recommended for 8-bit colour PNGs of penumbra's renders across devices (README,
// "Screenshot tests"): 3 levels per pixel, and 0.05% of the pixels beyond that.
inline constexpr double kRecommendedMaxDiff = 0.012;
inline constexpr double kRecommendedMaxFraction = 0.0005;

struct CompareResult {
  std::vector<std::string> channels;  // the channels compared
  int64_t pixels = 0;                 // pixels compared (all, or those not masked)
  int64_t above = 0;                  // pixels whose difference is above maxDiff
  double fraction = 0.0;              // above / pixels (0 when no pixel is compared)
  double max = 0.0, mean = 0.0, p99 = 0.0;  // of the per-pixel differences (p99: nearest rank)
  bool pass = true;                   // fraction <= maxFraction
  // Per pixel: channel "D" the difference (kAbs: the largest over the channels compared, +inf
  // where exactly one of the two values is not finite; kFlip: the FLIP value; under the mask,
  // the coverage difference where it is larger), channel "M" 1 where compared, 0 where masked.
  Image difference;
};

// Compares `actual` with `expected`. Throws InputError, one line naming `expectedName` and
// `actualName`, when the sizes or channel sets differ or a requested channel is missing, and
// with kFlip when the images lack R, G, B or other channels are requested. kFlip is computed
// on the whole images; the mask only leaves pixels out of the statistics.
CompareResult compareImages(const Image& expected, const Image& actual, const CompareOptions& options,
                            const std::string& expectedName = "expected",
                            const std::string& actualName = "actual");

// The one summary line (no newline): PASS or FAIL, the counts and figures, the channels, the
// metric.
std::string summaryLine(const CompareResult& result, const CompareOptions& options);
// The metric as the summary line and the report name it: "abs", or "flip at 67.02 ppd".
std::string metricName(const CompareOptions& options);

// An image file read for comparison: PNG (values as stored) or EXR (linear float).
struct ImageFile {
  std::string path;
  Image image;
  bool linear = false;  // EXR: linear values; PNG: display-referred (sRGB) or data as stored
};
// Reads a .png or .exr by its extension; throws InputError naming the file otherwise.
ImageFile readImageFile(const std::string& path);

// Reads both files and compares them; refuses (InputError) an EXR against a PNG, whose values
// are in different units, and EXRs under kFlip (linear HDR values: LDR-FLIP needs display
// values; HDR-FLIP is not implemented).
struct FileComparison {
  ImageFile expected, actual;
  CompareResult result;
};
// actualName, if given, names the actual image in messages and the report (a temporary file
// that becomes it).
FileComparison compareFiles(const std::string& expectedPath, const std::string& actualPath,
                            const CompareOptions& options, const std::string& actualName = "");

}  // namespace penumbra::compare
