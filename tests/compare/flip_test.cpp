// Tests for compare/flip: uniform pairs against the paper's formulas computed here in double,
// symmetry, range, locality and the border clamp, and the claims of the paper (contrast,
// viewing distance, thin lines, edges); then --metric flip through compareImages / compareFiles.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <filesystem>
#include <string>

#include "compare/flip.h"
#include "compare/image_compare.h"
#include "compare/report.h"
#include "core/error.h"
#include "core/image_io.h"

namespace penumbra::compare {

namespace fs = std::filesystem;

namespace {

using V3 = std::array<double, 3>;

// ---- The paper's colour pipeline for one pair of colours, written independently of flip.cpp.
// On uniform images the normalised CSF filters keep every colour and there is no edge or point,
// so dE_f = 0 and FLIP = dE_c of the two colours.

double decode(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

// CIE XYZ of D65 at Y = 1, from its chromaticity (x, y) = (0.31271, 0.32902).
V3 whiteXyz() { return {0.31271 / 0.32902, 1.0, (1.0 - 0.31271 - 0.32902) / 0.32902}; }

double det3(const V3& a, const V3& b, const V3& c) {  // columns a, b, c
  return a[0] * (b[1] * c[2] - c[1] * b[2]) - b[0] * (a[1] * c[2] - c[1] * a[2]) + c[0] * (a[1] * b[2] - b[1] * a[2]);
}

// Linear sRGB to XYZ from the sRGB primaries' chromaticities (IEC 61966-2-1): each primary's
// XYZ direction, scaled (Cramer's rule) so that R + G + B = the white.
V3 toXyz(const V3& rgb) {
  const double px[3] = {0.64, 0.30, 0.15}, py[3] = {0.33, 0.60, 0.06};
  V3 col[3];
  for (int i = 0; i < 3; ++i) col[i] = {px[i] / py[i], 1.0, (1.0 - px[i] - py[i]) / py[i]};
  const V3 w = whiteXyz();
  const double d = det3(col[0], col[1], col[2]);
  const double s[3] = {det3(w, col[1], col[2]) / d, det3(col[0], w, col[2]) / d, det3(col[0], col[1], w) / d};
  V3 xyz{0, 0, 0};
  for (int i = 0; i < 3; ++i)
    for (int k = 0; k < 3; ++k) xyz[k] += s[i] * col[i][k] * rgb[i];
  return xyz;
}

// CIE 1976 L*a*b* relative to D65, then the Hunt adjustment (a*, b* times L* / 100).
V3 huntLab(const V3& linearRgb) {
  const V3 xyz = toXyz(linearRgb), w = whiteXyz();
  auto f = [](double t) {
    const double e = 216.0 / 24389.0, k = 24389.0 / 27.0;  // CIE's epsilon and kappa
    return t > e ? std::cbrt(t) : (k * t + 16.0) / 116.0;
  };
  const double fx = f(xyz[0] / w[0]), fy = f(xyz[1] / w[1]), fz = f(xyz[2] / w[2]);
  const double l = 116.0 * fy - 16.0;
  return {l, l / 100.0 * 500.0 * (fx - fy), l / 100.0 * 200.0 * (fy - fz)};
}

double hyabDistance(const V3& p, const V3& q) {
  return std::abs(p[0] - q[0]) + std::sqrt((p[1] - q[1]) * (p[1] - q[1]) + (p[2] - q[2]) * (p[2] - q[2]));
}

// dE_c of two sRGB-encoded colours (values in [0, 1]): HyAB ^ 0.7, compressed with cmax (green
// against blue), p_c = 0.4 and p_t = 0.95.
double expectedUniformFlip(const V3& srgbA, const V3& srgbB) {
  const double qc = 0.7, pc = 0.4, pt = 0.95;
  const double cmax = std::pow(hyabDistance(huntLab({0, 1, 0}), huntLab({0, 0, 1})), qc);
  const V3 a{decode(srgbA[0]), decode(srgbA[1]), decode(srgbA[2])};
  const V3 b{decode(srgbB[0]), decode(srgbB[1]), decode(srgbB[2])};
  const double e = std::pow(hyabDistance(huntLab(a), huntLab(b)), qc);
  return e < pc * cmax ? pt / (pc * cmax) * e : pt + (e - pc * cmax) / (cmax - pc * cmax) * (1.0 - pt);
}

// ---- Images.

Image uniform(int w, int h, const V3& srgb) {
  Image img(w, h, {"R", "G", "B"});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) img.at(x, y, c) = static_cast<float>(srgb[static_cast<size_t>(c)]);
  return img;
}

// Deterministic pseudo-random values in [0, 1) (an integer hash).
float noise(unsigned x, unsigned y, unsigned c, unsigned seed) {
  unsigned v = x * 73856093u ^ y * 19349663u ^ c * 83492791u ^ seed * 2654435761u;
  v ^= v >> 13;
  v *= 0x5bd1e995u;
  v ^= v >> 15;
  return static_cast<float>(v % 10000u) / 10000.0f;
}

// Smooth structure plus noise: a picture-like image with edges of every size.
Image picture(int w, int h, unsigned seed) {
  Image img(w, h, {"R", "G", "B"});
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int c = 0; c < 3; ++c) {
        const float fx = static_cast<float>(x), fy = static_cast<float>(y);
        const float smooth = 0.5f + 0.4f * std::sin(0.3f * (fx + 3.0f * static_cast<float>(c)) + 0.1f * fy);
        const float block = ((x / 5 + y / 7 + static_cast<int>(seed)) % 3 == 0) ? 0.3f : 0.0f;
        const float n = noise(static_cast<unsigned>(x), static_cast<unsigned>(y), static_cast<unsigned>(c), seed);
        img.at(x, y, c) = std::fmod(0.6f * smooth + block + 0.3f * n, 1.0f);
      }
  return img;
}

float mapAt(const FlipMaps& m, const std::vector<float>& v, int x, int y) {
  return v[static_cast<size_t>(y) * static_cast<size_t>(m.width) + static_cast<size_t>(x)];
}

// The synthetic pair of the reference-values test: 8-bit values (k / 255), so PNG keeps them.
inline Image syntheticPair(bool second) {
  const int w = 40, h = 28;
  Image img(w, h, {"R", "G", "B"});
  auto set = [&](int x, int y, int r, int g, int b) {
    img.at(x, y, 0) = static_cast<float>(r) / 255.0f;
    img.at(x, y, 1) = static_cast<float>(g) / 255.0f;
    img.at(x, y, 2) = static_cast<float>(b) / 255.0f;
  };
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      set(x, y, 6 * x, 9 * y, 128);                                        // smooth gradients
      if (x >= 4 && x < 12 && y >= 4 && y < 12) {                          // saturated block:
        if (second) set(x, y, 0, 0, 255); else set(x, y, 255, 0, 0);       // red -> blue
      }
      if (x >= 4 && x < 12 && y >= 16 && y < 24) {                         // green | magenta,
        const bool green = x < (second ? 9 : 8);                           // the edge moved
        if (green) set(x, y, 0, 255, 0); else set(x, y, 255, 0, 255);
      }
      if (second && x == 20 && y >= 4 && y < 24) set(x, y, 255, 255, 255);  // a thin line
      if (x >= 28 && x < 36 && y >= 4 && y < 24 && x >= (second ? 31 : 30))  // a shifted step
        set(x, y, 10, 10, 10);
      if (second && x == 24 && y == 14) set(x, y, 0, 0, 0);                  // one dark point
    }
  return img;
}

fs::path tempDir() {
  fs::path d = fs::temp_directory_path() / ("penumbra_flip_test_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::string errorOf(const Image& e, const Image& a, const CompareOptions& o) {
  try {
    compareImages(e, a, o, "e.png", "a.png");
  } catch (const InputError& err) {
    return err.what();
  }
  return "";
}

}  // namespace

TEST(Flip, DefaultPixelsPerDegreeIsThePapersObserver) {
  // 0.7 m from a 0.7 m wide 3840-pixel monitor: 3840 pixels over 0.7 m are 5486 px/m, and one
  // degree at 0.7 m is 0.7 * pi / 180 m.
  EXPECT_NEAR(kFlipDefaultPpd, 3840.0 / 0.7 * 0.7 * 3.14159265358979 / 180.0, 1e-9);
  EXPECT_NEAR(kFlipDefaultPpd, 67.02, 0.01);
  EXPECT_EQ(CompareOptions{}.ppd, kFlipDefaultPpd);
  EXPECT_EQ(CompareOptions{}.metric, Metric::kAbs);
}

TEST(Flip, IdenticalImagesAreZeroEverywhere) {
  const Image a = picture(40, 30, 1);
  const FlipMaps m = flipMaps(a, a);
  ASSERT_EQ(m.flip.size(), 40u * 30u);
  for (size_t i = 0; i < m.flip.size(); ++i) {
    EXPECT_EQ(m.flip[i], 0.0f) << i;
    EXPECT_EQ(m.colour[i], 0.0f) << i;
    EXPECT_EQ(m.feature[i], 0.0f) << i;
  }
}

TEST(Flip, UniformPairsMatchThePapersFormulasEverywhere) {
  // Both branches of the compression: below the knee (small differences) and above it.
  const std::vector<std::pair<V3, V3>> pairs = {
      {{0, 0, 0}, {1, 1, 1}},                                                      // black, white
      {{128 / 255.0, 128 / 255.0, 128 / 255.0}, {140 / 255.0, 140 / 255.0, 140 / 255.0}},  // mid greys
      {{128 / 255.0, 128 / 255.0, 128 / 255.0}, {130 / 255.0, 130 / 255.0, 130 / 255.0}},  // 2 levels
      {{200 / 255.0, 40 / 255.0, 40 / 255.0}, {40 / 255.0, 160 / 255.0, 60 / 255.0}},      // red, green
      {{0.2, 0.3, 0.9}, {0.25, 0.3, 0.8}},                                         // two blues
  };
  for (const auto& [ca, cb] : pairs) {
    const double expected = expectedUniformFlip(ca, cb);
    ASSERT_GT(expected, 0.0);
    ASSERT_LT(expected, 1.0);
    const FlipMaps m = flipMaps(uniform(24, 17, ca), uniform(24, 17, cb));
    // The border clamps (the edge pixel repeats), so a uniform image stays uniform to its edge.
    for (int y = 0; y < m.height; ++y)
      for (int x = 0; x < m.width; ++x) {
        ASSERT_NEAR(mapAt(m, m.flip, x, y), expected, 1e-4) << ca[0] << " vs " << cb[0] << " at " << x << "," << y;
        ASSERT_EQ(mapAt(m, m.feature, x, y), 0.0f) << x << "," << y;
      }
  }
  // Black against white is above the knee, two levels of grey far below it.
  EXPECT_GT(expectedUniformFlip({0, 0, 0}, {1, 1, 1}), 0.95);
  EXPECT_LT(expectedUniformFlip({128 / 255.0, 128 / 255.0, 128 / 255.0}, {130 / 255.0, 130 / 255.0, 130 / 255.0}), 0.1);
}

TEST(Flip, MatchesTheReferenceImplementationOnASyntheticPair) {
  // Values computed by NVIDIA's reference implementation (github.com/NVlabs/flip, FLIP.h of
  // commit 1eb247c, its C++ LDR path in float, run on PNGs of syntheticPair; not penumbra's
  // code): the pair exercises what uniform images cannot, namely the CSF filters' widths (a
  // saturated block, the gamut clamp between green and magenta), the edge and point detectors
  // (a moved edge, a thin line, one dark point) and the spread of the wide blue-yellow filter.
  struct Probe {
    int x, y;
    float flip;
  };
  const Image a = syntheticPair(false), b = syntheticPair(true);
  const struct {
    double ppd, mean;
    std::vector<Probe> probes;
  } cases[] = {
      {kFlipDefaultPpd, 0.2638493,
       {{8, 8, 0.964689f}, {4, 8, 0.878731f}, {12, 8, 0.687468f}, {8, 20, 0.965969f}, {9, 20, 0.772235f},
        {20, 14, 0.687240f}, {19, 14, 0.570013f}, {21, 14, 0.557500f}, {30, 14, 0.553520f}, {31, 14, 0.593585f},
        {32, 14, 0.440645f}, {24, 14, 0.209754f}, {23, 15, 0.099383f}, {16, 2, 0.093687f}, {0, 0, 0.060745f},
        {39, 27, 0.001523f}}},
      {20.0, 0.1669025,
       {{8, 8, 0.965083f}, {4, 8, 0.968889f}, {12, 8, 0.536154f}, {8, 20, 0.986299f}, {9, 20, 0.631938f},
        {20, 14, 0.965486f}, {19, 14, 0.338771f}, {21, 14, 0.325768f}, {30, 14, 0.958502f}, {31, 14, 0.241130f},
        {32, 14, 0.022185f}, {24, 14, 0.957526f}, {23, 15, 0.016679f}, {16, 2, 0.0f}, {0, 0, 0.0f},
        {39, 27, 0.0f}}},
  };
  for (const auto& c : cases) {
    const FlipMaps m = flipMaps(a, b, c.ppd);
    double sum = 0.0;
    for (float v : m.flip) sum += v;
    EXPECT_NEAR(sum / static_cast<double>(m.flip.size()), c.mean, 1e-5) << c.ppd;
    for (const Probe& p : c.probes)
      EXPECT_NEAR(mapAt(m, m.flip, p.x, p.y), p.flip, 2e-4) << c.ppd << ": " << p.x << "," << p.y;
  }
}

TEST(Flip, IsSymmetricInItsInputs) {
  const Image a = picture(37, 23, 2), b = picture(37, 23, 5);
  const FlipMaps ab = flipMaps(a, b), ba = flipMaps(b, a);
  ASSERT_EQ(ab.flip.size(), ba.flip.size());
  for (size_t i = 0; i < ab.flip.size(); ++i) {
    EXPECT_EQ(ab.flip[i], ba.flip[i]) << i;
    EXPECT_EQ(ab.colour[i], ba.colour[i]) << i;
    EXPECT_EQ(ab.feature[i], ba.feature[i]) << i;
  }
}

TEST(Flip, ValuesAreInTheUnitIntervalAndCombineAsThePaperSays) {
  const Image a = picture(48, 32, 3), b = picture(48, 32, 4);
  for (double ppd : {kFlipDefaultPpd, 10.0, 150.0}) {
    const FlipMaps m = flipMaps(a, b, ppd);
    for (size_t i = 0; i < m.flip.size(); ++i) {
      ASSERT_GE(m.colour[i], 0.0f);
      ASSERT_LE(m.colour[i], 1.0f);
      ASSERT_GE(m.feature[i], 0.0f);
      ASSERT_LE(m.feature[i], 1.0f);
      ASSERT_GE(m.flip[i], 0.0f);
      ASSERT_LE(m.flip[i], 1.0f);
      // FLIP = dE_c ^ (1 - dE_f): features only raise the colour difference.
      ASSERT_NEAR(m.flip[i], std::pow(m.colour[i], 1.0 - m.feature[i]), 1e-6);
      ASSERT_GE(m.flip[i] + 1e-7f, m.colour[i]);
    }
  }
}

TEST(Flip, LargerContrastGivesALargerValue) {
  double previous = 0.0;
  for (double d : {0.005, 0.01, 0.02, 0.05, 0.1, 0.2, 0.3, 0.45}) {
    const FlipMaps m = flipMaps(uniform(8, 8, {0.5, 0.5, 0.5}), uniform(8, 8, {0.5 + d, 0.5 + d, 0.5 + d}));
    EXPECT_GT(m.flip[27], previous) << d;
    previous = m.flip[27];
  }
}

TEST(Flip, FineDetailMattersLessFurtherAway) {
  // A one-pixel checkerboard of black and white against the grey of the same mean light:
  // at the paper's 67 ppd it is near the eye's resolution, at 5 ppd it is plainly visible.
  Image checker(32, 32, {"R", "G", "B"});
  for (int y = 0; y < 32; ++y)
    for (int x = 0; x < 32; ++x)
      for (int c = 0; c < 3; ++c) checker.at(x, y, c) = static_cast<float>((x + y) % 2);
  const double meanGrey = 1.055 * std::pow(0.5, 1.0 / 2.4) - 0.055;  // linear 0.5, encoded
  const Image grey = uniform(32, 32, {meanGrey, meanGrey, meanGrey});
  const FlipMaps near = flipMaps(checker, grey, 5.0), far = flipMaps(checker, grey, kFlipDefaultPpd),
                 farther = flipMaps(checker, grey, 200.0);
  const float n = mapAt(near, near.colour, 16, 16), f = mapAt(far, far.colour, 16, 16),
              ff = mapAt(farther, farther.colour, 16, 16);
  EXPECT_GT(n, f);
  EXPECT_GT(f, ff);
  EXPECT_LT(mapAt(farther, farther.flip, 16, 16), mapAt(near, near.flip, 16, 16));
  // And far below black against the grey, which the filters cannot average away.
  EXPECT_LT(mapAt(far, far.flip, 16, 16), 0.5 * expectedUniformFlip({0, 0, 0}, {meanGrey, meanGrey, meanGrey}));
}

TEST(Flip, AThinLineCountsMoreThanItsColourAlone) {
  // A one-pixel line of 0.7 on grey 0.5: the CSF filters spread it (its colour term is below
  // that of the whole image turning 0.7), and the feature term raises it again.
  const Image base = uniform(33, 33, {0.5, 0.5, 0.5});
  Image line = base;
  for (int y = 0; y < 33; ++y)
    for (int c = 0; c < 3; ++c) line.at(16, y, c) = 0.7f;
  const FlipMaps m = flipMaps(base, line);
  const double wholeImage = expectedUniformFlip({0.5, 0.5, 0.5}, {0.7, 0.7, 0.7});
  const float colour = mapAt(m, m.colour, 16, 16), feature = mapAt(m, m.feature, 16, 16);
  EXPECT_LT(colour, wholeImage);
  EXPECT_GT(feature, 0.1f);
  EXPECT_GT(mapAt(m, m.flip, 16, 16), colour * 1.2f);
  // The line stands out: its value is the largest of its row.
  for (int x = 0; x < 33; ++x)
    if (x != 16) {
      EXPECT_LT(mapAt(m, m.flip, x, 16), mapAt(m, m.flip, 16, 16)) << x;
    }
}

TEST(Flip, AShiftedEdgeCountsMoreThanASmallUniformChangeAndStaysLocal) {
  // A black | white step at x = 32 against the same step at x = 33.
  Image e(64, 12, {"R", "G", "B"}), a(64, 12, {"R", "G", "B"});
  for (int y = 0; y < 12; ++y)
    for (int x = 0; x < 64; ++x)
      for (int c = 0; c < 3; ++c) {
        e.at(x, y, c) = x >= 32 ? 1.0f : 0.0f;
        a.at(x, y, c) = x >= 33 ? 1.0f : 0.0f;
      }
  const FlipMaps edge = flipMaps(e, a);
  const FlipMaps small = flipMaps(uniform(64, 12, {0.5, 0.5, 0.5}), uniform(64, 12, {0.52, 0.52, 0.52}));
  EXPECT_GT(mapAt(edge, edge.flip, 32, 6), 0.5f);
  EXPECT_GT(mapAt(edge, edge.flip, 32, 6), 5.0f * mapAt(small, small.flip, 32, 6));
  // Beyond the filters' reach (radius 10 for the CSF, 9 for the features at 67 ppd) the two
  // images are the same: exactly 0.
  for (int y = 0; y < 12; ++y)
    for (int x : {0, 5, 21, 44, 63}) EXPECT_EQ(mapAt(edge, edge.flip, x, y), 0.0f) << x << "," << y;
}

TEST(Flip, TheBorderClampsLikeReplicatedEdgePixels) {
  // Clamping the filters' coordinates is the same as padding the image with copies of its edge
  // pixels: FLIP of the padded pair, cropped, is FLIP of the pair.
  const int w = 21, h = 15, pad = 25;  // wider than every kernel's radius at 67 ppd
  const Image a = picture(w, h, 6), b = picture(w, h, 7);
  auto padded = [&](const Image& img) {
    Image p(w + 2 * pad, h + 2 * pad, {"R", "G", "B"});
    for (int y = 0; y < p.height(); ++y)
      for (int x = 0; x < p.width(); ++x)
        for (int c = 0; c < 3; ++c)
          p.at(x, y, c) = img.at(std::clamp(x - pad, 0, w - 1), std::clamp(y - pad, 0, h - 1), c);
    return p;
  };
  const FlipMaps m = flipMaps(a, b), mp = flipMaps(padded(a), padded(b));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      ASSERT_NEAR(mapAt(m, m.flip, x, y), mapAt(mp, mp.flip, x + pad, y + pad), 1e-5) << x << "," << y;
}

TEST(Flip, RefusesWhatItCannotCompare) {
  EXPECT_THROW(flipMaps(uniform(4, 4, {0, 0, 0}), uniform(4, 5, {0, 0, 0})), InputError);
  EXPECT_THROW(flipMaps(Image(4, 4, {"Y"}), Image(4, 4, {"Y"})), InputError);
  EXPECT_THROW(flipMaps(uniform(4, 4, {0, 0, 0}), uniform(4, 4, {0, 0, 0}), 0.5), InputError);
  EXPECT_THROW(flipMaps(uniform(4, 4, {0, 0, 0}), uniform(4, 4, {0, 0, 0}), std::nan("")), InputError);
  EXPECT_NO_THROW(flipMaps(uniform(1, 1, {0, 0, 0}), uniform(1, 1, {1, 1, 1}), kFlipMaxPpd));
}

// ---- --metric flip in compareImages and compareFiles.

TEST(CompareFlip, StatisticsAreOverTheFlipValues) {
  const Image e = picture(30, 20, 8), a = picture(30, 20, 9);
  CompareOptions o;
  o.metric = Metric::kFlip;
  o.maxDiff = 0.2;
  const CompareResult r = compareImages(e, a, o);
  const FlipMaps m = flipMaps(e, a);
  EXPECT_EQ(r.channels, (std::vector<std::string>{"R", "G", "B"}));
  EXPECT_EQ(r.pixels, 600);
  int64_t above = 0;
  double sum = 0.0, top = 0.0;
  for (int y = 0; y < 20; ++y)
    for (int x = 0; x < 30; ++x) {
      const float v = mapAt(m, m.flip, x, y);
      EXPECT_EQ(r.difference.at(x, y, 0), v);
      above += v > 0.2f ? 1 : 0;
      sum += v;
      top = std::max(top, static_cast<double>(v));
    }
  ASSERT_GT(above, 0);
  EXPECT_EQ(r.above, above);
  EXPECT_DOUBLE_EQ(r.fraction, static_cast<double>(above) / 600.0);
  EXPECT_NEAR(r.mean, sum / 600.0, 1e-9);
  EXPECT_DOUBLE_EQ(r.max, top);
  EXPECT_FALSE(r.pass);
  o.maxFraction = r.fraction;
  EXPECT_TRUE(compareImages(e, a, o).pass);
  // The same pair by absolute difference is another figure.
  EXPECT_NE(compareImages(e, a, CompareOptions{}).max, r.max);
  const std::string line = summaryLine(r, o);
  EXPECT_NE(line.find("; metric flip at 67.02 ppd"), std::string::npos) << line;
  EXPECT_NE(summaryLine(compareImages(e, a, {}), {}).find("; metric abs"), std::string::npos);
  o.ppd = 20.0;
  EXPECT_NE(compareImages(e, a, o).max, r.max);  // the viewing distance matters
  EXPECT_NE(summaryLine(r, o).find("metric flip at 20 ppd"), std::string::npos);
}

TEST(CompareFlip, TheMaskLeavesPixelsOutOfTheStatisticsNotOutOfFlip) {
  // Left half background (A = 0) in both, with different colours there; right half covered and
  // equal. FLIP's filters carry the background's difference a few pixels into the right half.
  Image e(40, 10, {"R", "G", "B", "A"}, 0.5f), a = e;
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 40; ++x) {
      e.at(x, y, 3) = a.at(x, y, 3) = x >= 20 ? 1.0f : 0.0f;
      if (x < 20) a.at(x, y, 0) = 0.9f;
    }
  CompareOptions o;
  o.metric = Metric::kFlip;
  o.maskCoverage = true;
  const CompareResult r = compareImages(e, a, o);
  const FlipMaps m = flipMaps(e, a);
  EXPECT_EQ(r.pixels, 200);
  for (int y = 0; y < 10; ++y)
    for (int x = 0; x < 40; ++x) {
      EXPECT_EQ(r.difference.at(x, y, 1), x >= 20 ? 1.0f : 0.0f);
      if (x >= 20) {
        EXPECT_EQ(r.difference.at(x, y, 0), mapAt(m, m.flip, x, y)) << x;
      }
    }
  EXPECT_GT(r.difference.at(20, 5, 0), 0.0f);  // next to the background's change
  EXPECT_EQ(r.difference.at(39, 5, 0), 0.0f);  // out of the filters' reach
  double top = 0.0, sum = 0.0;
  for (int y = 0; y < 10; ++y)
    for (int x = 20; x < 40; ++x) {
      top = std::max(top, static_cast<double>(mapAt(m, m.flip, x, y)));
      sum += mapAt(m, m.flip, x, y);
    }
  EXPECT_DOUBLE_EQ(r.max, top);
  EXPECT_NEAR(r.mean, sum / 200.0, 1e-9);
  // Unmasked, the background's own difference counts.
  o.maskCoverage = false;
  EXPECT_GT(compareImages(e, a, o).mean, 2.0 * r.mean);
  o.maskCoverage = true;
  // A change of coverage counts as today: the coverage difference where it is the larger.
  Image a2 = e;
  a2.at(25, 5, 3) = 0.0f;
  const CompareResult c = compareImages(e, a2, o);
  EXPECT_EQ(c.difference.at(25, 5, 0), 1.0f);
}

TEST(CompareFlip, RefusesImagesWithoutColourAndOtherChannels) {
  CompareOptions o;
  o.metric = Metric::kFlip;
  const std::string grey = errorOf(Image(4, 4, {"Y"}), Image(4, 4, {"Y"}), o);
  EXPECT_NE(grey.find("e.png: --metric flip needs colour channels R, G, B"), std::string::npos) << grey;
  const Image rgba = picture(4, 4, 1);
  o.channels = {"R"};
  EXPECT_NE(errorOf(rgba, rgba, o).find("--channel R"), std::string::npos) << errorOf(rgba, rgba, o);
  o.channels = {"B", "R", "G"};
  EXPECT_EQ(errorOf(rgba, rgba, o), "");
  o.channels = {};
  o.ppd = 0.25;
  EXPECT_NE(errorOf(rgba, rgba, o).find("--ppd"), std::string::npos);
}

TEST(CompareFlip, FilesPngWorksExrIsRefusedNamingTheFile) {
  const fs::path d = tempDir();
  const Image e = picture(12, 9, 2);
  Image a = e;
  a.at(6, 4, 1) = 1.0f - a.at(6, 4, 1);
  writePng((d / "e.png").string(), e, PngEncoding::kDisplayColor);
  writePng((d / "a.png").string(), a, PngEncoding::kDisplayColor);
  writeExr((d / "e.exr").string(), e);
  writeExr((d / "a.exr").string(), a);
  CompareOptions o;
  o.metric = Metric::kFlip;
  o.maxDiff = 0.05;
  EXPECT_TRUE(compareFiles((d / "e.png").string(), (d / "e.png").string(), o).result.pass);
  const FileComparison c = compareFiles((d / "e.png").string(), (d / "a.png").string(), o);
  EXPECT_FALSE(c.result.pass);
  // The report names the metric and still holds its three images.
  const std::string html = reportHtml(c, o);
  EXPECT_NE(html.find("<th>metric</th><td>flip at 67.02 ppd</td>"), std::string::npos);
  size_t images = 0;
  for (size_t at = html.find("src=\"data:image/png;base64,"); at != std::string::npos;
       at = html.find("src=\"data:image/png;base64,", at + 1))
    ++images;
  EXPECT_EQ(images, 3u);
  try {
    compareFiles((d / "e.exr").string(), (d / "a.exr").string(), o);
    ADD_FAILURE() << "EXR accepted";
  } catch (const InputError& err) {
    const std::string m = err.what();
    EXPECT_NE(m.find("e.exr: --metric flip"), std::string::npos) << m;
    EXPECT_EQ(m.find('\n'), std::string::npos) << m;
  }
  o.metric = Metric::kAbs;
  EXPECT_NO_THROW(compareFiles((d / "e.exr").string(), (d / "a.exr").string(), o));
}

}  // namespace penumbra::compare
