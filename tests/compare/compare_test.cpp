// Tests for compare/: the statistics against hand-computed values, the refusals, the heat map,
// base64 against RFC 4648's vectors, and the report decoded back into its three images.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "compare/image_compare.h"
#include "compare/report.h"
#include "core/error.h"
#include "core/image_io.h"

namespace penumbra::compare {

namespace fs = std::filesystem;

namespace {

fs::path tempDir() {
  fs::path d = fs::temp_directory_path() / ("penumbra_compare_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

// A w x h image whose channels hold distinct values in (0, 1).
Image ramp(int w, int h, std::vector<std::string> channels) {
  Image img(w, h, channels);
  for (size_t i = 0; i < img.data().size(); ++i) img.data()[i] = static_cast<float>((i * 37) % 101) / 101.0f;
  return img;
}

std::string errorOf(const Image& e, const Image& a, const CompareOptions& o = {}) {
  try {
    compareImages(e, a, o, "e.png", "a.png");
  } catch (const InputError& err) {
    return err.what();
  }
  return "";
}

// An independent decoder for the report's data URIs.
std::vector<unsigned char> base64Decode(const std::string& s) {
  std::vector<unsigned char> out;
  unsigned v = 0;
  int bits = 0;
  for (char c : s) {
    int d = c >= 'A' && c <= 'Z'   ? c - 'A'
            : c >= 'a' && c <= 'z' ? c - 'a' + 26
            : c >= '0' && c <= '9' ? c - '0' + 52
            : c == '+'             ? 62
            : c == '/'             ? 63
                                   : -1;
    if (d < 0) continue;  // '=' padding
    v = (v << 6) | static_cast<unsigned>(d);
    bits += 6;
    if (bits >= 8) {
      bits -= 8;
      out.push_back(static_cast<unsigned char>((v >> bits) & 0xff));
    }
  }
  return out;
}

}  // namespace

TEST(Compare, IdenticalImagesPass) {
  Image a = ramp(16, 8, {"R", "G", "B", "A"});
  CompareResult r = compareImages(a, a, {});
  EXPECT_TRUE(r.pass);
  EXPECT_EQ(r.pixels, 16 * 8);
  EXPECT_EQ(r.above, 0);
  EXPECT_EQ(r.fraction, 0.0);
  EXPECT_EQ(r.max, 0.0);
  EXPECT_EQ(r.mean, 0.0);
  EXPECT_EQ(r.p99, 0.0);
  EXPECT_EQ(r.channels, (std::vector<std::string>{"R", "G", "B"}));
}

TEST(Compare, OneChangedPixelAboveToleranceFailsWithItsFraction) {
  Image e = ramp(20, 10, {"R", "G", "B"});
  Image a = e;
  a.at(7, 3, 1) += 0.25f;  // G only: the pixel's difference is the largest over the channels
  CompareOptions o;
  o.maxDiff = 0.1;
  CompareResult r = compareImages(e, a, o);
  EXPECT_FALSE(r.pass);
  EXPECT_EQ(r.above, 1);
  EXPECT_DOUBLE_EQ(r.fraction, 1.0 / 200.0);
  const double d = static_cast<double>(a.at(7, 3, 1)) - static_cast<double>(e.at(7, 3, 1));
  EXPECT_DOUBLE_EQ(r.max, d);
  EXPECT_DOUBLE_EQ(r.mean, d / 200.0);
  EXPECT_EQ(r.p99, 0.0);  // 199 of 200 pixels are equal: the 198th smallest is 0
  EXPECT_EQ(r.difference.at(7, 3, 0), static_cast<float>(d));
  EXPECT_EQ(r.difference.at(6, 3, 0), 0.0f);
  // The same pixel within the tolerance passes, and the figures still report it.
  o.maxDiff = 0.3;
  CompareResult within = compareImages(e, a, o);
  EXPECT_TRUE(within.pass);
  EXPECT_EQ(within.above, 0);
  EXPECT_DOUBLE_EQ(within.max, d);
  // Allowed by the fraction: 1 of 200 is 0.005.
  o.maxDiff = 0.1;
  o.maxFraction = 0.005;
  EXPECT_TRUE(compareImages(e, a, o).pass);
  o.maxFraction = 0.004;
  EXPECT_FALSE(compareImages(e, a, o).pass);
}

TEST(Compare, MeanAndPercentileOfKnownDifferences) {
  Image e(100, 1, {"Y"}), a(100, 1, {"Y"});
  for (int x = 0; x < 100; ++x) a.at(x, 0, 0) = static_cast<float>(x) / 128.0f;  // exact in float
  CompareOptions o;
  o.maxDiff = 89.5 / 128.0;
  o.maxFraction = 0.1;
  CompareResult r = compareImages(e, a, o);
  EXPECT_EQ(r.channels, std::vector<std::string>{"Y"});
  EXPECT_EQ(r.above, 10);  // 90..99
  EXPECT_DOUBLE_EQ(r.fraction, 0.1);
  EXPECT_TRUE(r.pass);  // 0.1 is allowed: fails only above it
  EXPECT_DOUBLE_EQ(r.max, 99.0 / 128.0);
  EXPECT_DOUBLE_EQ(r.mean, 49.5 / 128.0);
  EXPECT_DOUBLE_EQ(r.p99, 98.0 / 128.0);  // nearest rank: the 99th of 100 sorted values
}

TEST(Compare, SizeAndChannelMismatchesAreRefusedNamingBothFiles) {
  std::string size = errorOf(ramp(4, 4, {"Y"}), ramp(4, 5, {"Y"}));
  EXPECT_NE(size.find("a.png"), std::string::npos) << size;
  EXPECT_NE(size.find("e.png"), std::string::npos) << size;
  EXPECT_NE(size.find("4x5"), std::string::npos) << size;
  std::string channels = errorOf(ramp(4, 4, {"R", "G", "B", "A"}), ramp(4, 4, {"R", "G", "B"}));
  EXPECT_NE(channels.find("channels"), std::string::npos) << channels;
  EXPECT_NE(channels.find("a.png"), std::string::npos) << channels;
  // The same set in another order (EXR sorts its channels) is the same image.
  Image rgb = ramp(3, 2, {"R", "G", "B"});
  Image bgr(3, 2, {"B", "G", "R"});
  for (int y = 0; y < 2; ++y)
    for (int x = 0; x < 3; ++x)
      for (int c = 0; c < 3; ++c) bgr.at(x, y, 2 - c) = rgb.at(x, y, c);
  EXPECT_TRUE(compareImages(rgb, bgr, {}).pass);
  CompareOptions o;
  o.channels = {"Z"};
  EXPECT_NE(errorOf(rgb, rgb, o).find("no channel 'Z'"), std::string::npos);
  o = {};
  o.maskCoverage = true;
  EXPECT_NE(errorOf(rgb, rgb, o).find("--mask coverage"), std::string::npos);
}

TEST(Compare, ChannelsAreChosenAndSelected) {
  Image e = ramp(4, 4, {"Y", "A", "rays"});
  Image a = e;
  a.at(0, 0, 2) += 5.0f;  // rays: not compared by default (Y is)
  EXPECT_TRUE(compareImages(e, a, {}).pass);
  CompareOptions o;
  o.channels = {"rays"};
  CompareResult r = compareImages(e, a, o);
  EXPECT_FALSE(r.pass);
  EXPECT_NEAR(r.max, 5.0, 1e-6);
  Image other = ramp(2, 2, {"u", "v"});
  Image other2 = other;
  other2.at(1, 1, 1) = 2.0f;
  CompareResult all = compareImages(other, other2, {});
  EXPECT_EQ(all.channels, (std::vector<std::string>{"u", "v"}));
  EXPECT_FALSE(all.pass);
}

TEST(Compare, CoverageMaskSkipsBackgroundButCountsCoverageChanges) {
  Image e(10, 1, {"R", "G", "B", "A"}, 0.0f), a = e;
  for (int x = 0; x < 5; ++x) e.at(x, 0, 3) = a.at(x, 0, 3) = 1.0f;  // covered: 0..4
  a.at(8, 0, 0) = 1.0f;  // background colour differs: ignored under the mask
  a.at(5, 0, 3) = 1.0f;  // only the actual covers pixel 5: coverage differs by 1
  CompareOptions o;
  EXPECT_EQ(compareImages(e, a, o).above, 1);  // without the mask: pixel 8 (A is not compared)
  o.maskCoverage = true;
  CompareResult r = compareImages(e, a, o);
  EXPECT_EQ(r.pixels, 6);
  EXPECT_EQ(r.above, 1);
  EXPECT_EQ(r.difference.at(5, 0, 0), 1.0f);
  EXPECT_EQ(r.difference.at(8, 0, 1), 0.0f);  // not compared
  EXPECT_DOUBLE_EQ(r.fraction, 1.0 / 6.0);
}

TEST(Compare, NonFiniteValuesDifferInfinitelyEvenFromThemselves) {
  // NaN against NaN, infinity against a number, infinity against the same infinity: all fail.
  Image e(4, 1, {"Y"}), a(4, 1, {"Y"});
  e.at(0, 0, 0) = a.at(0, 0, 0) = std::nanf("");
  a.at(1, 0, 0) = std::numeric_limits<float>::infinity();
  e.at(2, 0, 0) = a.at(2, 0, 0) = std::numeric_limits<float>::infinity();
  CompareOptions o;
  o.maxDiff = 1e30;
  CompareResult r = compareImages(e, a, o);
  EXPECT_EQ(r.above, 3);
  EXPECT_FALSE(r.pass);
  EXPECT_TRUE(std::isinf(r.max));
  EXPECT_TRUE(std::isinf(r.difference.at(0, 0, 0)));
  EXPECT_EQ(r.difference.at(3, 0, 0), 0.0f);
  // So an image holding NaN does not pass against itself.
  EXPECT_FALSE(compareImages(e, e, o).pass);
}

TEST(Compare, SummaryLineIsOneLineWithTheFigures) {
  Image e = ramp(10, 10, {"Y"}), a = e;
  a.at(1, 1, 0) += 0.5f;
  CompareOptions o;
  o.maxDiff = 0.01;
  std::string s = summaryLine(compareImages(e, a, o), o);
  EXPECT_EQ(s.find('\n'), std::string::npos);
  EXPECT_EQ(s.rfind("FAIL: 1 of 100 pixels differ by more than 0.01 (fraction 0.01, allowed 0)", 0), 0u) << s;
  EXPECT_NE(s.find("max 0.5"), std::string::npos) << s;
  EXPECT_NE(s.find("channels Y"), std::string::npos) << s;
  EXPECT_EQ(summaryLine(compareImages(e, e, o), o).rfind("PASS: 0 of 100", 0), 0u);
}

TEST(Compare, Base64MatchesRfc4648) {
  auto enc = [](const std::string& s) { return base64Encode(std::vector<unsigned char>(s.begin(), s.end())); };
  EXPECT_EQ(enc(""), "");
  EXPECT_EQ(enc("f"), "Zg==");
  EXPECT_EQ(enc("fo"), "Zm8=");
  EXPECT_EQ(enc("foo"), "Zm9v");
  EXPECT_EQ(enc("foob"), "Zm9vYg==");
  EXPECT_EQ(enc("fooba"), "Zm9vYmE=");
  EXPECT_EQ(enc("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64Encode({0xff, 0xfe, 0x00}), "//4A");
}

TEST(Compare, HeatMapColoursOnlyThePixelsThatDiffer) {
  Image e(8, 8, {"R", "G", "B"}, 0.5f), a = e;
  a.at(2, 5, 0) = 1.0f;   // above the tolerance
  a.at(6, 1, 2) = 0.52f;  // below it
  CompareOptions o;
  o.maxDiff = 0.1;
  CompareResult r = compareImages(e, a, o);
  Image heat = heatMap(displayImage(e, false, r.channels), r, o.maxDiff);
  const float bg = heat.at(0, 0, 0);
  for (int y = 0; y < 8; ++y)
    for (int x = 0; x < 8; ++x) {
      if ((x == 2 && y == 5) || (x == 6 && y == 1)) continue;
      for (int c = 0; c < 3; ++c) EXPECT_EQ(heat.at(x, y, c), bg) << x << "," << y;
    }
  EXPECT_LT(bg, 0.5f);  // faded
  // The largest difference is the top of the map, opaque: pale yellow.
  EXPECT_NEAR(heat.at(2, 5, 0), 1.0f, 1e-6);
  EXPECT_NEAR(heat.at(2, 5, 1), 1.0f, 1e-6);
  EXPECT_GT(heat.at(2, 5, 0), heat.at(2, 5, 2));
  // A small difference, within the tolerance, is faintly reddish.
  EXPECT_GT(heat.at(6, 1, 0), bg);
  EXPECT_GT(heat.at(6, 1, 0), heat.at(6, 1, 1));
}

TEST(Compare, DisplayImageAppliesTheTransferCurveOnlyToLinearImages) {
  Image img(1, 1, {"R", "G", "B"});
  img.data() = {0.21586f, 0.0f, 1.0f};
  Image lin = displayImage(img, true, {"R", "G", "B"});
  EXPECT_NEAR(lin.at(0, 0, 0), 128.0f / 255.0f, 1e-3);
  EXPECT_EQ(displayImage(img, false, {"R", "G", "B"}).at(0, 0, 0), 0.21586f);
  Image rays(2, 1, {"rays"});
  rays.data() = {4.0f, 2.0f};
  Image grey = displayImage(rays, false, {"rays"});
  EXPECT_EQ(grey.at(0, 0, 1), 1.0f);  // scaled by 1 / max
  EXPECT_EQ(grey.at(1, 0, 2), 0.5f);
}

TEST(CompareFiles, PngAndExrInputsBothWork) {
  fs::path d = tempDir();
  Image colour = ramp(12, 6, {"R", "G", "B", "A"});
  writePng((d / "e.png").string(), colour, PngEncoding::kDisplayColor);
  Image changed = colour;
  changed.at(3, 2, 0) = colour.at(3, 2, 0) > 0.5f ? 0.0f : 1.0f;
  writePng((d / "a.png").string(), changed, PngEncoding::kDisplayColor);
  CompareOptions o;
  o.maxDiff = 0.5 / 255.0;  // 8 bits: every stored level is exact
  EXPECT_TRUE(compareFiles((d / "e.png").string(), (d / "e.png").string(), o).result.pass);
  FileComparison png = compareFiles((d / "e.png").string(), (d / "a.png").string(), o);
  EXPECT_EQ(png.result.above, 1);
  EXPECT_FALSE(png.expected.linear);

  Image att = ramp(5, 4, {"Y", "A"});
  writeExr((d / "e.exr").string(), att);
  Image att2 = att;
  att2.at(4, 3, 0) += 1e-3f;
  writeExr((d / "a.exr").string(), att2);
  o.maxDiff = 0.0;
  FileComparison exr = compareFiles((d / "e.exr").string(), (d / "a.exr").string(), o);
  EXPECT_TRUE(exr.expected.linear);
  EXPECT_EQ(exr.result.channels, std::vector<std::string>{"Y"});
  EXPECT_EQ(exr.result.above, 1);
  EXPECT_NEAR(exr.result.max, 1e-3, 1e-7);
  o.channels = {"A"};
  EXPECT_TRUE(compareFiles((d / "e.exr").string(), (d / "a.exr").string(), o).result.pass);
}

TEST(CompareFiles, SixteenBitPngsKeepTheirPrecision) {
  fs::path d = tempDir();
  Image e(6, 2, {"Y"}, 0.5f);
  Image a = e;
  a.at(5, 1, 0) += 3.0f / 65535.0f;  // 3 levels of 16 bits: no 8-bit level apart
  writePng((d / "e16.png").string(), e, PngEncoding::kLinearGrey);
  writePng((d / "a16.png").string(), a, PngEncoding::kLinearGrey);
  CompareOptions o;
  o.maxDiff = 2.0 / 65535.0;
  FileComparison c = compareFiles((d / "e16.png").string(), (d / "a16.png").string(), o);
  EXPECT_EQ(c.result.channels, std::vector<std::string>{"Y"});
  EXPECT_EQ(c.result.above, 1);
  EXPECT_NEAR(c.result.max, 3.0 / 65535.0, 1e-7);
}

TEST(CompareFiles, BadFilesAreInputErrorsNamingThem) {
  fs::path d = tempDir();
  writePng((d / "grey.png").string(), ramp(4, 4, {"Y"}), PngEncoding::kLinearGrey);
  writeExr((d / "grey.exr").string(), ramp(4, 4, {"Y"}));
  auto message = [](const std::string& e, const std::string& a) {
    try {
      compareFiles(e, a, {});
    } catch (const InputError& err) {
      return std::string(err.what());
    }
    return std::string();
  };
  EXPECT_NE(message((d / "grey.png").string(), (d / "grey.exr").string()).find("one is EXR"), std::string::npos);
  EXPECT_NE(message((d / "grey.png").string(), (d / "missing.png").string()).find("missing.png: no such file"),
            std::string::npos);
  EXPECT_NE(message((d / "grey.png").string(), (d / "x.tif").string()).find("x.tif: not a .png or .exr"),
            std::string::npos);
  std::ofstream(d / "junk.png") << "not a png";
  EXPECT_NE(message((d / "grey.png").string(), (d / "junk.png").string()).find("junk.png"), std::string::npos);
}

TEST(CompareFiles, ReportHoldsTheThreeImagesAndTheFigures) {
  fs::path d = tempDir();
  Image e = ramp(9, 7, {"R", "G", "B"});
  Image a = e;
  a.at(4, 4, 2) = 1.0f - e.at(4, 4, 2);
  writePng((d / "re.png").string(), e, PngEncoding::kDisplayColor);
  writePng((d / "ra.png").string(), a, PngEncoding::kDisplayColor);
  CompareOptions o;
  o.maxDiff = 0.01;
  FileComparison c = compareFiles((d / "re.png").string(), (d / "ra.png").string(), o);
  const fs::path report = d / "report.html", diff = d / "diff.png";
  writeReport(report.string(), c, o);
  writeHeatMap(diff.string(), c, o);
  std::ifstream in(report);
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string html = ss.str();
  EXPECT_NE(html.find("FAIL"), std::string::npos);
  EXPECT_NE(html.find(summaryLine(c.result, o)), std::string::npos);
  EXPECT_NE(html.find("re.png"), std::string::npos);
  EXPECT_NE(html.find("<button"), std::string::npos);  // the toggle
  EXPECT_EQ(html.find("src=\"http"), std::string::npos);  // self-contained
  // Decode the three data URIs: expected, actual and the heat map, in that order.
  std::vector<Image> images;
  const std::string key = "src=\"data:image/png;base64,";
  for (size_t at = html.find(key); at != std::string::npos; at = html.find(key, at + 1)) {
    const size_t begin = at + key.size(), end = html.find('"', begin);
    const std::vector<unsigned char> bytes = base64Decode(html.substr(begin, end - begin));
    const fs::path p = d / ("uri" + std::to_string(images.size()) + ".png");
    std::ofstream(p, std::ios::binary).write(reinterpret_cast<const char*>(bytes.data()),
                                             static_cast<std::streamsize>(bytes.size()));
    images.push_back(readPng(p.string()));
  }
  ASSERT_EQ(images.size(), 3u);
  for (const Image& img : images) {
    EXPECT_EQ(img.width(), 9);
    EXPECT_EQ(img.height(), 7);
  }
  EXPECT_TRUE(compareImages(readPng((d / "re.png").string()), images[0], {}).pass);
  EXPECT_TRUE(compareImages(readPng((d / "ra.png").string()), images[1], {}).pass);
  EXPECT_TRUE(compareImages(readPng(diff.string()), images[2], {}).pass);
  EXPECT_FALSE(compareImages(images[0], images[1], {}).pass);
}

TEST(CompareFiles, FailedWritesLeaveNoFile) {
  fs::path d = tempDir();
  writePng((d / "w.png").string(), ramp(4, 4, {"Y"}), PngEncoding::kLinearGrey);
  FileComparison c = compareFiles((d / "w.png").string(), (d / "w.png").string(), {});
  const fs::path report = d / "no_such_dir" / "r.html", diff = d / "no_such_dir" / "d.png";
  EXPECT_THROW(writeReport(report.string(), c, {}), InputError);
  EXPECT_THROW(writeHeatMap(diff.string(), c, {}), InputError);
  EXPECT_FALSE(fs::exists(report));
  EXPECT_FALSE(fs::exists(diff));
}

}  // namespace penumbra::compare
