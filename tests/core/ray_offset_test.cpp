// Error-bounded surface points and offset ray origins: checked against long-double arithmetic.
#include "core/ray_offset.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <random>

namespace penumbra {
namespace {

using LVec = std::array<long double, 3>;

LVec exactPoint(const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2, const glm::dvec3& b) {
  LVec p;
  for (int i = 0; i < 3; ++i)
    p[i] = static_cast<long double>(b.x) * v0[i] + static_cast<long double>(b.y) * v1[i] +
           static_cast<long double>(b.z) * v2[i];
  return p;
}

// Signed distance (long double) of q from the triangle's plane, along the unit normal n's side.
long double planeSide(const glm::vec3& v0, const glm::vec3& v1, const glm::vec3& v2, const glm::vec3& q) {
  LVec e1, e2, d;
  for (int i = 0; i < 3; ++i) {
    e1[i] = static_cast<long double>(v1[i]) - v0[i];
    e2[i] = static_cast<long double>(v2[i]) - v0[i];
    d[i] = static_cast<long double>(q[i]) - v0[i];
  }
  LVec c = {e1[1] * e2[2] - e1[2] * e2[1], e1[2] * e2[0] - e1[0] * e2[2], e1[0] * e2[1] - e1[1] * e2[0]};
  return c[0] * d[0] + c[1] * d[1] + c[2] * d[2];
}

// Random triangles of every size (1 mm .. 2 km) at every distance from the origin (0 .. 100 km).
struct RandomTriangle {
  glm::vec3 v0, v1, v2;
  glm::dvec3 b;
};
RandomTriangle randomTriangle(std::mt19937& rng) {
  std::uniform_real_distribution<double> u(0.0, 1.0);
  const double size = std::pow(10.0, -3.0 + 6.3 * u(rng));
  const double far = u(rng) < 0.2 ? 0.0 : std::pow(10.0, -1.0 + 6.0 * u(rng));
  const glm::dvec3 centre(far * (2 * u(rng) - 1), far * (2 * u(rng) - 1), far * (2 * u(rng) - 1));
  auto corner = [&] { return glm::vec3(centre + size * glm::dvec3(2 * u(rng) - 1, 2 * u(rng) - 1, 2 * u(rng) - 1)); };
  RandomTriangle t{corner(), corner(), corner(), {}};
  double a = u(rng), c = u(rng);
  if (a + c > 1.0) { a = 1.0 - a; c = 1.0 - c; }
  t.b = glm::dvec3(1.0 - a - c, a, c);
  return t;
}

// nextFloatUp / nextFloatDown are std::nextafter towards +-inf, bit for bit: at zeros of both
// signs, denormals, the normal range's ends, infinities, and 200,000 random bit patterns (NaN
// patterns compare as NaN).
TEST(RayOffset, NextFloatStepsAreNextafters) {
  const float inf = std::numeric_limits<float>::infinity();
  auto same = [](float a, float b) { return std::bit_cast<uint32_t>(a) == std::bit_cast<uint32_t>(b) || (a != a && b != b); };
  std::vector<float> values = {0.0f, -0.0f, std::numeric_limits<float>::denorm_min(), -std::numeric_limits<float>::denorm_min(),
                               std::numeric_limits<float>::min(), -std::numeric_limits<float>::min(),
                               std::numeric_limits<float>::max(), -std::numeric_limits<float>::max(), inf, -inf,
                               1.0f, -1.0f, 2e4f, -2e4f, std::numeric_limits<float>::quiet_NaN()};
  std::mt19937 rng(7);
  for (int i = 0; i < 200000; ++i) values.push_back(std::bit_cast<float>(static_cast<uint32_t>(rng())));
  int wrong = 0;
  for (float v : values) {
    if (!same(nextFloatUp(v), std::nextafter(v, inf))) ++wrong;
    if (!same(nextFloatDown(v), std::nextafter(v, -inf))) ++wrong;
  }
  EXPECT_EQ(wrong, 0);
}

TEST(RayOffset, CrossingOfAKnownPlane) {
  // The plane y = 2 (a triangle on it), hit from (1, 5, 1) going down and sideways.
  auto c = crossTrianglePlane({0, 2, 0}, {4, 2, 0}, {0, 2, 4}, {1, 5, 1}, glm::normalize(glm::dvec3(1, -3, 0)));
  ASSERT_TRUE(c.has_value());
  const glm::dvec3 d = glm::normalize(glm::dvec3(1, -3, 0));
  glm::dvec3 p = glm::dvec3(1, 5, 1) + c->t * d;
  EXPECT_NEAR(p.y, 2.0, 1e-12);
  EXPECT_NEAR(p.x, 2.0, 1e-12);
  EXPECT_NEAR(c->b.x + c->b.y + c->b.z, 1.0, 1e-15);
  EXPECT_NEAR(c->b.y, 0.5, 1e-12);   // x = 4 b1
  EXPECT_NEAR(c->b.z, 0.25, 1e-12);  // z = 4 b2
  // Parallel to the plane: no crossing.
  EXPECT_FALSE(crossTrianglePlane({0, 2, 0}, {4, 2, 0}, {0, 2, 4}, {1, 5, 1}, {1, 0, 0}).has_value());
  // Degenerate triangle: none.
  EXPECT_FALSE(crossTrianglePlane({0, 2, 0}, {4, 2, 0}, {8, 2, 0}, {1, 5, 1}, {0, -1, 0}).has_value());
}

TEST(RayOffset, ErrorBoundHoldsTheExactPoint) {
  std::mt19937 rng(7);
  for (int n = 0; n < 20000; ++n) {
    RandomTriangle t = randomTriangle(rng);
    SurfacePoint sp = pointOnTriangle(t.v0, t.v1, t.v2, t.b);
    LVec exact = exactPoint(t.v0, t.v1, t.v2, t.b);
    for (int i = 0; i < 3; ++i)
      ASSERT_LE(std::abs(static_cast<long double>(sp.p[i]) - exact[i]), static_cast<long double>(sp.error[i])) << n;
  }
}

TEST(RayOffset, OffsetOriginIsStrictlyOnTheNormalSide) {
  // Whatever the triangle's size or distance from the origin, the offset origin lies on the
  // normal's side of the exact plane, and not by much more than the bound says.
  std::mt19937 rng(11);
  int tested = 0;
  for (int n = 0; n < 20000; ++n) {
    RandomTriangle t = randomTriangle(rng);
    glm::dvec3 c = glm::cross(glm::dvec3(t.v1) - glm::dvec3(t.v0), glm::dvec3(t.v2) - glm::dvec3(t.v0));
    if (!(glm::length(c) > 0.0)) continue;
    for (int side : {1, -1}) {
      glm::vec3 nrm = glm::vec3(double(side) * glm::normalize(c));
      SurfacePoint sp = pointOnTriangle(t.v0, t.v1, t.v2, t.b);
      glm::vec3 o = offsetRayOrigin(sp.p, sp.error, nrm);
      long double s = side * planeSide(t.v0, t.v1, t.v2, o);
      ASSERT_GT(s, 0.0L) << n;
      // Moved by d = dot(|n|, error) along n, plus at most a few ulps of rounding.
      float d = glm::dot(glm::abs(nrm), sp.error);
      float moved = glm::length(o - sp.p);
      float ulps = 4.0f * kFloatRoundoff * glm::length(glm::abs(sp.p)) + 1e-37f;
      ASSERT_LE(moved, d + ulps) << n;
      ++tested;
    }
  }
  EXPECT_GT(tested, 39000);
}

TEST(RayOffset, GroundPlaneOffsetFollowsItsOwnTriangle) {
  // A point on the ground y = 0 near a small object: the offset comes from the point and its
  // own triangle alone, gamma(7) of the triangle's reach from the point (the old rule was 1e-4
  // of the scene's diagonal: 28 cm on a 2 km ground, whatever the triangles). Straight up, a
  // normal float (no denormal a flush-to-zero tracer would read as 0), and nothing sideways.
  for (float half : {0.5f, 5.0f, 1000.0f, 10000.0f}) {
    glm::vec3 v0(-half, 0, -half), v1(half, 0, -half), v2(-half, 0, half);
    auto c = crossTrianglePlane(v0, v1, v2, {0.1, 2.0, 0.2}, glm::normalize(glm::dvec3(0.02, -1.0, 0.05)));
    ASSERT_TRUE(c.has_value());
    SurfacePoint sp = pointOnTriangle(v0, v1, v2, c->b);
    EXPECT_EQ(sp.p.y, 0.0f);
    glm::vec3 o = offsetRayOrigin(sp.p, sp.error, {0, 1, 0});
    const float reach = std::max({glm::length(v0 - sp.p), glm::length(v1 - sp.p), glm::length(v2 - sp.p)});
    EXPECT_GE(o.y, std::numeric_limits<float>::min()) << half;
    EXPECT_GE(o.y, gammaBound(7) * reach * 0.99f) << half;
    EXPECT_LE(o.y, gammaBound(7) * reach * 1.01f) << half;
    EXPECT_EQ(o.x, sp.p.x);
    EXPECT_EQ(o.z, sp.p.z);
  }
}

TEST(RayOffset, ScaleMultipliesTheOffset) {
  glm::vec3 p(1.0f, 2.0f, 3.0f), err(1e-5f), n = glm::normalize(glm::vec3(1, 1, 0));
  glm::vec3 o1 = offsetRayOrigin(p, err, n, 1.0f), o2 = offsetRayOrigin(p, err, n, 2.0f);
  EXPECT_NEAR(glm::length(o2 - p) / glm::length(o1 - p), 2.0f, 0.05f);
  EXPECT_GT(glm::dot(o1 - p, n), 0.0f);
}

TEST(RayOffset, ConservativeErrorScalesWithMagnitude) {
  EXPECT_EQ(conservativeError(glm::vec3(0.0f)), glm::vec3(0.0f));
  glm::vec3 e = conservativeError({1000.0f, -1.0f, 0.0f});
  EXPECT_NEAR(e.x, 64.0f * 1000.0f * kFloatRoundoff, 1e-9f);
  EXPECT_EQ(e.y, e.x);  // every direction: the unknown triangle may be tilted
  EXPECT_EQ(e.z, e.x);
}

}  // namespace
}  // namespace penumbra
