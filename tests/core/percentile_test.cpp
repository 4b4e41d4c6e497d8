// core/percentile: nearest rank, and the interpolated median and quartiles against values
// worked out by hand.
#include <gtest/gtest.h>

#include "core/percentile.h"

using penumbra::interpolatedQuantile;
using penumbra::median;
using penumbra::quartiles;

TEST(Percentile, MedianOfOddAndEvenCounts) {
  EXPECT_EQ(median({3.0, 1.0, 2.0}), 2.0);
  EXPECT_EQ(median({4.0, 1.0, 3.0, 2.0}), 2.5);  // the mean of the middle two
  EXPECT_EQ(median({7.0}), 7.0);
  EXPECT_EQ(median({}), 0.0);
}

TEST(Percentile, QuartilesByHand) {
  // Five values, sorted 1 2 3 4 100: positions 0.25 * 4 = 1 and 0.75 * 4 = 3 fall on values.
  penumbra::Quartiles a = quartiles({100.0, 3.0, 1.0, 4.0, 2.0});
  EXPECT_EQ(a.q1, 2.0);
  EXPECT_EQ(a.median, 3.0);
  EXPECT_EQ(a.q3, 4.0);  // the outlier 100 moves neither quartile
  EXPECT_EQ(a.min, 1.0);
  EXPECT_EQ(a.max, 100.0);  // but it is the maximum
  // Four values 10 20 30 40: q1 at position 0.75 (10 + 0.75 * 10), q3 at 2.25 (30 + 0.25 * 10).
  penumbra::Quartiles b = quartiles({40.0, 10.0, 30.0, 20.0});
  EXPECT_DOUBLE_EQ(b.q1, 17.5);
  EXPECT_DOUBLE_EQ(b.median, 25.0);
  EXPECT_DOUBLE_EQ(b.q3, 32.5);
  // Six values 1..6: positions 1.25, 2.5, 3.75.
  penumbra::Quartiles c = quartiles({6.0, 5.0, 4.0, 3.0, 2.0, 1.0});
  EXPECT_DOUBLE_EQ(c.q1, 2.25);
  EXPECT_DOUBLE_EQ(c.median, 3.5);
  EXPECT_DOUBLE_EQ(c.q3, 4.75);
  penumbra::Quartiles one = quartiles({5.0});
  EXPECT_EQ(one.q1, 5.0);
  EXPECT_EQ(one.q3, 5.0);
  EXPECT_EQ(one.min, 5.0);
  EXPECT_EQ(one.max, 5.0);
  penumbra::Quartiles none = quartiles({});
  EXPECT_EQ(none.q1, 0.0);
  EXPECT_EQ(none.q3, 0.0);
  EXPECT_EQ(none.max, 0.0);
}

TEST(Percentile, InterpolatedQuantileEnds) {
  EXPECT_EQ(interpolatedQuantile({5.0, 1.0, 9.0}, 0.0), 1.0);
  EXPECT_EQ(interpolatedQuantile({5.0, 1.0, 9.0}, 1.0), 9.0);
  EXPECT_EQ(interpolatedQuantile({5.0, 1.0, 9.0}, 2.0), 9.0);  // clamped
  EXPECT_DOUBLE_EQ(interpolatedQuantile({0.0, 10.0}, 0.3), 3.0);
}

TEST(Percentile, NearestRankIsAnOrderStatistic) {
  std::vector<double> v;
  for (int i = 1; i <= 100; ++i) v.push_back(i);
  EXPECT_EQ(penumbra::nearestRankPercentile(v, 0.99), 99.0);
  EXPECT_EQ(penumbra::nearestRankPercentile(v, 1.0), 100.0);
  EXPECT_EQ(penumbra::nearestRankPercentile(v, 0.0), 1.0);
  EXPECT_EQ(penumbra::nearestRankPercentile({}, 0.5), 0.0);
}
