// Tests for the glTF loader on real models: counts, hierarchy transforms, textures, cameras.
#include <gtest/gtest.h>
#include <tiny_gltf.h>

#include <functional>

#include "core/image_io.h"
#include "scene/gltf_loader.h"
#include "scene/load.h"
#include "test_util.h"

namespace penumbra::scene {
namespace {

using test::assimpModel;

tinygltf::Model readWithTinygltf(const std::string& path) {
  tinygltf::TinyGLTF loader;
  tinygltf::Model model;
  std::string err, warn;
  bool ok = path.ends_with(".glb") ? loader.LoadBinaryFromFile(&model, &err, &warn, path)
                                   : loader.LoadASCIIFromFile(&model, &err, &warn, path);
  EXPECT_TRUE(ok) << err;
  return model;
}

// The test's own walk of the default scene: world matrix of every mesh instance.
void walk(const tinygltf::Model& m, int node, const glm::dmat4& parent,
          const std::function<void(int mesh, const glm::dmat4&)>& f) {
  const tinygltf::Node& n = m.nodes[node];
  glm::dmat4 local(1.0);
  if (n.matrix.size() == 16) local = glm::make_mat4(n.matrix.data());
  ASSERT_TRUE(n.rotation.empty() && n.scale.empty() && n.translation.empty());  // the engine uses matrices only
  glm::dmat4 world = parent * local;
  if (n.mesh >= 0) f(n.mesh, world);
  for (int c : n.children) walk(m, c, world, f);
}

TEST(GltfReal, EngineTriangleCountAndHierarchy) {
  tinygltf::Model model = readWithTinygltf(test::enginePath());
  size_t expectedTriangles = 0;
  Bounds3 raw, transformedBoxes;
  for (int root : model.scenes[model.defaultScene].nodes)
    walk(model, root, glm::dmat4(1.0), [&](int mesh, const glm::dmat4& world) {
      for (const tinygltf::Primitive& p : model.meshes[mesh].primitives) {
        ASSERT_EQ(p.mode, TINYGLTF_MODE_TRIANGLES);
        expectedTriangles += model.accessors[p.indices].count / 3;
        const tinygltf::Accessor& pos = model.accessors[p.attributes.at("POSITION")];
        Bounds3 box;
        box.extend(glm::vec3(pos.minValues[0], pos.minValues[1], pos.minValues[2]));
        box.extend(glm::vec3(pos.maxValues[0], pos.maxValues[1], pos.maxValues[2]));
        raw.extend(box);
        transformedBoxes.extend(box.transformed(glm::mat4(world)));
      }
    });
  Scene s = loadScene(test::enginePath());
  EXPECT_EQ(s.triangleCount(), expectedTriangles);
  EXPECT_GT(s.triangleCount(), 120000u);  // known: 121,496 with instancing
  EXPECT_LT(s.triangleCount(), 123000u);
  Bounds3 b = s.bounds();
  // Node transforms applied: inside the transformed accessor boxes, unlike the raw min/max.
  for (int k = 0; k < 3; ++k) {
    EXPECT_GE(b.lo[k], transformedBoxes.lo[k] - 1e-2f);
    EXPECT_LE(b.hi[k], transformedBoxes.hi[k] + 1e-2f);
  }
  EXPECT_GT(glm::length(b.lo - raw.lo) + glm::length(b.hi - raw.hi), 10.0f);  // millimetres
  EXPECT_GT(b.extent().x, 100.0f);  // millimetres, loaded as is
  for (const Mesh& m : s.meshes) {
    ASSERT_EQ(m.normals.size(), m.positions.size());
    for (const glm::vec3& n : m.normals) ASSERT_NEAR(glm::length(n), 1.0f, 1e-4f);
  }
}

TEST(GltfReal, EngineBareSceneHasItsCameraAndADefaultLight) {
  Scene s = loadScene(test::enginePath());
  EXPECT_TRUE(s.hasCamera);  // the file holds one perspective camera
  EXPECT_NEAR(s.camera.fovY, 0.3143463730812073f, 1e-6f);
  EXPECT_NEAR(s.camera.position.x, 1005.9874f, 1e-2f);  // node 81's translation
  ASSERT_EQ(s.lights.size(), 1u);
  const Light& l = s.lights[0];
  Bounds3 b = s.bounds();
  EXPECT_EQ(l.type, LightType::kRect);
  EXPECT_GT(l.position.y, b.hi.y);
  glm::vec3 floor(l.position.x, b.lo.y, l.position.z);
  EXPECT_NEAR(l.intensity * unoccludedIrradianceFactor(l, floor, {0, 1, 0}), kPi, 1e-3f);
  EXPECT_NEAR(l.size.x, 0.25f * std::max(b.extent().x, b.extent().z), 1e-3f);
}

void expectBoxTextured(const Scene& s, const std::string& png) {
  ASSERT_EQ(s.triangleCount(), 12u);
  Bounds3 b = s.bounds();
  for (int k = 0; k < 3; ++k) {
    EXPECT_NEAR(b.lo[k], -0.5f, 1e-5f);
    EXPECT_NEAR(b.hi[k], 0.5f, 1e-5f);
  }
  ASSERT_EQ(s.meshes.size(), 1u);
  const Mesh& m = s.meshes[0];
  EXPECT_EQ(m.uvs.size(), m.positions.size());
  ASSERT_EQ(s.materials.size(), 1u);
  ASSERT_EQ(m.material, 0);
  ASSERT_EQ(s.materials[0].baseColorTexture, 0);
  ASSERT_EQ(s.textures.size(), 1u);
  const Texture& t = s.textures[0];
  // libpng, independently of tinygltf's stb_image.
  Image ref = readPng(png);
  ASSERT_EQ(t.width, ref.width());
  ASSERT_EQ(t.height, ref.height());
  EXPECT_EQ(t.width, 211);
  ASSERT_EQ(t.rgba.size(), size_t(t.width) * t.height * 4);
  for (int y : {0, 50, 105, 210})
    for (int x : {0, 77, 105, 210})
      for (int c = 0; c < std::min(ref.channelCount(), 3); ++c)
        EXPECT_NEAR(t.rgba[(size_t(y) * t.width + x) * 4 + c], ref.at(x, y, c) * 255.0f, 0.51f);
}

TEST(GltfReal, BoxTexturedSeparateEmbeddedAndBinaryAgree) {
  std::string png = assimpModel("BoxTextured-glTF/CesiumLogoFlat.png");
  expectBoxTextured(loadScene(test::boxTexturedPath()), png);
  expectBoxTextured(loadScene(assimpModel("BoxTextured-glTF-Embedded/BoxTextured.gltf")), png);
  expectBoxTextured(loadScene(assimpModel("BoxTextured-glTF-Binary/BoxTextured.glb")), png);
}

TEST(GltfReal, CamerasFileGivesThePerspectiveCamera) {
  Scene s = loadScene(assimpModel("cameras/Cameras.gltf"));
  ASSERT_TRUE(s.hasCamera);
  EXPECT_NEAR(s.camera.fovY, 0.7f, 1e-6f);
  EXPECT_NEAR(glm::length(s.camera.position - glm::vec3(0.5f, 0.5f, 3.0f)), 0.0f, 1e-6f);
  glm::vec3 fwd = glm::normalize(s.camera.target - s.camera.position);
  EXPECT_NEAR(glm::length(fwd - glm::vec3(0, 0, -1)), 0.0f, 1e-5f);  // glTF cameras look down -Z
  EXPECT_NEAR(glm::length(s.camera.up - glm::vec3(0, 1, 0)), 0.0f, 1e-5f);
  // The unit square in xy, turned -45 degrees about x by node 0's quaternion.
  ASSERT_EQ(s.triangleCount(), 2u);
  Bounds3 b = s.bounds();
  EXPECT_NEAR(b.hi.y, std::sqrt(0.5f), 2e-3f);
  EXPECT_NEAR(b.lo.z, -std::sqrt(0.5f), 2e-3f);
  EXPECT_NEAR(b.hi.z, 0.0f, 1e-5f);
}

TEST(GltfReal, PlacementTransformsEverything) {
  Scene s;
  glm::mat4 m = glm::translate(glm::mat4(1.0f), glm::vec3(0, 10, 0)) * glm::scale(glm::mat4(1.0f), glm::vec3(-2.0f));
  appendGltf(test::boxTexturedPath(), m, s);
  Bounds3 b = s.bounds();
  EXPECT_NEAR(b.lo.y, 9.0f, 1e-5f);
  EXPECT_NEAR(b.hi.y, 11.0f, 1e-5f);
  // A mirroring placement keeps normals facing out of the box and triangles wound with them.
  const Mesh& mesh = s.meshes[0];
  glm::vec3 c = b.centre();
  for (size_t t = 0; t < mesh.triangleCount(); ++t) {
    glm::vec3 a = mesh.positions[mesh.indices[3 * t]], p = mesh.positions[mesh.indices[3 * t + 1]],
              q = mesh.positions[mesh.indices[3 * t + 2]];
    glm::vec3 face = glm::cross(p - a, q - a);
    EXPECT_GT(glm::dot(face, a - c), 0.0f);
    EXPECT_GT(glm::dot(mesh.normals[mesh.indices[3 * t]], a - c), 0.0f);
  }
}

}  // namespace
}  // namespace penumbra::scene
