// Shafts and the occluder BVH: every segment between the boxes stays inside, triangles a segment
// crosses are never culled, triangles clear of the boxes' hull are, and the BVH's answer is
// the one a loop over every triangle gives.
#include "raytrace/shaft.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <random>

#include "raytrace/occluder_bvh.h"

namespace penumbra::raytrace {
namespace {

std::mt19937 rng(12345);
double uniform(double a, double b) { return std::uniform_real_distribution<double>(a, b)(rng); }

// A box of float corners (the points penumbra puts in shafts are floats) around `centre`.
BoxD randomBox(const glm::dvec3& centre, double size) {
  glm::dvec3 a, b;
  for (int k = 0; k < 3; ++k) {
    a[k] = static_cast<float>(centre[k] + uniform(-size, size));
    b[k] = static_cast<float>(centre[k] + uniform(-size, size));
  }
  return {glm::min(a, b), glm::max(a, b)};
}
glm::dvec3 pointIn(const BoxD& b) {
  return {uniform(b.lo.x, b.hi.x), uniform(b.lo.y, b.hi.y), uniform(b.lo.z, b.hi.z)};
}

// Pairs of boxes near the origin and 20 km from it, of sizes from a centimetre to 100 m.
struct Pair {
  BoxD a, b;
};
std::vector<Pair> randomPairs(int count) {
  std::vector<Pair> pairs;
  for (int i = 0; i < count; ++i) {
    const glm::dvec3 base = i % 2 ? glm::dvec3(2e4, -3e3, 1.5e4) : glm::dvec3(0.0);
    const double size = std::pow(10.0, uniform(-2.0, 2.0));
    const glm::dvec3 c1 = base + glm::dvec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)) * 3.0 * size;
    pairs.push_back({randomBox(base, size * uniform(0.01, 1.0)), randomBox(c1, size * uniform(0.01, 1.0))});
  }
  return pairs;
}

TEST(Shaft, HoldsEverySegmentBetweenItsBoxes) {
  int planes = 0;
  for (const Pair& p : randomPairs(400)) {
    Shaft shaft(p.a, p.b);
    planes += shaft.planeCount();
    for (int k = 0; k < 200; ++k) {
      const glm::dvec3 q = glm::mix(pointIn(p.a), pointIn(p.b), uniform(0.0, 1.0));
      ASSERT_TRUE(shaft.mayMeetBox(q, q)) << "a point of a segment between the boxes is outside the shaft";
    }
    // The boxes' own corners are in it.
    ASSERT_TRUE(shaft.mayMeetBox(p.a.lo, p.a.lo));
    ASSERT_TRUE(shaft.mayMeetBox(p.b.hi, p.b.hi));
  }
  // Boxes apart along more than one axis have bridge planes (up to 12 per shaft).
  EXPECT_GT(planes, 400 * 4);
}

// Two unit cubes apart along a diagonal: the union box's empty corners are outside the shaft.
TEST(Shaft, CutsTheUnionBoxCornersTheHullDoesNotReach) {
  const BoxD a{{0, 0, 0}, {1, 1, 1}}, b{{10, 0, 10}, {11, 1, 11}};
  Shaft shaft(a, b);
  EXPECT_TRUE(shaft.mayMeetBox({5.5, 0.5, 5.5}, {5.5, 0.5, 5.5}));  // the middle of the segment of centres
  EXPECT_FALSE(shaft.mayMeetBox({10.5, 0.5, 0.5}, {10.5, 0.5, 0.5}));
  EXPECT_FALSE(shaft.mayMeetBox({0.5, 0.5, 10.5}, {0.5, 0.5, 10.5}));
  // A box straddling the diagonal band's edge may meet it; one just beyond may not.
  EXPECT_TRUE(shaft.mayMeetBox({5.0, 0.0, 3.0}, {6.0, 1.0, 4.5}));
  EXPECT_FALSE(shaft.mayMeetBox({5.0, 0.0, 2.0}, {6.0, 1.0, 3.0}));
}

// A triangle around a point of some segment is never culled. The triangle's vertices are floats
// (as scene vertices are): the segment goes from a point of a through the float triangle's
// centroid, on to b (cases where it would leave b are skipped).
TEST(Shaft, NeverCullsATriangleASegmentCrosses) {
  int tested = 0;
  for (const Pair& p : randomPairs(400)) {
    Shaft shaft(p.a, p.b);
    const double reach = glm::length(glm::max(p.a.hi, p.b.hi) - glm::min(p.a.lo, p.b.lo));
    for (int k = 0; k < 100; ++k) {
      const glm::dvec3 pa = pointIn(p.a), pb = pointIn(p.b);
      const double t = uniform(0.05, 0.95);
      const glm::dvec3 m = glm::mix(pa, pb, t);
      const double r = reach * std::pow(10.0, uniform(-4.0, 0.0));
      glm::vec3 v[3];
      for (glm::vec3& q : v) q = glm::vec3(m + r * glm::dvec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)));
      glm::dvec3 c;  // the float triangle's centroid, inside it
      for (int k = 0; k < 3; ++k) c[k] = (double(v[0][k]) + double(v[1][k]) + double(v[2][k])) / 3.0;
      const glm::dvec3 end = pa + (c - pa) / t;  // the segment from pa through c, to b's side
      if (glm::any(glm::lessThan(end, p.b.lo)) || glm::any(glm::greaterThan(end, p.b.hi))) continue;
      ++tested;
      ASSERT_TRUE(shaft.mayMeetTriangle(v[0], v[1], v[2])) << "a triangle around a segment's point was culled";
    }
  }
  EXPECT_GT(tested, 10000);
}

// What culling must catch to be worth anything: a receiver's own floor just below its rays'
// origins, a ceiling just above the light, a wall beside the shaft and geometry far away.
TEST(Shaft, CullsTrianglesClearOfTheHull) {
  for (const glm::dvec3 base : {glm::dvec3(0.0), glm::dvec3(2e4, 0.0, -2e4)}) {
    // Ray origins 1 um above a floor at y = 0 (a float offset there is ~1e-7 m at the origin,
    // 2 mm at 20 km: 1 um is below both), a light 3 m up.
    const float lift = base.x == 0.0 ? 1e-6f : 4e-3f;
    const BoxD origins{base + glm::dvec3(-0.5, lift, -0.5), base + glm::dvec3(0.5, lift, 0.5)};
    const BoxD light{base + glm::dvec3(1.0, 3.0, -0.2), base + glm::dvec3(1.4, 3.0, 0.2)};
    Shaft shaft(origins, light);
    auto tri = [&](glm::dvec3 a, glm::dvec3 b, glm::dvec3 c) {
      return shaft.mayMeetTriangle(glm::vec3(base + a), glm::vec3(base + b), glm::vec3(base + c));
    };
    EXPECT_FALSE(tri({-100, 0, -100}, {100, 0, -100}, {0, 0, 100})) << "the floor";
    EXPECT_FALSE(tri({-100, 3.001, -100}, {100, 3.001, -100}, {0, 3.001, 100})) << "a ceiling above the light";
    EXPECT_FALSE(tri({-2, 0, 0.6}, {2, 0, 0.6}, {0, 4, 0.6})) << "a wall beside the shaft";
    EXPECT_FALSE(tri({50, 1, 50}, {51, 1, 50}, {50, 2, 51})) << "far away";
    EXPECT_TRUE(tri({-2, 1.5, -2}, {2, 1.5, -2}, {0, 1.5, 2})) << "a plate across the shaft";
    EXPECT_TRUE(tri({-2, -1, 0.3}, {2, -1, 0.3}, {0, 4, 0.3})) << "a wall through the shaft";
  }
}

// Random triangle soups: the BVH finds exactly the triangles a loop over all of them finds.
TEST(OccluderBvh, FindsWhatTestingEveryTriangleFinds) {
  std::vector<OccluderBvh::Triangle> tris;
  for (int t = 0; t < 2100; ++t) {
    const glm::dvec3 c(uniform(-10, 10), uniform(-10, 10), uniform(-10, 10));
    const double r = std::pow(10.0, uniform(-2.0, 0.5));
    OccluderBvh::Triangle tri;
    for (glm::vec3& v : tri.v) v = glm::vec3(c + r * glm::dvec3(uniform(-1, 1), uniform(-1, 1), uniform(-1, 1)));
    tris.push_back(tri);
  }
  OccluderBvh bvh(tris);
  ASSERT_EQ(bvh.triangleCount(), 2100u);
  int emptyShafts = 0, busyShafts = 0;
  std::vector<uint32_t> found;
  for (int i = 0; i < 300; ++i) {
    const double size = std::pow(10.0, uniform(-1.5, 0.5));
    Shaft shaft(randomBox({uniform(-10, 10), uniform(-10, 10), uniform(-10, 10)}, size),
                randomBox({uniform(-10, 10), uniform(-10, 10), uniform(-10, 10)}, size));
    std::vector<glm::vec3> expected;
    for (uint32_t t = 0; t < bvh.triangleCount(); ++t) {
      const OccluderBvh::Triangle& tri = bvh.triangle(t);
      if (shaft.mayMeetTriangle(tri.v[0], tri.v[1], tri.v[2])) expected.push_back(tri.v[0]);
    }
    ASSERT_EQ(bvh.candidates(shaft, bvh.triangleCount(), found), expected.size());
    ASSERT_EQ(bvh.empty(shaft), expected.empty());
    std::vector<glm::vec3> got;
    for (uint32_t t : found) got.push_back(bvh.triangle(t).v[0]);
    auto less = [](const glm::vec3& p, const glm::vec3& q) {
      return std::tie(p.x, p.y, p.z) < std::tie(q.x, q.y, q.z);
    };
    std::sort(expected.begin(), expected.end(), less);
    std::sort(got.begin(), got.end(), less);
    ASSERT_EQ(got, expected);
    // The limit stops the search one past it.
    if (expected.size() > 3) {
      EXPECT_EQ(bvh.candidates(shaft, 2, found), 3u);
    }
    (expected.empty() ? emptyShafts : busyShafts)++;
  }
  // Both kinds occurred, so both answers were checked.
  EXPECT_GT(emptyShafts, 10);
  EXPECT_GT(busyShafts, 10);
}

TEST(OccluderBvh, NoTrianglesNothingBlocks) {
  OccluderBvh bvh(std::vector<OccluderBvh::Triangle>{});
  EXPECT_TRUE(bvh.empty(Shaft({{0, 0, 0}, {1, 1, 1}}, {{2, 2, 2}, {3, 3, 3}})));
}

}  // namespace
}  // namespace penumbra::raytrace
