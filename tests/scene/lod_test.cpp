// Tests for scene/lod: each level's stated error against its true distance from the mesh,
// measured here in double precision by brute force; the levels' shape; pickLod's rule.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <set>
#include <tuple>

#include <glm/gtc/matrix_transform.hpp>

#include "scene/lod.h"
#include "scene/scene_file.h"
#include "scene/shapes.h"
#include "test_util.h"

namespace penumbra::scene {
namespace {

using dvec3 = glm::dvec3;

// A UV sphere of radius r: `rings` x `segments` quads, the seam's vertices duplicated (as a
// textured sphere's are), smooth normals.
Mesh uvSphere(float r, int rings, int segments) {
  Mesh m;
  for (int i = 0; i <= rings; ++i)
    for (int j = 0; j <= segments; ++j) {
      // The seam's column repeats the first one's positions bit for bit, the poles are exact.
      const float th = kPi * i / rings, ph = 2.0f * kPi * (j % segments) / segments;
      glm::vec3 n(std::sin(th) * std::cos(ph), std::cos(th), std::sin(th) * std::sin(ph));
      if (i == 0 || i == rings) n = glm::vec3(0.0f, i == 0 ? 1.0f : -1.0f, 0.0f);
      m.positions.push_back(r * n);
      m.normals.push_back(n);
      m.uvs.push_back({float(j) / segments, float(i) / rings});
    }
  for (int i = 0; i < rings; ++i)
    for (int j = 0; j < segments; ++j) {
      const uint32_t a = i * (segments + 1) + j, b = a + 1, c = a + segments + 1, d = c + 1;
      if (i > 0) m.indices.insert(m.indices.end(), {a, b, c});  // skip the poles' zero-area triangles
      if (i < rings - 1) m.indices.insert(m.indices.end(), {b, d, c});
    }
  return m;
}

// A closed cylinder (radius r, height h) whose caps have their own vertices (flat normals: a
// hard edge, as CAD exports have), its side finely cut along its length.
Mesh cylinder(float r, float h, int segments, int slices) {
  Mesh m;
  auto ring = [&](float y, bool cap, glm::vec3 capNormal) {
    const uint32_t first = static_cast<uint32_t>(m.positions.size());
    for (int j = 0; j < segments; ++j) {
      const float ph = 2.0f * kPi * j / segments;
      const glm::vec3 radial(std::cos(ph), 0.0f, std::sin(ph));
      m.positions.push_back(glm::vec3(r * radial.x, y, r * radial.z));
      m.normals.push_back(cap ? capNormal : radial);
    }
    return first;
  };
  std::vector<uint32_t> side;
  for (int s = 0; s <= slices; ++s) side.push_back(ring(h * s / slices, false, {}));
  for (int s = 0; s < slices; ++s)
    for (int j = 0; j < segments; ++j) {
      const uint32_t a = side[s] + j, b = side[s] + (j + 1) % segments, c = side[s + 1] + j, d = side[s + 1] + (j + 1) % segments;
      m.indices.insert(m.indices.end(), {a, c, b, b, c, d});
    }
  for (int cap = 0; cap < 2; ++cap) {
    const float y = cap ? h : 0.0f;
    const uint32_t first = ring(y, true, {0.0f, cap ? 1.0f : -1.0f, 0.0f});
    const uint32_t centre = static_cast<uint32_t>(m.positions.size());
    m.positions.push_back({0.0f, y, 0.0f});
    m.normals.push_back({0.0f, cap ? 1.0f : -1.0f, 0.0f});
    for (int j = 0; j < segments; ++j) {
      const uint32_t a = first + j, b = first + (j + 1) % segments;
      if (cap) m.indices.insert(m.indices.end(), {centre, b, a});
      else m.indices.insert(m.indices.end(), {centre, a, b});
    }
  }
  return m;
}

// Distance from p to triangle abc (Ericson, Real-Time Collision Detection 5.1.5), in double.
double pointTriangle(dvec3 p, dvec3 a, dvec3 b, dvec3 c) {
  const dvec3 ab = b - a, ac = c - a, ap = p - a;
  const double d1 = glm::dot(ab, ap), d2 = glm::dot(ac, ap);
  if (d1 <= 0 && d2 <= 0) return glm::length(p - a);
  const dvec3 bp = p - b;
  const double d3 = glm::dot(ab, bp), d4 = glm::dot(ac, bp);
  if (d3 >= 0 && d4 <= d3) return glm::length(p - b);
  const double vc = d1 * d4 - d3 * d2;
  if (vc <= 0 && d1 >= 0 && d3 <= 0) return glm::length(p - (a + ab * (d1 / (d1 - d3))));
  const dvec3 cp = p - c;
  const double d5 = glm::dot(ab, cp), d6 = glm::dot(ac, cp);
  if (d6 >= 0 && d5 <= d6) return glm::length(p - c);
  const double vb = d5 * d2 - d1 * d6;
  if (vb <= 0 && d2 >= 0 && d6 <= 0) return glm::length(p - (a + ac * (d2 / (d2 - d6))));
  const double va = d3 * d6 - d5 * d4;
  if (va <= 0 && (d4 - d3) >= 0 && (d5 - d6) >= 0)
    return glm::length(p - (b + (c - b) * ((d4 - d3) / ((d4 - d3) + (d5 - d6)))));
  const double denom = 1.0 / (va + vb + vc);
  return glm::length(p - (a + ab * (vb * denom) + ac * (vc * denom)));
}

// Points spread over each triangle of `indices`: its corners, edge midpoints and centroid.
std::vector<dvec3> surfacePoints(const Mesh& m, const std::vector<uint32_t>& indices) {
  std::vector<dvec3> pts;
  for (size_t t = 0; t + 2 < indices.size(); t += 3) {
    const dvec3 a = m.positions[indices[t]], b = m.positions[indices[t + 1]], c = m.positions[indices[t + 2]];
    pts.insert(pts.end(), {a, b, c, (a + b) / 2.0, (b + c) / 2.0, (a + c) / 2.0, (a + b + c) / 3.0});
  }
  return pts;
}

double distanceToSurface(dvec3 p, const Mesh& m, const std::vector<uint32_t>& indices) {
  double best = INFINITY;
  for (size_t t = 0; t + 2 < indices.size(); t += 3)
    best = std::min(best, pointTriangle(p, m.positions[indices[t]], m.positions[indices[t + 1]], m.positions[indices[t + 2]]));
  return best;
}

// The two-sided (Hausdorff) distance between the mesh and a level, over the sample points.
double trueError(const Mesh& m, const std::vector<uint32_t>& level) {
  double worst = 0.0;
  for (const dvec3& p : surfacePoints(m, m.indices)) worst = std::max(worst, distanceToSurface(p, m, level));
  for (const dvec3& p : surfacePoints(m, level)) worst = std::max(worst, distanceToSurface(p, m, m.indices));
  return worst;
}

// Edges used by one triangle only (by vertex position, so seams' duplicates are one edge).
size_t openEdges(const Mesh& m, const std::vector<uint32_t>& indices) {
  auto key = [&](uint32_t i) {
    const glm::vec3 p = m.positions[i];
    return std::make_tuple(p.x, p.y, p.z);
  };
  std::map<std::pair<std::tuple<float, float, float>, std::tuple<float, float, float>>, int> uses;
  for (size_t t = 0; t + 2 < indices.size(); t += 3)
    for (int e = 0; e < 3; ++e) {
      auto a = key(indices[t + e]), b = key(indices[t + (e + 1) % 3]);
      if (b < a) std::swap(a, b);
      ++uses[{a, b}];
    }
  return std::count_if(uses.begin(), uses.end(), [](const auto& u) { return u.second == 1; });
}

void expectLevelsHold(const Mesh& m, const char* what) {
  const std::vector<LodLevel> levels = buildLods(m);
  ASSERT_FALSE(levels.empty()) << what << ": a finely cut mesh simplifies";
  size_t before = m.triangleCount();
  float errorBefore = 0.0f;
  for (size_t i = 0; i < levels.size(); ++i) {
    const LodLevel& l = levels[i];
    ASSERT_EQ(l.indices.size() % 3, 0u);
    const size_t tris = l.indices.size() / 3;
    EXPECT_LE(tris * 5, before * 4) << what << " level " << i << ": at least 20% fewer triangles";
    EXPECT_GE(l.errorM, errorBefore) << what << ": errors ascend";
    for (uint32_t v : l.indices) ASSERT_LT(v, m.positions.size());
    EXPECT_EQ(openEdges(m, m.indices), 0u) << what << ": closed";
    EXPECT_EQ(openEdges(m, l.indices), 0u) << what << " level " << i << ": a closed mesh stays closed (no cracks)";
    const double measured = trueError(m, l.indices);
    std::printf("[lod] %s level %zu: %zu -> %zu triangles, stated %.5f m, measured %.5f m\n", what, i,
                m.triangleCount(), tris, l.errorM, measured);
    EXPECT_LE(measured, l.errorM * 1.0001 + 1e-7) << what << " level " << i << ": the surface moved further than stated";
    before = tris;
    errorBefore = l.errorM;
  }
}

TEST(Lod, EachLevelsSurfaceLiesWithinItsStatedErrorOfASphere) {
  expectLevelsHold(uvSphere(0.5f, 32, 64), "sphere");
}

TEST(Lod, EachLevelsSurfaceLiesWithinItsStatedErrorOfACylinderWithHardEdges) {
  expectLevelsHold(cylinder(0.1f, 0.4f, 96, 12), "cylinder");
}

TEST(Lod, FlatShapesHaveNoCoarserLevels) {
  EXPECT_TRUE(buildLods(makeBox({1, 2, 3})).empty());
  EXPECT_TRUE(buildLods(makePlane(6, 6)).empty());
}

TEST(Lod, PickTakesTheCoarsestLevelWithinTheError) {
  const std::vector<float> levels = {0.001f, 0.004f, 0.016f};
  EXPECT_EQ(pickLod(levels, 0.0f), -1);
  EXPECT_EQ(pickLod(levels, 0.0009f), -1);
  EXPECT_EQ(pickLod(levels, 0.001f), 0);
  EXPECT_EQ(pickLod(levels, 0.01f), 1);
  EXPECT_EQ(pickLod(levels, 1.0f), 2);
  EXPECT_EQ(pickLod(std::vector<float>{}, 1.0f), -1);
}

TEST(Lod, TheEngineKeepsItsVerticesAndLosesMostTrianglesAtItsCoarsestLevels) {
  const Scene s = loadSceneFile(test::sceneFile("default.json"));
  size_t full = 0, coarsest = 0;
  for (const Mesh& m : s.meshes) {
    const std::vector<LodLevel> levels = buildLods(m);
    full += m.triangleCount();
    coarsest += levels.empty() ? m.triangleCount() : levels.back().indices.size() / 3;
    std::set<uint32_t> used(m.indices.begin(), m.indices.end());
    for (const LodLevel& l : levels)
      for (uint32_t v : l.indices) ASSERT_TRUE(used.count(v)) << "a level uses only the mesh's own vertices";
  }
  std::printf("[lod] default scene: %zu -> %zu triangles at the coarsest levels\n", full, coarsest);
  EXPECT_LT(coarsest * 2, full);
}

TEST(Lod, TheEnginesMeshesLevelsLieWithinTheirStatedErrors) {
  // Real CAD tessellation: the three largest of the engine's meshes under 2,500 triangles
  // (larger ones make the brute-force distance too slow for a test).
  const Scene s = loadSceneFile(test::sceneFile("default.json"));
  std::vector<const Mesh*> meshes;
  for (const Mesh& m : s.meshes)
    if (m.triangleCount() < 2500) meshes.push_back(&m);
  std::sort(meshes.begin(), meshes.end(), [](const Mesh* a, const Mesh* b) { return a->triangleCount() > b->triangleCount(); });
  ASSERT_GE(meshes.size(), 3u);
  for (int i = 0; i < 3; ++i) {
    const Mesh& m = *meshes[i];
    for (const LodLevel& l : buildLods(m)) {
      const double measured = trueError(m, l.indices);
      std::printf("[lod] engine mesh %s: %zu -> %zu triangles, stated %.5f m, measured %.5f m\n", m.name.c_str(),
                  m.triangleCount(), l.indices.size() / 3, l.errorM, measured);
      EXPECT_LE(measured, l.errorM * 1.0001 + 1e-7) << m.name;
    }
  }
}

}  // namespace
}  // namespace penumbra::scene
