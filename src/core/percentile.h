// Percentiles of a sample: by nearest rank (bench's error metrics, compare's statistics) and by
// linear interpolation (medians and quartiles of timings: render --stats, the bench's spread).
#pragma once
#include <vector>

namespace penumbra {

// The q-quantile (q in [0, 1]) by nearest rank: the smallest value with at least q of the
// values at or below it; 0 for an empty vector.
double nearestRankPercentile(std::vector<double> values, double q);

// The q-quantile (q in [0, 1]) by linear interpolation between the sorted values at
// position q * (n - 1) (Hyndman and Fan's type 7, the default of NumPy and R); 0 for an
// empty vector. Non-finite values are not filtered.
double interpolatedQuantile(std::vector<double> values, double q);

// interpolatedQuantile at 0.5: the middle value, or the mean of the middle two; 0 if empty.
double median(std::vector<double> values);

// The first quartile, the median and the third quartile (interpolatedQuantile at 0.25, 0.5,
// 0.75), and the extremes: min <= q1 <= median <= q3 <= max, and q3 - q1 is the interquartile
// range. All 0 if empty.
struct Quartiles {
  double q1 = 0.0, median = 0.0, q3 = 0.0;
  double min = 0.0, max = 0.0;
};
Quartiles quartiles(std::vector<double> values);

}  // namespace penumbra
