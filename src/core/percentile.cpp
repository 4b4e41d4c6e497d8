// nearestRankPercentile: one nth_element.
#include "core/percentile.h"

#include <algorithm>
#include <cmath>
#include <cstddef>

namespace penumbra {

double nearestRankPercentile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  size_t rank = static_cast<size_t>(std::ceil(std::clamp(q, 0.0, 1.0) * static_cast<double>(v.size())));
  size_t k = rank == 0 ? 0 : rank - 1;
  std::nth_element(v.begin(), v.begin() + static_cast<std::ptrdiff_t>(k), v.end());
  return v[k];
}

}  // namespace penumbra
