// Error metrics of `penumbra bench`.
#include "bench/bench_metrics.h"

#include <algorithm>
#include <cmath>

#include "core/error.h"

namespace penumbra::bench {

const char* quantityName(Quantity q) { return q == Quantity::kIrradianceRatio ? "irradiance_ratio" : "att"; }
Quantity parseQuantity(const std::string& name) {
  return name == quantityName(Quantity::kIrradianceRatio) ? Quantity::kIrradianceRatio : Quantity::kAtt;
}

namespace {

int coverageChannel(const Image& img) {
  int a = img.channelIndex("A");
  PENUMBRA_CHECK(a > 0, "a shadow-factor image needs a coverage channel A after the factor");
  return a;
}

void checkSameSize(const Image& a, const Image& b) {
  PENUMBRA_CHECK(a.width() == b.width() && a.height() == b.height(), "bench images differ in size");
}

// refIrr may be null: no irradiance error.
ErrorMetrics errors(const Image& method, const Image& refAtt, const Image* refIrr) {
  checkSameSize(method, refAtt);
  if (refIrr) checkSameSize(method, *refIrr);
  const int am = coverageChannel(method), ar = coverageChannel(refAtt), ai = refIrr ? coverageChannel(*refIrr) : 0;
  ErrorMetrics m;
  std::vector<double> abs;
  abs.reserve(static_cast<size_t>(method.width()) * method.height());
  double sum = 0.0, sumSq = 0.0, sumPen = 0.0, sumIrr = 0.0;
  int64_t irrPixels = 0;
  for (int y = 0; y < method.height(); ++y)
    for (int x = 0; x < method.width(); ++x) {
      if (method.at(x, y, am) <= 0.0f || refAtt.at(x, y, ar) <= 0.0f) continue;
      const double v = method.at(x, y, 0), ref = refAtt.at(x, y, 0);
      const double e = std::abs(v - ref);
      abs.push_back(e);
      sum += e;
      sumSq += e * e;
      m.max = std::max(m.max, e);
      if (ref > kPenumbraLow && ref < kPenumbraHigh) {
        sumPen += e;
        ++m.penumbraPixels;
      }
      if (refIrr && refIrr->at(x, y, ai) > 0.0f) {
        sumIrr += std::abs(v - refIrr->at(x, y, 0));
        ++irrPixels;
      }
    }
  m.pixels = static_cast<int64_t>(abs.size());
  if (m.pixels == 0) return m;
  const double n = static_cast<double>(m.pixels);
  m.mae = sum / n;
  m.rmse = std::sqrt(sumSq / n);
  m.p99 = nearestRankPercentile(std::move(abs), 0.99);
  m.penumbraMae = m.penumbraPixels > 0 ? sumPen / static_cast<double>(m.penumbraPixels) : 0.0;
  m.irrMae = irrPixels > 0 ? sumIrr / static_cast<double>(irrPixels) : 0.0;
  return m;
}

}  // namespace

ErrorMetrics computeErrors(const Image& method, const Image& refAtt, const Image& refIrr) {
  return errors(method, refAtt, &refIrr);
}

ErrorMetrics computeErrors(const Image& method, const Image& refAtt) { return errors(method, refAtt, nullptr); }

Image differenceImage(const Image& method, const Image& refAtt, float scale) {
  checkSameSize(method, refAtt);
  const int am = coverageChannel(method), ar = coverageChannel(refAtt);
  Image out(method.width(), method.height(), {"Y"});
  for (int y = 0; y < method.height(); ++y)
    for (int x = 0; x < method.width(); ++x)
      if (method.at(x, y, am) > 0.0f && refAtt.at(x, y, ar) > 0.0f)
        out.at(x, y, 0) = scale * std::abs(method.at(x, y, 0) - refAtt.at(x, y, 0));
  return out;
}

}  // namespace penumbra::bench
