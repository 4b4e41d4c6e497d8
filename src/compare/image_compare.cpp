// Pixel-by-pixel comparison of two images, its statistics and its summary line.
#include "compare/image_compare.h"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <limits>

#include "core/error.h"
#include "core/image_io.h"
#include "core/percentile.h"

namespace penumbra::compare {

namespace {

std::string joined(const std::vector<std::string>& names) {
  std::string s;
  for (const std::string& n : names) s += (s.empty() ? "" : ",") + n;
  return s;
}

std::vector<std::string> sortedChannels(const Image& img) {
  std::vector<std::string> c = img.channels();
  std::sort(c.begin(), c.end());
  return c;
}

std::vector<std::string> channelsToCompare(const Image& img, const CompareOptions& options,
                                           const std::string& name) {
  if (options.metric == Metric::kFlip) {
    const bool rgb = img.channelIndex("R") >= 0 && img.channelIndex("G") >= 0 && img.channelIndex("B") >= 0;
    if (!rgb)
      throw InputError(name + ": --metric flip needs colour channels R, G, B (it has " + joined(img.channels()) +
                       ")");
    std::vector<std::string> asked = options.channels;
    std::sort(asked.begin(), asked.end());
    if (!asked.empty() && asked != std::vector<std::string>{"B", "G", "R"})
      throw InputError("--metric flip compares the colour R,G,B: --channel " + joined(options.channels) +
                       " is not that");
    return {"R", "G", "B"};
  }
  if (!options.channels.empty()) {
    for (const std::string& c : options.channels)
      if (img.channelIndex(c) < 0)
        throw InputError(name + ": no channel '" + c + "' (it has " + joined(img.channels()) + ")");
    return options.channels;
  }
  if (img.channelIndex("R") >= 0 && img.channelIndex("G") >= 0 && img.channelIndex("B") >= 0)
    return {"R", "G", "B"};
  if (img.channelIndex("Y") >= 0) return {"Y"};
  return img.channels();
}

// |a - b|; +inf when either is not finite, whatever the other: a NaN or infinity is a broken
// pixel (penumbra writes none), so a golden that holds one never passes, not even against itself.
double valueDifference(float a, float b) {
  if (!std::isfinite(a) || !std::isfinite(b)) return std::numeric_limits<double>::infinity();
  if (a == b) return 0.0;
  return std::abs(static_cast<double>(a) - static_cast<double>(b));
}

std::string lowerExtension(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  return ext;
}

}  // namespace

CompareResult compareImages(const Image& expected, const Image& actual, const CompareOptions& options,
                            const std::string& expectedName, const std::string& actualName) {
  if (expected.width() != actual.width() || expected.height() != actual.height())
    throw InputError(actualName + ": " + std::to_string(actual.width()) + "x" +
                     std::to_string(actual.height()) + " pixels, but " + expectedName + " has " +
                     std::to_string(expected.width()) + "x" + std::to_string(expected.height()));
  if (sortedChannels(expected) != sortedChannels(actual))
    throw InputError(actualName + ": channels " + joined(actual.channels()) + ", but " + expectedName +
                     " has " + joined(expected.channels()));
  if (!(options.maxDiff >= 0.0) || !(options.maxFraction >= 0.0 && options.maxFraction <= 1.0))
    throw InputError("--max-diff must be >= 0 and --max-fraction in [0, 1]");
  const bool flip = options.metric == Metric::kFlip;
  CompareResult r;
  r.channels = channelsToCompare(expected, options, expectedName);
  std::vector<int> ce, ca;
  for (const std::string& c : r.channels) {
    ce.push_back(expected.channelIndex(c));
    ca.push_back(actual.channelIndex(c));
  }
  int alphaE = expected.channelIndex("A"), alphaA = actual.channelIndex("A");
  if (options.maskCoverage && alphaE < 0)
    throw InputError(expectedName + ": --mask coverage needs a coverage channel A (it has " +
                     joined(expected.channels()) + ")");

  const int w = expected.width(), h = expected.height();
  // FLIP is computed on the whole images (its filters see the masked pixels too).
  const FlipMaps flipMap = flip ? flipMaps(expected, actual, options.ppd) : FlipMaps{};
  r.difference = Image(w, h, {"D", "M"});
  std::vector<double> diffs;
  diffs.reserve(static_cast<size_t>(w) * h);
  double sum = 0.0;
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double d = 0.0;
      if (options.maskCoverage) {
        const float ae = expected.at(x, y, alphaE), aa = actual.at(x, y, alphaA);
        if (ae <= 0.0f && aa <= 0.0f) continue;  // background in both: not compared
        d = valueDifference(ae, aa);
      }
      if (flip)
        d = std::max(d, static_cast<double>(flipMap.flip[static_cast<size_t>(y) * w + x]));
      else
        for (size_t k = 0; k < ce.size(); ++k)
          d = std::max(d, valueDifference(expected.at(x, y, ce[k]), actual.at(x, y, ca[k])));
      r.difference.at(x, y, 0) = static_cast<float>(d);
      r.difference.at(x, y, 1) = 1.0f;
      diffs.push_back(d);
      sum += d;
      r.max = std::max(r.max, d);
      if (d > options.maxDiff) ++r.above;
    }
  r.pixels = static_cast<int64_t>(diffs.size());
  if (r.pixels > 0) {
    r.fraction = static_cast<double>(r.above) / static_cast<double>(r.pixels);
    r.mean = sum / static_cast<double>(r.pixels);
    r.p99 = nearestRankPercentile(std::move(diffs), 0.99);
  }
  r.pass = r.fraction <= options.maxFraction;
  return r;
}

std::string metricName(const CompareOptions& options) {
  if (options.metric == Metric::kAbs) return "abs";
  char buf[64];
  std::snprintf(buf, sizeof buf, "flip at %.4g ppd", options.ppd);
  return buf;
}

std::string summaryLine(const CompareResult& r, const CompareOptions& options) {
  char buf[512];
  std::snprintf(buf, sizeof buf,
                "%s: %lld of %lld pixels differ by more than %g (fraction %.6g, allowed %g); "
                "max %.6g, mean %.6g, p99 %.6g; channels %s%s; metric %s",
                r.pass ? "PASS" : "FAIL", static_cast<long long>(r.above), static_cast<long long>(r.pixels),
                options.maxDiff, r.fraction, options.maxFraction, r.max, r.mean, r.p99,
                joined(r.channels).c_str(), options.maskCoverage ? ", masked by coverage" : "",
                metricName(options).c_str());
  return buf;
}

ImageFile readImageFile(const std::string& path) {
  const std::string ext = lowerExtension(path);
  if (ext != ".png" && ext != ".exr") throw InputError(path + ": not a .png or .exr image");
  ImageFile f;
  f.path = path;
  f.linear = ext == ".exr";
  f.image = f.linear ? readExr(path) : readPng(path);
  return f;
}

FileComparison compareFiles(const std::string& expectedPath, const std::string& actualPath,
                            const CompareOptions& options, const std::string& actualName) {
  FileComparison c;
  c.expected = readImageFile(expectedPath);
  c.actual = readImageFile(actualPath);
  if (!actualName.empty()) c.actual.path = actualName;
  const std::string& name = c.actual.path;
  if (c.expected.linear != c.actual.linear)
    throw InputError(name + ": cannot compare with " + expectedPath +
                     ": one is EXR (linear) and the other PNG (display values)");
  if (options.metric == Metric::kFlip && c.expected.linear)
    throw InputError(expectedPath + ": --metric flip compares display-referred sRGB images (PNG), not an EXR's "
                     "linear values (HDR-FLIP is not implemented)");
  c.result = compareImages(c.expected.image, c.actual.image, options, expectedPath, name);
  return c;
}

}  // namespace penumbra::compare
