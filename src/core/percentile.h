// Percentiles of a sample by nearest rank (bench's error metrics, compare's statistics).
#pragma once
#include <vector>

namespace penumbra {

// The q-quantile (q in [0, 1]) by nearest rank: the smallest value with at least q of the
// values at or below it; 0 for an empty vector.
double nearestRankPercentile(std::vector<double> values, double q);

}  // namespace penumbra
