// nearestRankPercentile: one nth_element. interpolatedQuantile and quartiles: one sort.
#include "core/percentile.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <utility>

namespace penumbra {

namespace {

// Type-7 quantile of values already sorted ascending, not empty.
double sortedQuantile(const std::vector<double>& v, double q) {
  const double pos = std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size() - 1);
  const size_t lo = static_cast<size_t>(std::floor(pos));
  const size_t hi = std::min(lo + 1, v.size() - 1);
  const double f = pos - static_cast<double>(lo);
  return f == 0.0 ? v[lo] : v[lo] + f * (v[hi] - v[lo]);
}

}  // namespace

double nearestRankPercentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  size_t rank = static_cast<size_t>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size())));
  size_t k = rank == 0 ? 0 : rank - 1;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

double interpolatedQuantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  return sortedQuantile(v, q);
}

double median(std::vector<double> v) { return interpolatedQuantile(std::move(v), 0.5); }

Quartiles quartiles(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  return {sortedQuantile(v, 0.25), sortedQuantile(v, 0.5), sortedQuantile(v, 0.75), v.front(), v.back()};
}

}  // namespace penumbra
