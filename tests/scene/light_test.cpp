// Tests for scene/light: samples on the light, and Lambert's formula against brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "scene/light.h"

namespace penumbra::scene {
namespace {

Light rectLight(glm::vec2 size = {1.0f, 1.0f}) {
  Light l;
  l.type = LightType::kRect;
  l.position = {0.2f, 3.0f, 0.4f};
  l.direction = {0.0f, -1.0f, 0.0f};
  l.up = {0.0f, 0.0f, -1.0f};
  l.size = size;
  EXPECT_TRUE(l.orthonormalize());
  return l;
}

Light diskLight(float radius) {
  Light l = rectLight();
  l.type = LightType::kDisk;
  l.radius = radius;
  return l;
}

// Light-plane coordinates of p: along right() and upOrtho(), and the offset off the plane.
glm::vec3 local(const Light& l, const glm::vec3& p) {
  glm::vec3 d = p - l.position;
  return {glm::dot(d, l.right()), glm::dot(d, l.upOrtho()), glm::dot(d, l.direction)};
}

TEST(LightSamples, OneSampleIsTheCentre) {
  for (const Light& l : {rectLight(), diskLight(0.5f)}) {
    auto s = lightSamples(l, 1);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_EQ(s[0], l.position);
  }
}

TEST(LightSamples, CountsAsAsked) {
  Light point;
  point.type = LightType::kPoint;
  for (const Light& l : {rectLight(), diskLight(0.5f), point}) {
    EXPECT_TRUE(lightSamples(l, 0).empty());
    EXPECT_TRUE(lightSamples(l, -3).empty());
    EXPECT_EQ(lightSamples(l, 7).size(), 7u);
  }
}

TEST(LightSamples, RectSamplesLieOnTheRectOnePerStratum) {
  Light l = rectLight({2.0f, 1.0f});
  const int k = 4, n = k * k;
  auto s = lightSamples(l, n, 7);
  ASSERT_EQ(s.size(), size_t(n));
  std::vector<int> cell(n, 0), col(n, 0), row(n, 0);
  for (const glm::vec3& p : s) {
    glm::vec3 q = local(l, p);
    EXPECT_NEAR(q.z, 0.0f, 1e-5f);
    ASSERT_LE(std::abs(q.x), 1.0f + 1e-5f);
    ASSERT_LE(std::abs(q.y), 0.5f + 1e-5f);
    float u = q.x / 2.0f + 0.5f, v = q.y + 0.5f;  // [0, 1)^2
    int i = std::min(int(u * k), k - 1), j = std::min(int(v * k), k - 1);
    cell[j * k + i]++;
    col[std::min(int(u * n), n - 1)]++;
    row[std::min(int(v * n), n - 1)]++;
  }
  for (int c = 0; c < n; ++c) {
    EXPECT_EQ(cell[c], 1) << "cell " << c;  // stratified in the 4 x 4 grid
    EXPECT_EQ(col[c], 1) << "column " << c; // and in both 1-D projections (multi-jitter)
    EXPECT_EQ(row[c], 1) << "row " << c;
  }
}

TEST(LightSamples, DiskSamplesLieOnTheDiskAndCoverItEvenly) {
  Light l = diskLight(0.5f);
  auto s = lightSamples(l, 64, 3);
  ASSERT_EQ(s.size(), 64u);
  int inner = 0;
  glm::vec3 mean(0.0f);
  for (const glm::vec3& p : s) {
    glm::vec3 q = local(l, p);
    EXPECT_NEAR(q.z, 0.0f, 1e-5f);
    float r = glm::length(glm::vec2(q));
    EXPECT_LE(r, 0.5f + 1e-5f);
    inner += r < 0.5f / std::sqrt(2.0f);  // the inner disk holds half the area
    mean += p / 64.0f;
  }
  EXPECT_GE(inner, 28);
  EXPECT_LE(inner, 36);
  EXPECT_LT(glm::length(mean - l.position), 0.05f);
}

// Midpoint rule over the light's plane (res x res cells over its bounding square), in double:
// integral of max(cos_i, 0) cos_l / r^2 dA over points of the light in front of p.
double bruteForce(const Light& l, const glm::dvec3& p, const glm::dvec3& n, int res = 512) {
  glm::dvec3 r(l.right()), u(l.upOrtho()), d(l.direction), c(l.position);
  double w = l.type == LightType::kRect ? l.size.x : 2.0 * l.radius;
  double h = l.type == LightType::kRect ? l.size.y : 2.0 * l.radius;
  double dA = (w / res) * (h / res), sum = 0.0;
  for (int j = 0; j < res; ++j)
    for (int i = 0; i < res; ++i) {
      double x = ((i + 0.5) / res - 0.5) * w, y = ((j + 0.5) / res - 0.5) * h;
      if (l.type == LightType::kDisk && x * x + y * y > double(l.radius) * l.radius) continue;
      glm::dvec3 q = c + x * r + y * u, v = q - p;
      double r2 = glm::dot(v, v), len = std::sqrt(r2);
      double cosI = glm::dot(n, v) / len, cosL = -glm::dot(d, v) / len;
      if (cosI > 0.0 && cosL > 0.0) sum += cosI * cosL / r2 * dA;
    }
  return sum;
}

TEST(UnoccludedIrradiance, RectMatchesBruteForce) {
  Light l = rectLight({1.0f, 0.6f});
  struct Case { glm::vec3 p, n; };
  std::vector<Case> cases = {
      {{0.2f, 0.0f, 0.4f}, {0, 1, 0}},                               // straight below
      {{1.5f, 0.5f, -0.7f}, glm::normalize(glm::vec3(-0.3f, 1, 0.2f))},  // off to the side, tilted
      {{0.2f, 2.5f, 0.4f}, glm::normalize(glm::vec3(1, 0.2f, 0))},       // light cut by the horizon
      {{-1.0f, 2.9f, 0.0f}, {1, 0, 0}},                                  // grazing, close to the plane
  };
  for (const Case& k : cases) {
    double ref = bruteForce(l, k.p, k.n);
    float got = unoccludedIrradianceFactor(l, k.p, k.n);
    EXPECT_NEAR(got, ref, 2e-3 * ref + 1e-6) << "p = " << k.p.x << " " << k.p.y << " " << k.p.z;
    EXPECT_GT(ref, 1e-3);
  }
  // The horizon case really is partial: the whole light would give more.
  EXPECT_LT(bruteForce(l, {0.2f, 2.5f, 0.4f}, glm::normalize(glm::vec3(1, 0.2f, 0))),
            0.9 * bruteForce(l, {0.2f, 2.5f, 0.4f}, {0, 1, 0}));
}

TEST(UnoccludedIrradiance, BehindOrBelowTheHorizonIsZero) {
  Light l = rectLight();
  EXPECT_EQ(unoccludedIrradianceFactor(l, {0.2f, 3.5f, 0.4f}, {0, -1, 0}), 0.0f);  // behind the emitter
  EXPECT_EQ(unoccludedIrradianceFactor(l, {0.2f, 0.0f, 0.4f}, {0, -1, 0}), 0.0f);  // facing away
}

TEST(UnoccludedIrradiance, DiskOnAxisMatchesClosedForm) {
  for (float h : {0.5f, 1.0f, 3.0f})
    for (float radius : {0.1f, 0.5f, 2.0f}) {
      Light l = diskLight(radius);
      glm::vec3 p = l.position + h * l.direction;  // in front: the light emits along direction
      double exact = kPi * radius * radius / (h * h + radius * radius);
      double got = unoccludedIrradianceFactor(l, p, l.direction * -1.0f);
      // The inscribed 64-gon has 0.16% less area, so slightly less irradiance.
      EXPECT_LE(got, exact * (1.0 + 1e-5));
      EXPECT_GE(got, exact * (1.0 - 2e-3));
    }
  Light l = diskLight(0.5f);
  glm::vec3 p(1.0f, 1.0f, 0.0f);
  EXPECT_NEAR(unoccludedIrradianceFactor(l, p, {0, 1, 0}), bruteForce(l, p, {0, 1, 0}), 3e-3 * bruteForce(l, p, {0, 1, 0}));
}

TEST(UnoccludedIrradiance, SquareOnAxisMatchesClosedForm) {
  // Centre of a square of side s at height h, parallel: four corner rectangles (s/2 x s/2),
  // each pi * F with F = (1/2pi) [2 X/sqrt(1+X^2) atan(X/sqrt(1+X^2))], X = s / (2h).
  for (float s : {0.1f, 1.0f, 4.0f}) {
    float h = 2.0f;
    Light l = rectLight({s, s});
    double x = s / (2.0 * h), q = std::sqrt(1.0 + x * x);
    double exact = 4.0 * x / q * std::atan(x / q);
    double got = unoccludedIrradianceFactor(l, l.position + h * l.direction, {0, 1, 0});
    EXPECT_NEAR(got, exact, 1e-5 * exact);
  }
}

TEST(UnoccludedIrradiance, PointLightIsInverseSquareCosine) {
  Light l;
  l.type = LightType::kPoint;
  l.position = {0, 2, 0};
  EXPECT_NEAR(unoccludedIrradianceFactor(l, {0, 0, 0}, {0, 1, 0}), 0.25f, 1e-6f);
  glm::vec3 p(2, 0, 0);  // r^2 = 8, cos = 2 / sqrt(8)
  EXPECT_NEAR(unoccludedIrradianceFactor(l, p, {0, 1, 0}), (2.0f / std::sqrt(8.0f)) / 8.0f, 1e-6f);
  EXPECT_EQ(unoccludedIrradianceFactor(l, p, {0, -1, 0}), 0.0f);
}

}  // namespace
}  // namespace penumbra::scene

namespace penumbra::scene {
namespace {

// The disk's outline (the regular 32-gon of its area) against the disk itself: its Lambert
// irradiance within 1e-4 relative of a double-precision midpoint integral over the true disk
// (polar grid, 600 x 600), at points from which the whole disk is above the horizon, near and
// far, head-on and oblique; and on the axis against the closed form pi R^2 / (h^2 + R^2).
TEST(Light, DiskOutlineIrradianceMatchesTheTrueDisk) {
  Light l;
  l.type = LightType::kDisk;
  l.position = {0.3f, 2.0f, -0.2f};
  l.direction = glm::normalize(glm::vec3(0.1f, -1.0f, 0.2f));
  l.up = {0.0f, 0.0f, -1.0f};
  ASSERT_TRUE(l.orthonormalize());
  l.radius = 0.4f;
  const glm::dvec3 c(l.position), nl(l.direction), r(l.right()), u(l.upOrtho());
  auto exact = [&](const glm::dvec3& p, const glm::dvec3& n) {
    const int kr = 600, ka = 600;
    double sum = 0.0;
    for (int i = 0; i < kr; ++i)
      for (int j = 0; j < ka; ++j) {
        double rad = l.radius * (i + 0.5) / kr, a = 2.0 * M_PI * (j + 0.5) / ka;
        glm::dvec3 q = c + rad * (std::cos(a) * r + std::sin(a) * u);
        glm::dvec3 d = q - p;
        double d2 = glm::dot(d, d), len = std::sqrt(d2);
        double cosI = glm::dot(n, d) / len, cosL = -glm::dot(nl, d) / len;
        sum += std::max(cosI, 0.0) * std::max(cosL, 0.0) / d2 * rad;  // dA = rad drad da
      }
    return sum * (double(l.radius) / kr) * (2.0 * M_PI / ka);
  };
  std::mt19937 rng(3);
  std::uniform_real_distribution<float> uni(-1.0f, 1.0f);
  int tested = 0;
  for (int t = 0; t < 40; ++t) {
    glm::vec3 p = l.position + glm::vec3(2.5f * uni(rng), -0.1f - 2.0f * std::abs(uni(rng)), 2.5f * uni(rng));
    glm::vec3 n = glm::normalize(glm::vec3(0.6f * uni(rng), 1.0f, 0.6f * uni(rng)));
    bool above = true;  // the whole disk above p's horizon (the integrand is smooth there)
    for (const glm::vec3& v : l.outline(256)) above = above && glm::dot(n, v - p) > 0.0f;
    if (!above || glm::dot(p - l.position, l.direction) <= 0.0f) continue;
    const double e = exact(glm::dvec3(p), glm::dvec3(n));
    EXPECT_NEAR(unoccludedIrradianceFactor(l, p, n), e, 1e-4 * e) << "at " << p.x << " " << p.y << " " << p.z;
    ++tested;
  }
  EXPECT_GT(tested, 15);
  for (float h : {0.1f, 0.5f, 3.0f}) {
    const glm::vec3 p = l.position + h * l.direction;
    const double closed = M_PI * l.radius * l.radius / (h * h + l.radius * l.radius);
    EXPECT_NEAR(unoccludedIrradianceFactor(l, p, -l.direction), closed, 1e-4 * closed) << "h = " << h;
  }
}

}  // namespace
}  // namespace penumbra::scene
