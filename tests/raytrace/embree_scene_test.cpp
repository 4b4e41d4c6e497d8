// EmbreeScene queries and primaryHits' camera convention.
#include "raytrace/embree_scene.h"

#include <gtest/gtest.h>
#include <tbb/parallel_for.h>

#include "raytrace/primary_hits.h"
#include "scene/shapes.h"

namespace penumbra::raytrace {
namespace {

glm::mat4 translate(float x, float y, float z) { return glm::translate(glm::mat4(1.0f), glm::vec3(x, y, z)); }

TEST(EmbreeScene, SegmentsAreBlockedOnlyByWhatLiesBetween) {
  std::vector<scene::Mesh> meshes = {scene::makeBox({1, 1, 1}, translate(0, 1, 0))};
  EmbreeScene s(meshes);
  EXPECT_EQ(s.triangleCount(), 12u);
  EXPECT_TRUE(s.occluded({0, -1, 0}, {0, 3, 0}));
  EXPECT_FALSE(s.occluded({2, -1, 0}, {2, 3, 0}));
  // Ends just short of the target: a target on the box's surface is not blocked by it.
  EXPECT_FALSE(s.occluded({0, -1, 0}, {0, 0.5f, 0}));
  // Batches (8-wide packets, a partial last packet) agree with single rays.
  std::vector<glm::vec3> targets;
  for (int i = 0; i < 19; ++i) targets.emplace_back(-1.0f + 0.11f * i, 3.0f, 0.1f * (i % 3));
  std::vector<uint8_t> out(targets.size());
  s.occluded({0, -1, 0}, targets, out);
  for (size_t i = 0; i < targets.size(); ++i) EXPECT_EQ(out[i] != 0, s.occluded({0, -1, 0}, targets[i])) << i;
}

// The occluder BVH holds the same triangles (an empty mesh skipped), built once for all threads.
TEST(EmbreeScene, OccludersAreTheSameTrianglesBuiltOnce) {
  std::vector<scene::Mesh> meshes = {scene::Mesh{}, scene::makeBox({1, 1, 1}, translate(0, 1, 0)),
                                     scene::makePlane(4, 4, translate(0, 0, 0))};
  EmbreeScene s(meshes);
  const OccluderBvh* seen[4] = {};
  tbb::parallel_for(0, 4, [&](int i) { seen[i] = &s.occluders(); });
  for (const OccluderBvh* p : seen) EXPECT_EQ(p, seen[0]);
  ASSERT_EQ(seen[0]->triangleCount(), s.triangleCount());
  // A shaft from below the box to above it meets the box; one beside it meets nothing (the
  // plane lies below every point of it).
  EXPECT_FALSE(s.occluders().empty(Shaft({{-0.1, 0.2, -0.1}, {0.1, 0.3, 0.1}}, {{-0.1, 3.0, -0.1}, {0.1, 3.0, 0.1}})));
  EXPECT_TRUE(s.occluders().empty(Shaft({{1.5, 0.2, 1.5}, {1.7, 0.3, 1.7}}, {{1.5, 3.0, 1.5}, {1.7, 3.0, 1.7}})));
}

TEST(EmbreeScene, IntersectReportsMeshNormalAndDistance) {
  std::vector<scene::Mesh> meshes = {scene::Mesh{}, scene::makePlane(4, 4, translate(0, 2, 0))};
  EmbreeScene s(meshes);  // the empty mesh is skipped but keeps its index
  EmbreeScene::Hit hit;
  ASSERT_TRUE(s.intersect({0.3f, 0, 0}, {0, 2, 0}, 0.0f, kInfinity, hit));
  EXPECT_NEAR(hit.t, 1.0f, 1e-6f);  // in units of the direction's length
  EXPECT_EQ(hit.mesh, 1);
  EXPECT_NEAR(std::abs(hit.geometricNormal.y), 1.0f, 1e-6f);
  EXPECT_NEAR(s.shadingNormal(hit).y, 1.0f, 1e-6f);
  EXPECT_FALSE(s.intersect({0.3f, 0, 0}, {0, 2, 0}, 0.0f, 0.9f, hit));
}

TEST(PrimaryHits, FollowTheCameraConvention) {
  // A wall at z = 0 facing away from the camera (normal -z): normals must come back facing it.
  glm::mat4 m = glm::rotate(glm::mat4(1.0f), -0.5f * kPi, glm::vec3(1, 0, 0));
  std::vector<scene::Mesh> meshes = {scene::makePlane(10, 10, m)};
  ASSERT_NEAR(meshes[0].normals[0].z, -1.0f, 1e-6f);
  EmbreeScene s(meshes);
  scene::Camera cam;
  cam.position = {0, 0, 5};
  cam.target = {0, 0, 0};
  cam.fovY = radians(60.0f);
  const int w = 41, h = 21;
  Receivers r = primaryHits(s, cam, w, h);
  r.validate();
  // Centre pixel (20, 10) looks straight at the origin.
  size_t c = r.index(20, 10);
  ASSERT_TRUE(r.covered[c]);
  EXPECT_NEAR(glm::length(r.position[c]), 0.0f, 1e-5f);
  EXPECT_NEAR(r.normal[c].z, 1.0f, 1e-6f);
  // Row 0 is the top (+y), column 0 the left (-x); aspect is W / H.
  const float tanY = std::tan(radians(30.0f)), tanX = tanY * w / h;
  size_t top = r.index(20, 0);
  ASSERT_TRUE(r.covered[top]);
  EXPECT_NEAR(r.position[top].y, 5.0f * tanY * (1.0f - 1.0f / h), 1e-4f);
  float ndcX = 2.0f * (14 + 0.5f) / w - 1.0f;
  size_t left = r.index(14, 10);
  ASSERT_TRUE(r.covered[left]);
  EXPECT_NEAR(r.position[left].x, 5.0f * tanX * ndcX, 1e-4f);
  EXPECT_LT(r.position[left].x, 0.0f);
  // The wall spans x in [-5, 5]: the left and right columns (|x| = 5.5 m) see nothing.
  EXPECT_FALSE(r.covered[r.index(0, 0)]);
  EXPECT_FALSE(r.covered[r.index(w - 1, h - 1)]);
}

}  // namespace
}  // namespace penumbra::raytrace
