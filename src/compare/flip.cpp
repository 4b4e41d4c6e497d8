// LDR-FLIP: CSF-filtered colour (Hunt-adjusted L*a*b*, HyAB) and edge / point features, combined per pixel.
#include "compare/flip.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <string>

#include "core/error.h"

namespace penumbra::compare {

namespace {

constexpr double kPi = 3.14159265358979323846;

// The paper's parameters.
constexpr double kQc = 0.7;   // colour: exponent applied to the HyAB distance
constexpr double kPc = 0.4;   // colour: the knee of the compression, as a fraction of cmax
constexpr double kPt = 0.95;  // colour: the compressed value at the knee
constexpr double kQf = 0.5;   // feature: exponent applied to the feature difference
constexpr double kW = 0.082;  // feature: peak-to-trough width of the edge detector, degrees

// The contrast sensitivity functions of the three opponent channels, each a sum of (at most)
// two Gaussians a * sqrt(pi / b) * exp(-pi^2 r^2 / b), r in degrees and b in degrees^2 (the
// paper's Table 1; a = 0 means the second Gaussian is absent).
struct Csf {
  double a1, b1, a2, b2;
};
constexpr Csf kCsfAchromatic{1.0, 0.0047, 0.0, 1e-5};
constexpr Csf kCsfRedGreen{1.0, 0.0053, 0.0, 1e-5};
constexpr Csf kCsfBlueYellow{34.1, 0.04, 13.5, 0.025};
constexpr double kLargestB = 0.04;  // the widest of the six Gaussians

using Vec3 = std::array<double, 3>;
using Mat3 = std::array<Vec3, 3>;

Vec3 mul(const Mat3& m, const Vec3& v) {
  return {m[0][0] * v[0] + m[0][1] * v[1] + m[0][2] * v[2], m[1][0] * v[0] + m[1][1] * v[1] + m[1][2] * v[2],
          m[2][0] * v[0] + m[2][1] * v[1] + m[2][2] * v[2]};
}

// Linear sRGB (D65) to CIE XYZ, Y of white = 1: the matrix the reference implementation uses.
constexpr Mat3 kRgbToXyz{{{10135552.0 / 24577794.0, 8788810.0 / 24577794.0, 4435075.0 / 24577794.0},
                          {2613072.0 / 12288897.0, 8788810.0 / 12288897.0, 887015.0 / 12288897.0},
                          {1425312.0 / 73733382.0, 8788810.0 / 73733382.0, 70074185.0 / 73733382.0}}};

Mat3 inverse(const Mat3& m) {
  const double c00 = m[1][1] * m[2][2] - m[1][2] * m[2][1], c01 = m[1][2] * m[2][0] - m[1][0] * m[2][2],
               c02 = m[1][0] * m[2][1] - m[1][1] * m[2][0];
  const double det = m[0][0] * c00 + m[0][1] * c01 + m[0][2] * c02;
  return {{{c00 / det, (m[0][2] * m[2][1] - m[0][1] * m[2][2]) / det, (m[0][1] * m[1][2] - m[0][2] * m[1][1]) / det},
           {c01 / det, (m[0][0] * m[2][2] - m[0][2] * m[2][0]) / det, (m[0][2] * m[1][0] - m[0][0] * m[1][2]) / det},
           {c02 / det, (m[0][1] * m[2][0] - m[0][0] * m[2][1]) / det, (m[0][0] * m[1][1] - m[0][1] * m[1][0]) / det}}};
}

const Mat3& xyzToRgb() {
  static const Mat3 m = inverse(kRgbToXyz);
  return m;
}

// The reference white (D65): XYZ of linear RGB (1, 1, 1).
const Vec3& white() {
  static const Vec3 w = mul(kRgbToXyz, {1.0, 1.0, 1.0});
  return w;
}

double srgbToLinear(double v) { return v <= 0.04045 ? v / 12.92 : std::pow((v + 0.055) / 1.055, 2.4); }

// YCxCz (Johnson and Fairchild's linearised L*a*b*): Y in [-16, 100] for in-gamut colours.
Vec3 xyzToYcxcz(const Vec3& xyz) {
  const double x = xyz[0] / white()[0], y = xyz[1] / white()[1], z = xyz[2] / white()[2];
  return {116.0 * y - 16.0, 500.0 * (x - y), 200.0 * (y - z)};
}

Vec3 ycxczToXyz(const Vec3& c) {
  const double y = (c[0] + 16.0) / 116.0;
  return {(y + c[1] / 500.0) * white()[0], y * white()[1], (y - c[2] / 200.0) * white()[2]};
}

// CIE L*a*b* (L* in [0, 100]) with the Hunt adjustment: a* and b* scaled by L* / 100.
Vec3 xyzToHuntLab(const Vec3& xyz) {
  constexpr double d = 6.0 / 29.0;
  auto f = [&](double t) { return t > d * d * d ? std::cbrt(t) : t / (3.0 * d * d) + 4.0 / 29.0; };
  const double fx = f(xyz[0] / white()[0]), fy = f(xyz[1] / white()[1]), fz = f(xyz[2] / white()[2]);
  const double l = 116.0 * fy - 16.0;
  return {l, 0.01 * l * 500.0 * (fx - fy), 0.01 * l * 200.0 * (fy - fz)};
}

// HyAB: city-block in lightness, Euclidean in the chroma plane.
double hyab(const Vec3& p, const Vec3& q) {
  return std::abs(p[0] - q[0]) + std::hypot(p[1] - q[1], p[2] - q[2]);
}

// cmax: HyAB ^ qc between linear green and blue, the largest in the sRGB gamut.
double colourMax() {
  static const double c = std::pow(
      hyab(xyzToHuntLab(mul(kRgbToXyz, {0.0, 1.0, 0.0})), xyzToHuntLab(mul(kRgbToXyz, {0.0, 0.0, 1.0}))), kQc);
  return c;
}

// One channel of an image, row-major.
struct Plane {
  int w = 0, h = 0;
  std::vector<float> v;
  Plane(int width, int height) : w(width), h(height), v(static_cast<size_t>(width) * height) {}
  float& at(int x, int y) { return v[static_cast<size_t>(y) * w + x]; }
  float at(int x, int y) const { return v[static_cast<size_t>(y) * w + x]; }
};

// A symmetric-length 1D kernel: weights for offsets -radius .. radius.
struct Kernel {
  int radius = 0;
  std::vector<double> w;
  bool zeroSum = false;  // weights sum to 0: convolve the differences to the centre value
  double at(int offset) const { return w[static_cast<size_t>(offset + radius)]; }
};

// Convolves along x (alongX) or y, the coordinate clamped to the image (edge pixel repeated).
// A zero-sum kernel is applied to v(x + k) - v(x), which is the same sum and exactly 0 where
// the image is uniform.
Plane convolve(const Plane& in, const Kernel& k, bool alongX) {
  Plane out(in.w, in.h);
  const int r = k.radius;
  if (alongX) {
    std::vector<double> line(static_cast<size_t>(in.w + 2 * r));
    for (int y = 0; y < in.h; ++y) {
      for (int i = -r; i < in.w + r; ++i) line[static_cast<size_t>(i + r)] = in.at(std::clamp(i, 0, in.w - 1), y);
      for (int x = 0; x < in.w; ++x) {
        const double* p = &line[static_cast<size_t>(x)];
        const double centre = k.zeroSum ? p[r] : 0.0;
        double sum = 0.0;
        for (int o = 0; o <= 2 * r; ++o) sum += k.w[static_cast<size_t>(o)] * (p[o] - centre);
        out.at(x, y) = static_cast<float>(sum);
      }
    }
    return out;
  }
  std::vector<double> sum(static_cast<size_t>(in.w));
  for (int y = 0; y < in.h; ++y) {
    std::fill(sum.begin(), sum.end(), 0.0);
    const float* centre = &in.v[static_cast<size_t>(y) * in.w];
    for (int o = -r; o <= r; ++o) {
      const float* row = &in.v[static_cast<size_t>(std::clamp(y + o, 0, in.h - 1)) * in.w];
      const double w = k.at(o);
      if (k.zeroSum)
        for (int x = 0; x < in.w; ++x) sum[static_cast<size_t>(x)] += w * (static_cast<double>(row[x]) - centre[x]);
      else
        for (int x = 0; x < in.w; ++x) sum[static_cast<size_t>(x)] += w * row[x];
    }
    for (int x = 0; x < in.w; ++x) out.at(x, y) = static_cast<float>(sum[static_cast<size_t>(x)]);
  }
  return out;
}

Plane separable(const Plane& in, const Kernel& kx, const Kernel& ky) {
  return convolve(convolve(in, kx, true), ky, false);
}

// The 1D factor exp(-pi^2 (x / ppd)^2 / b) of a CSF Gaussian, normalised to sum 1; `sum` gets
// the sum before normalisation.
Kernel csfFactor(double b, double ppd, int radius, double& sum) {
  Kernel k;
  k.radius = radius;
  sum = 0.0;
  for (int o = -radius; o <= radius; ++o) {
    const double x = o / ppd;  // degrees
    k.w.push_back(std::exp(-kPi * kPi * x * x / b));
    sum += k.w.back();
  }
  for (double& v : k.w) v /= sum;
  return k;
}

// Filters one opponent channel by its CSF, the 2D kernel sum_i a_i sqrt(pi / b_i) g_i(x) g_i(y)
// normalised to sum 1, as the weighted sum of separable passes of the normalised factors.
Plane csfFilter(const Plane& in, const Csf& csf, double ppd, int radius) {
  double s1 = 0.0, s2 = 0.0;
  const Kernel k1 = csfFactor(csf.b1, ppd, radius, s1);
  Plane out = separable(in, k1, k1);
  if (csf.a2 == 0.0) return out;
  const Kernel k2 = csfFactor(csf.b2, ppd, radius, s2);
  const Plane second = separable(in, k2, k2);
  const double m1 = csf.a1 * std::sqrt(kPi / csf.b1) * s1 * s1, m2 = csf.a2 * std::sqrt(kPi / csf.b2) * s2 * s2;
  for (size_t i = 0; i < out.v.size(); ++i)
    out.v[i] = static_cast<float>((m1 * out.v[i] + m2 * static_cast<double>(second.v[i])) / (m1 + m2));
  return out;
}

// The feature detectors' 1D kernels at standard deviation sd pixels: the Gaussian (sum 1), its
// first derivative and its second (positive weights sum to 1, negative ones to -1).
struct FeatureKernels {
  Kernel gauss, first, second;
};

FeatureKernels featureKernels(double ppd) {
  const double sd = 0.5 * kW * ppd;
  const int radius = static_cast<int>(std::ceil(3.0 * sd));
  FeatureKernels f;
  for (Kernel* k : {&f.gauss, &f.first, &f.second}) k->radius = radius;
  f.first.zeroSum = f.second.zeroSum = true;
  double gSum = 0.0, pos1 = 0.0, neg1 = 0.0, pos2 = 0.0, neg2 = 0.0;
  for (int o = -radius; o <= radius; ++o) {
    const double x = o, g = std::exp(-x * x / (2.0 * sd * sd));
    const double d1 = -x * g, d2 = (x * x / (sd * sd) - 1.0) * g;
    f.gauss.w.push_back(g);
    f.first.w.push_back(d1);
    f.second.w.push_back(d2);
    gSum += g;
    (d1 > 0.0 ? pos1 : neg1) += std::abs(d1);
    (d2 > 0.0 ? pos2 : neg2) += std::abs(d2);
  }
  for (double& v : f.gauss.w) v /= gSum;
  for (double& v : f.first.w) v /= v > 0.0 ? pos1 : neg1;
  for (double& v : f.second.w) v /= v > 0.0 ? pos2 : neg2;
  return f;
}

// An image's three YCxCz planes and its normalised achromatic plane (Y / Y_white, in [0, 1]).
struct Opponent {
  Plane y, cx, cz, achromatic;
  Opponent(int w, int h) : y(w, h), cx(w, h), cz(w, h), achromatic(w, h) {}
};

Opponent toOpponent(const Image& img, const std::string& name) {
  int c[3];
  const char* names[3] = {"R", "G", "B"};
  for (int k = 0; k < 3; ++k) {
    c[k] = img.channelIndex(names[k]);
    if (c[k] < 0) throw InputError(name + ": --metric flip needs colour channels R, G, B");
  }
  Opponent o(img.width(), img.height());
  for (int y = 0; y < img.height(); ++y)
    for (int x = 0; x < img.width(); ++x) {
      Vec3 rgb;
      for (int k = 0; k < 3; ++k) {
        const float v = img.at(x, y, c[k]);
        rgb[static_cast<size_t>(k)] = srgbToLinear(std::isnan(v) ? 0.0 : std::clamp(static_cast<double>(v), 0.0, 1.0));
      }
      const Vec3 ycc = xyzToYcxcz(mul(kRgbToXyz, rgb));
      o.y.at(x, y) = static_cast<float>(ycc[0]);
      o.cx.at(x, y) = static_cast<float>(ycc[1]);
      o.cz.at(x, y) = static_cast<float>(ycc[2]);
      o.achromatic.at(x, y) = static_cast<float>((ycc[0] + 16.0) / 116.0);
    }
  return o;
}

// The colour pipeline's per-pixel Hunt-adjusted L*a*b* after the CSF filters and the clamp to
// the sRGB gamut.
std::vector<Vec3> filteredLab(const Opponent& o, double ppd) {
  const int radius = static_cast<int>(std::ceil(3.0 * std::sqrt(kLargestB / (2.0 * kPi * kPi)) * ppd));
  const Plane y = csfFilter(o.y, kCsfAchromatic, ppd, radius);
  const Plane cx = csfFilter(o.cx, kCsfRedGreen, ppd, radius);
  const Plane cz = csfFilter(o.cz, kCsfBlueYellow, ppd, radius);
  std::vector<Vec3> lab(y.v.size());
  for (size_t i = 0; i < lab.size(); ++i) {
    Vec3 rgb = mul(xyzToRgb(), ycxczToXyz({y.v[i], cx.v[i], cz.v[i]}));
    for (double& v : rgb) v = std::clamp(v, 0.0, 1.0);
    lab[i] = xyzToHuntLab(mul(kRgbToXyz, rgb));
  }
  return lab;
}

// The edge and point strengths of the achromatic plane: |gradient| and |second derivatives|
// of the Gaussian-filtered image, per pixel.
struct Features {
  std::vector<float> edge, point;
};

Features features(const Plane& achromatic, const FeatureKernels& k) {
  const Plane firstX = convolve(achromatic, k.first, true), secondX = convolve(achromatic, k.second, true);
  const Plane gaussX = convolve(achromatic, k.gauss, true);
  const Plane ex = convolve(firstX, k.gauss, false), px = convolve(secondX, k.gauss, false);
  const Plane ey = convolve(gaussX, k.first, false), py = convolve(gaussX, k.second, false);
  Features f;
  f.edge.resize(ex.v.size());
  f.point.resize(ex.v.size());
  for (size_t i = 0; i < ex.v.size(); ++i) {
    f.edge[i] = static_cast<float>(std::hypot(static_cast<double>(ex.v[i]), static_cast<double>(ey.v[i])));
    f.point[i] = static_cast<float>(std::hypot(static_cast<double>(px.v[i]), static_cast<double>(py.v[i])));
  }
  return f;
}

}  // namespace

FlipMaps flipMaps(const Image& reference, const Image& test, double ppd) {
  if (reference.width() != test.width() || reference.height() != test.height())
    throw InputError("--metric flip: the images differ in size");
  if (!(ppd >= kFlipMinPpd && ppd <= kFlipMaxPpd))
    throw InputError("--ppd must be in [1, 1000]");  // kFlipMinPpd, kFlipMaxPpd
  static_assert(kFlipMinPpd == 1.0 && kFlipMaxPpd == 1000.0, "the message above states them");
  // Step 1: sRGB -> linear RGB -> XYZ -> YCxCz, and the achromatic channel.
  const Opponent ro = toOpponent(reference, "reference"), to = toOpponent(test, "test");

  // Step 2 (colour): CSF filters, clamp to the gamut, Hunt-adjusted L*a*b*.
  const std::vector<Vec3> rl = filteredLab(ro, ppd), tl = filteredLab(to, ppd);

  // Step 3 (features): edge and point strengths of each image's achromatic channel.
  const FeatureKernels fk = featureKernels(ppd);
  const Features rf = features(ro.achromatic, fk), tf = features(to.achromatic, fk);

  FlipMaps m;
  m.width = reference.width();
  m.height = reference.height();
  const size_t n = rl.size();
  m.colour.resize(n);
  m.feature.resize(n);
  m.flip.resize(n);
  const double cmax = colourMax(), knee = kPc * cmax;
  for (size_t i = 0; i < n; ++i) {
    // Step 4: HyAB ^ qc, compressed to [0, 1]: [0, knee) -> [0, pt), [knee, cmax] -> [pt, 1].
    const double e = std::pow(hyab(rl[i], tl[i]), kQc);
    const double colour = e < knee ? e * (kPt / knee) : kPt + (e - knee) / (cmax - knee) * (1.0 - kPt);
    // Step 5: the larger of the edge and point differences, over its largest value sqrt(2),
    // to the power qf.
    const double edge = std::abs(static_cast<double>(rf.edge[i]) - tf.edge[i]);
    const double point = std::abs(static_cast<double>(rf.point[i]) - tf.point[i]);
    const double feature = std::pow(std::max(edge, point) / std::sqrt(2.0), kQf);
    // Step 6: features raise the colour difference's weight: dE_c ^ (1 - dE_f).
    m.colour[i] = static_cast<float>(colour);
    m.feature[i] = static_cast<float>(feature);
    m.flip[i] = static_cast<float>(std::pow(colour, 1.0 - feature));
  }
  return m;
}

}  // namespace penumbra::compare
