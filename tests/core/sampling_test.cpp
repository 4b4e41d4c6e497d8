// Tests for core/sampling: stratification, determinism, disk mapping.
#include "core/sampling.h"

#include <gtest/gtest.h>

#include <set>

#include "core/math.h"

namespace penumbra {

TEST(MultiJittered, OnePointIsCentreWithoutJitter) {
  auto s = multiJitteredSamples(1, 7, false);
  ASSERT_EQ(s.size(), 1u);
  EXPECT_EQ(s[0], glm::vec2(0.5f));
}

TEST(MultiJittered, StratifiedInBothProjectionsForAnyN) {
  for (int n : {2, 3, 7, 16, 64, 100, 257, 1024}) {
    auto s = multiJitteredSamples(n, 3);
    ASSERT_EQ(static_cast<int>(s.size()), n);
    std::set<int> xs, ys;
    for (auto& p : s) {
      ASSERT_GE(p.x, 0.0f); ASSERT_LT(p.x, 1.0f);
      ASSERT_GE(p.y, 0.0f); ASSERT_LT(p.y, 1.0f);
      xs.insert(static_cast<int>(p.x * n));
      ys.insert(static_cast<int>(p.y * n));
    }
    // Each of the n 1-D strata holds exactly one point, in x and in y.
    EXPECT_EQ(static_cast<int>(xs.size()), n) << n;
    EXPECT_EQ(static_cast<int>(ys.size()), n) << n;
    // The mean converges to the centre far faster than for independent samples.
    glm::dvec2 mean(0.0);
    for (auto& p : s) mean += glm::dvec2(p);
    mean /= n;
    EXPECT_NEAR(mean.x, 0.5, 1.0 / n + 1e-3) << n;
    EXPECT_NEAR(mean.y, 0.5, 1.0 / n + 1e-3) << n;
  }
}

TEST(MultiJittered, DeterministicPerSeed) {
  EXPECT_EQ(multiJitteredSamples(64, 5), multiJitteredSamples(64, 5));
  EXPECT_NE(multiJitteredSamples(64, 5), multiJitteredSamples(64, 6));
}

TEST(JitteredGrid, OnePointPerCell) {
  int k = 8;
  auto s = jitteredGrid(k, 1);
  ASSERT_EQ(s.size(), 64u);
  for (int i = 0; i < 64; ++i) {
    EXPECT_EQ(static_cast<int>(s[i].x * k), i % k);
    EXPECT_EQ(static_cast<int>(s[i].y * k), i / k);
  }
}

TEST(ConcentricDisk, PreservesAreaAndStaysInside) {
  // The fraction of uniform square points landing within radius r must be r^2.
  Rng rng(9);
  int inside = 0, n = 20000;
  for (int i = 0; i < n; ++i) {
    glm::vec2 d = squareToDiskConcentric({rng.uniform(), rng.uniform()});
    ASSERT_LE(glm::length(d), 1.0f + 1e-5f);
    inside += glm::length(d) < 0.5f;
  }
  EXPECT_NEAR(inside / double(n), 0.25, 0.01);
}

TEST(Rng, UniformNeverOne) {
  Rng rng(1);
  double sum = 0.0;
  for (int i = 0; i < 100000; ++i) {
    float u = rng.uniform();
    ASSERT_LT(u, 1.0f);
    ASSERT_GE(u, 0.0f);
    sum += u;
  }
  EXPECT_NEAR(sum / 100000.0, 0.5, 0.005);
}

}  // namespace penumbra
