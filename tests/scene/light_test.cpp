// Tests for scene/light: samples on the light, and Lambert's formula against brute force.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "disk_integral.h"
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

// extentAlong, bounds and hull against the light's points: its outline walked densely (a rect's
// sides, a disk's rim at 4096 angles) reaches them within float rounding and never passes.
TEST(Light, ExtentAlongBoundsAndHullMatchTheLightsOutline) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int trial = 0; trial < 40; ++trial) {
    Light l = trial % 2 ? rectLight({0.3f + u(rng) * 0.2f, 1.1f}) : diskLight(0.7f);
    l.direction = glm::normalize(glm::vec3(u(rng), -1.0f, u(rng)));
    l.up = glm::vec3(u(rng), 0.3f, 1.0f);
    ASSERT_TRUE(l.orthonormalize());
    const glm::vec3 n = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
    std::vector<glm::vec3> rim;
    for (int i = 0; i < 4096; ++i) {
      const float a = 2.0f * kPi * i / 4096.0f, t = i / 4096.0f;
      rim.push_back(l.type == LightType::kDisk
                        ? l.position + l.radius * (std::cos(a) * l.right() + std::sin(a) * l.upOrtho())
                        : l.pointAt({t, 0.0f}));
      if (l.type == LightType::kRect)
        for (glm::vec2 q : {glm::vec2(t, 1.0f), glm::vec2(0.0f, t), glm::vec2(1.0f, t)}) rim.push_back(l.pointAt(q));
    }
    if (l.type == LightType::kRect) rim.push_back(l.pointAt({1.0f, 1.0f}));
    float reach = 0.0f;
    Bounds3 box;
    for (const glm::vec3& p : rim) {
      reach = std::max(reach, std::abs(glm::dot(n, p - l.position)));
      box.extend(p);
    }
    const float e = l.extentAlong(n);
    EXPECT_NEAR(e, reach, 2e-6f) << "trial " << trial;
    // The hull holds the light (its support reaches the rim's along every n) and hugs it (a
    // disk's circumscribed 16-gon: at most 1 / cos(pi / 16) of the rim's reach).
    float hullReach = 0.0f;
    for (const glm::vec3& v : l.hull(16)) hullReach = std::max(hullReach, std::abs(glm::dot(n, v - l.position)));
    EXPECT_GE(hullReach, reach - 2e-6f) << "trial " << trial;
    EXPECT_LE(hullReach, reach / std::cos(kPi / 16.0f) + 2e-6f) << "trial " << trial;
    const Bounds3 b = l.bounds();
    for (int a = 0; a < 3; ++a) {
      EXPECT_NEAR(b.lo[a], box.lo[a], 2e-6f) << "trial " << trial << " axis " << a;
      EXPECT_NEAR(b.hi[a], box.hi[a], 2e-6f) << "trial " << trial << " axis " << a;
    }
  }
  Light point = rectLight();
  point.type = LightType::kPoint;
  EXPECT_EQ(point.extentAlong({0, 1, 0}), 0.0f);
  EXPECT_EQ(point.bounds().lo, point.position);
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
      EXPECT_NEAR(got, exact, 1e-6 * exact);  // the closed form, in float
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

// The disk's outline (the regular 32-gon of its area; a disk's irradiance no longer uses it)
// against the disk itself: its Lambert irradiance within 1e-4 relative of a double-precision
// midpoint integral over the true disk (polar grid, 600 x 600), at points from which the whole
// disk is above the horizon, near and far, head-on and oblique; and on the axis against the
// closed form pi R^2 / (h^2 + R^2).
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
    EXPECT_NEAR(polygonIrradianceFactor(l.outline(), p, n), e, 1e-4 * e) << "at " << p.x << " " << p.y << " " << p.z;
    ++tested;
  }
  EXPECT_GT(tested, 15);
  for (float h : {0.1f, 0.5f, 3.0f}) {
    const glm::vec3 p = l.position + h * l.direction;
    const double closed = M_PI * l.radius * l.radius / (h * h + l.radius * l.radius);
    EXPECT_NEAR(polygonIrradianceFactor(l.outline(), p, -l.direction), closed, 1e-4 * closed) << "h = " << h;
  }
}

}  // namespace
}  // namespace penumbra::scene

namespace penumbra::scene {
namespace {

Light tiltedDisk(float radius, float scale) {
  Light l;
  l.type = LightType::kDisk;
  l.position = scale * glm::vec3(0.3f, 2.0f, -0.2f);
  l.direction = glm::normalize(glm::vec3(0.1f, -1.0f, 0.2f));
  l.up = {0.0f, 0.0f, -1.0f};
  EXPECT_TRUE(l.orthonormalize());
  l.radius = scale * radius;
  return l;
}

// Points in front of the disk at heights 0.003 R to 30 R above its plane (log-uniform) and
// lateral offsets up to 4 R (uniform in the square), with random unit normals, rounded to
// float as the renderer has them.
struct Receiver {
  glm::vec3 p, n;
};
std::vector<Receiver> receivers(const Light& l, int count, uint32_t seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> uni(-1.0, 1.0);
  const glm::dvec3 c(l.position), d(l.direction), r(l.right()), u(l.upOrtho());
  const double R = l.radius;
  std::vector<Receiver> out;
  for (int i = 0; i < count; ++i) {
    const double h = R * std::pow(10.0, -2.5 + 4.0 * 0.5 * (uni(rng) + 1.0));
    const glm::dvec3 p = c + h * d + 4.0 * R * (uni(rng) * r + uni(rng) * u);
    out.push_back({glm::vec3(p), glm::normalize(glm::vec3(uni(rng), uni(rng), uni(rng)))});
  }
  return out;
}

// The closed form (diskIrradianceVector; unoccludedIrradianceFactor for a disk entirely above
// the horizon) against the double-precision quadrature over the true disk
// (test::diskIrradianceIntegral): within 1e-11 relative in double, 1e-6 in the float
// function's result (the stated bound is 1e-4), for radii 0.01 to 3 m at scales 1e-3 to 1e4,
// from 0.003 R above the disk to 30 R away (the 32-gon it replaces, measured on the same
// kind of points: 1.1e-2 off within 0.03 R of the disk's plane, 7.8e-4 within 0.25 R, 5.5e-5 beyond).
TEST(DiskIrradiance, ClosedFormMatchesAnIntegralOverTheTrueDisk) {
  int tested = 0;
  double worstDouble = 0.0, worstFloat = 0.0;
  for (float scale : {1e-3f, 1.0f, 1e4f})
    for (float radius : {0.01f, 0.4f, 3.0f}) {
      const Light l = tiltedDisk(radius, scale);
      for (const Receiver& k : receivers(l, 40, 11)) {
        const glm::dvec3 p(k.p), n(k.n);
        if (glm::dot(p - glm::dvec3(l.position), glm::dvec3(l.direction)) <= 0.0) continue;
        if (diskHorizon(l, p, n) != DiskHorizon::kAbove) continue;
        const double ref = test::diskIrradianceIntegral(l, p, n);
        ASSERT_GT(ref, 0.0);
        const double cf = glm::dot(n, diskIrradianceVector(l, p));
        const double got = unoccludedIrradianceFactor(l, k.p, k.n);
        worstDouble = std::max(worstDouble, std::abs(cf - ref) / ref);
        worstFloat = std::max(worstFloat, std::abs(got - ref) / ref);
        EXPECT_NEAR(cf, ref, 1e-11 * ref) << "scale " << scale << " R " << radius;
        EXPECT_NEAR(got, ref, 1e-6 * ref) << "scale " << scale << " R " << radius;
        ++tested;
      }
    }
  EXPECT_GT(tested, 60);
  std::printf("[disk] closed form against the integral, %d points: worst relative %.3g (double), %.3g (float)\n",
              tested, worstDouble, worstFloat);
}

// On the axis, the closed form is pi R^2 / (h^2 + R^2) exactly; just off it (r -> 0) it is
// continuous (no 0/0), and the radial component grows linearly with r.
TEST(DiskIrradiance, OnAndNearTheAxis) {
  const Light l = tiltedDisk(0.4f, 1.0f);
  const glm::dvec3 c(l.position), d = glm::normalize(glm::dvec3(l.direction));
  const glm::dvec3 r = glm::normalize(glm::cross(d, glm::dvec3(l.up)));  // in the disk's plane, in double
  for (double h : {1e-4, 0.1, 0.4, 3.0, 300.0}) {
    const double R = l.radius, exact = M_PI * R * R / (h * h + R * R);
    const glm::dvec3 v = diskIrradianceVector(l, c + h * d);
    EXPECT_NEAR(glm::dot(v, -d), exact, 1e-13 * exact) << "h = " << h;
    EXPECT_NEAR(glm::length(v + glm::dot(v, -d) * d), 0.0, 1e-15) << "h = " << h;  // no radial part
    const glm::dvec3 v1 = diskIrradianceVector(l, c + h * d + 1e-6 * r), v2 = diskIrradianceVector(l, c + h * d + 2e-6 * r);
    const double rad1 = glm::dot(v1, -r), rad2 = glm::dot(v2, -r);  // points back to the axis
    EXPECT_GT(rad1, 0.0);
    EXPECT_NEAR(rad2, 2.0 * rad1, 1e-6 * rad1);
    EXPECT_NEAR(glm::dot(v1, -d), exact, 1e-10 * exact);  // changes as (r / R)^2
  }
}

// Where the disk straddles the horizon, the exact segment integral (diskSegmentIrradiance;
// unoccludedIrradianceFactor in float) against the same quadrature over the part of the true
// disk above the horizon, for radii 0.01 to 3 m at scales 1e-3 to 1e4, from 0.003 R to 30 R
// off the disk's plane (1080 points, 420 of them within 0.03 R): within 1e-9 relative in
// double and 1e-6 in the float function's result (the bound is 1e-4; measured 2.9e-10
// and 5.7e-8, the rounding to float; the clipped 32-gon this replaces was 1.3e-3 of |V| off
// from 0.1 R, 2.5e-2 from 0.03 R). Entirely below: 0.
TEST(DiskIrradiance, StraddlingTheHorizonIsTheExactSegment) {
  int tested = 0, below = 0, near = 0;
  double worstDouble = 0.0, worstFloat = 0.0, worstFloatOfV = 0.0;
  for (float scale : {1e-3f, 1.0f, 1e4f})
    for (float radius : {0.01f, 0.05f, 0.4f, 3.0f}) {
      const Light l = tiltedDisk(radius, scale);
      for (const Receiver& k : receivers(l, 400, 5)) {
        const glm::dvec3 p(k.p), n(k.n);
        const double h = glm::dot(p - glm::dvec3(l.position), glm::dvec3(l.direction));
        if (!(h > 0.0)) continue;
        const DiskHorizon side = diskHorizon(l, p, n);
        if (side == DiskHorizon::kBelow) {
          EXPECT_EQ(unoccludedIrradianceFactor(l, k.p, k.n), 0.0f);
          ++below;
        }
        if (side != DiskHorizon::kStraddles) continue;
        const double ref = test::diskIrradianceIntegral(l, p, n);
        const double scaleV = glm::length(diskIrradianceVector(l, p));
        const double got = diskSegmentIrradiance(l, p, n);
        const double gotF = unoccludedIrradianceFactor(l, k.p, k.n);
        const double eD = std::abs(got - ref) / ref, eF = std::abs(gotF - ref) / ref;
        worstDouble = std::max(worstDouble, eD);
        worstFloat = std::max(worstFloat, eF);
        worstFloatOfV = std::max(worstFloatOfV, std::abs(gotF - ref) / scaleV);
        EXPECT_NEAR(got, ref, 1e-9 * ref) << "scale " << scale << " R " << radius << " h " << h / l.radius;
        EXPECT_NEAR(gotF, ref, 1e-6 * ref) << "scale " << scale << " R " << radius << " h " << h / l.radius;
        near += h < 0.03 * l.radius;
        ++tested;
      }
    }
  EXPECT_GT(tested, 1000);
  EXPECT_GT(near, 100);
  EXPECT_GT(below, 100);
  std::printf("[disk] straddling: %d points (%d within 0.03 R), worst relative %.3g (double), %.3g (float), %.3g of |V| (float)\n",
              tested, near, worstDouble, worstFloat, worstFloatOfV);
}

}  // namespace
}  // namespace penumbra::scene

namespace penumbra::scene {

// The area above a receiver's horizon against a count over the light's own area: pointAt maps
// [0, 1)^2 onto the light preserving area (the rect affinely, the disk by the concentric map),
// so the fraction of a 1000 x 1000 grid of its cell centres above the plane converges to the
// area fraction (error about one grid row along the cut: < 2e-3). Random tilts of the light
// and of the receiver's plane, through the light and wholly above or below it.
TEST(AreaAboveHorizon, MatchesACountOverTheLightsArea) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  constexpr int kGrid = 1000;
  int straddling = 0;
  for (int trial = 0; trial < 24; ++trial) {
    Light l = trial % 2 == 0 ? rectLight({1.2f, 0.5f}) : diskLight(0.6f);
    l.direction = glm::normalize(glm::vec3(u(rng), -1.0f, u(rng)));
    l.up = glm::vec3(u(rng), 0.3f, u(rng));
    ASSERT_TRUE(l.orthonormalize());
    const glm::vec3 n = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)));
    // The plane through a point of the light offset along n: cuts it for |offset| small.
    const float offset = 0.7f * u(rng);
    const glm::vec3 p = l.position - offset * n;
    long above = 0;
    for (int y = 0; y < kGrid; ++y)
      for (int x = 0; x < kGrid; ++x) {
        const glm::vec3 q = l.pointAt({(x + 0.5f) / kGrid, (y + 0.5f) / kGrid});
        above += glm::dot(n, q - p) > 0.0f;
      }
    const double counted = static_cast<double>(above) / (double(kGrid) * kGrid);
    const double exact = areaFractionAboveHorizon(l, glm::dvec3(p), glm::dvec3(n));
    EXPECT_NEAR(exact, counted, 2e-3) << "trial " << trial << (l.type == LightType::kRect ? " rect" : " disk");
    straddling += counted > 0.01 && counted < 0.99;
  }
  EXPECT_GE(straddling, 12);
  // A point light: above or below.
  Light point;
  point.type = LightType::kPoint;
  point.position = {0.0f, 1.0f, 0.0f};
  EXPECT_EQ(areaFractionAboveHorizon(point, {0, 0, 0}, {0, 1, 0}), 1.0);
  EXPECT_EQ(areaFractionAboveHorizon(point, {0, 2, 0}, {0, 1, 0}), 0.0);
}

}  // namespace penumbra::scene
