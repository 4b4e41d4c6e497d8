// Tests for the scenes/ files: each loads and holds what it claims.
#include <gtest/gtest.h>

#include "scene/load.h"
#include "test_util.h"

namespace penumbra::scene {
namespace {

using test::sceneFile;

Bounds3 meshBounds(const Mesh& m) {
  Bounds3 b;
  for (const glm::vec3& p : m.positions) b.extend(p);
  return b;
}

void expectNear(const glm::vec3& a, const glm::vec3& b, float tol) {
  EXPECT_NEAR(glm::length(a - b), 0.0f, tol) << a.x << " " << a.y << " " << a.z;
}

// The ground plane every scene starts with: size w x w at y = 0, facing up.
void expectGround(const Scene& s, float w) {
  const Mesh& g = s.meshes.at(0);
  EXPECT_EQ(g.triangleCount(), 2u);
  Bounds3 b = meshBounds(g);
  expectNear(b.lo, {-w / 2, 0, -w / 2}, 1e-5f);
  expectNear(b.hi, {w / 2, 0, w / 2}, 1e-5f);
  expectNear(g.normals[0], {0, 1, 0}, 1e-6f);
}

TEST(Scenes, DefaultIsTheEngineOnTheGround) {
  Scene s = loadScene(sceneFile("default.json"));
  expectGround(s, 6.0f);
  EXPECT_EQ(s.triangleCount(), 2u + 121496u);  // the ground plus the instanced engine
  Bounds3 engine;
  for (size_t i = 1; i < s.meshes.size(); ++i) engine.extend(meshBounds(s.meshes[i]));
  EXPECT_NEAR(engine.lo.y, 0.0f, 0.01f);  // resting on the ground, within 1 cm
  EXPECT_GT(engine.extent().x, 2.0f);     // millimetres scaled to metres: ~3 m long
  EXPECT_LT(engine.extent().x, 4.0f);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].type, LightType::kRect);
  EXPECT_EQ(s.lights[0].size, glm::vec2(1.0f));
  EXPECT_NEAR(s.lights[0].position.y, 3.0f, 1e-6f);
  EXPECT_TRUE(s.hasCamera);
}

TEST(Scenes, BoxesIsTheParallelOccluderCase) {
  Scene s = loadScene(sceneFile("boxes.json"));
  ASSERT_EQ(s.meshes.size(), 2u);
  expectGround(s, 6.0f);
  Bounds3 occ = meshBounds(s.meshes[1]);
  expectNear(occ.lo, {-0.5f, 0.99f, -0.5f}, 1e-5f);
  expectNear(occ.hi, {0.5f, 1.01f, 0.5f}, 1e-5f);
  ASSERT_EQ(s.lights.size(), 1u);
  const Light& l = s.lights[0];
  EXPECT_EQ(l.type, LightType::kRect);
  EXPECT_EQ(l.size, glm::vec2(1.0f));
  expectNear(l.position, {0, 3, 0}, 1e-6f);
  expectNear(l.direction, {0, -1, 0}, 1e-6f);  // parallel to the occluder and the ground
}

TEST(Scenes, ContactHasRestingBoxesAWireALeafAndADiskLight) {
  Scene s = loadScene(sceneFile("contact.json"));
  ASSERT_EQ(s.meshes.size(), 5u);
  expectGround(s, 5.0f);
  for (size_t i : {1, 2, 3}) EXPECT_NEAR(meshBounds(s.meshes[i]).lo.y, 0.0f, 1e-5f) << "mesh " << i;
  Bounds3 wire = meshBounds(s.meshes[3]);
  expectNear(wire.extent(), {0.01f, 1.5f, 0.01f}, 1e-5f);
  // The leaf: 0.4 x 0.002 x 0.25, tilted, floating above the ground.
  const Mesh& leaf = s.meshes[4];
  Bounds3 lb = meshBounds(leaf);
  EXPECT_GT(lb.lo.y, 0.3f);
  EXPECT_GT(lb.extent().y, 0.05f);  // tilted out of the horizontal
  float area = 0.0f;
  for (size_t t = 0; t < leaf.triangleCount(); ++t) {
    glm::vec3 a = leaf.positions[leaf.indices[3 * t]];
    area += 0.5f * glm::length(glm::cross(leaf.positions[leaf.indices[3 * t + 1]] - a, leaf.positions[leaf.indices[3 * t + 2]] - a));
  }
  EXPECT_NEAR(area, 2 * (0.4f * 0.25f + 0.4f * 0.002f + 0.25f * 0.002f), 1e-5f);
  ASSERT_EQ(s.lights.size(), 1u);
  EXPECT_EQ(s.lights[0].type, LightType::kDisk);
  EXPECT_EQ(s.lights[0].radius, 0.3f);
}

TEST(Scenes, TexturedIsBoxTexturedOnTheGround) {
  Scene s = loadScene(sceneFile("textured.json"));
  expectGround(s, 4.0f);
  ASSERT_EQ(s.meshes.size(), 2u);
  EXPECT_EQ(s.meshes[1].triangleCount(), 12u);
  EXPECT_NEAR(meshBounds(s.meshes[1]).lo.y, 0.0f, 1e-5f);
  ASSERT_EQ(s.textures.size(), 1u);
  EXPECT_EQ(s.textures[0].width, 211);
  EXPECT_GE(s.materials.at(s.meshes[1].material).baseColorTexture, 0);
  EXPECT_EQ(s.meshes[1].uvs.size(), s.meshes[1].positions.size());
  EXPECT_EQ(s.lights.at(0).type, LightType::kRect);
}

}  // namespace
}  // namespace penumbra::scene

namespace penumbra::scene {
namespace {

// scenes/hard: the stability cases (README, Numerical stability) hold what their names say.
TEST(Scenes, HardScenesHoldTheirCases) {
  auto groundSide = [](const Scene& s) {
    Bounds3 b;
    for (const glm::vec3& p : s.meshes.at(0).positions) b.extend(p);
    return b.extent().x;
  };
  EXPECT_NEAR(groundSide(loadScene(test::sceneFile("hard/cube-10m-ground.json"))), 10.0f, 1e-4f);
  EXPECT_NEAR(groundSide(loadScene(test::sceneFile("hard/cube-2km-ground.json"))), 2000.0f, 1e-2f);
  EXPECT_NEAR(groundSide(loadScene(test::sceneFile("hard/engine-400m-ground.json"))), 400.0f, 1e-3f);
  Scene far = loadScene(test::sceneFile("hard/cube-20km-out.json"));
  EXPECT_GT(glm::length(far.origin), 2.8e4);
  EXPECT_LT(glm::length(far.camera.target), 1.0f);  // local: near its own origin
  Scene engine = loadScene(test::sceneFile("hard/engine-10m-ground.json"));
  EXPECT_GT(engine.triangleCount(), 100000u);
}

}  // namespace
}  // namespace penumbra::scene
