// Tests for the glTF loader on assimp's broken files: each loads repaired or fails cleanly.
#include <gtest/gtest.h>

#include <filesystem>

#include "core/error.h"
#include "scene/load.h"
#include "test_util.h"

namespace penumbra::scene {
namespace {

using test::assimpModel;

// Loads the file in-process (a crash fails the whole test binary) and returns the
// InputError's message, failing the test when it loads or throws anything else.
std::string loadError(const std::string& rel) {
  std::string path = assimpModel(rel);
  try {
    Scene s = loadScene(path);
    ADD_FAILURE() << path << " loaded (" << s.triangleCount() << " triangles), expected an InputError";
  } catch (const InputError& e) {
    std::string what = e.what();
    EXPECT_EQ(what.rfind(path + ": ", 0), 0u) << what;  // "<path>: <problem>"
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return what;
  }
  return "";
}

TEST(GltfBroken, BoxWithInfinitesIsRejected) {
  std::string e = loadError("BoxWithInfinites-glTF-Binary/BoxWithInfinites.glb");
  EXPECT_CONTAINS(e, "POSITION: vertex 0 is not finite");
}

TEST(GltfBroken, IndexOutOfRangeIsRejected) {
  std::string e = loadError("IndexOutOfRange/IndexOutOfRange.gltf");
  EXPECT_CONTAINS(e, "meshes[0].primitives[0].indices: index 255");
  EXPECT_CONTAINS(e, "out of range (24 vertices)");
  e = loadError("IndexOutOfRange/AllIndicesOutOfRange.gltf");
  EXPECT_CONTAINS(e, "out of range (24 vertices)");
}

TEST(GltfBroken, MissingBinIsRejected) {
  std::string e = loadError("MissingBin/BoxTextured.gltf");
  EXPECT_CONTAINS(e, "File not found");
  EXPECT_CONTAINS(e, "BoxTextured0.bin");
}

TEST(GltfBroken, RecursiveNodesIsACycle) {
  std::string e = loadError("RecursiveNodes/RecursiveNodes.gltf");
  EXPECT_CONTAINS(e, "node cycle: nodes[0] is its own ancestor");
}

TEST(GltfBroken, WrongTypesAreRejectedWhereTinygltfWouldDropThem) {
  EXPECT_CONTAINS(loadError("wrongTypes/badArray.gltf"), "meshes[0].primitives: expected an array");
  EXPECT_CONTAINS(loadError("wrongTypes/badExtension.gltf"),
                  "baseColorTexture.extensions.KHR_texture_transform: expected a JSON object");
  std::string e = loadError("wrongTypes/badNumber.gltf");
  EXPECT_CONTAINS(e, "materials[0].normalTexture");
  EXPECT_CONTAINS(loadError("wrongTypes/badObject.gltf"),
                  "materials[0].pbrMetallicRoughness: expected a JSON object");
  EXPECT_CONTAINS(loadError("wrongTypes/badString.gltf"), "scenes[0].name: expected a string");
  EXPECT_CONTAINS(loadError("wrongTypes/badUint.gltf"),
                  "baseColorTexture.index: expected an index (integer >= 0)");
}

TEST(GltfBroken, SceneWrongTypeIsRejected) {
  EXPECT_CONTAINS(loadError("SchemaFailures/sceneWrongType.gltf"), "glTF.scene: expected an index");
}

TEST(GltfBroken, NoRootNodeFilesHaveNothingToDraw) {
  EXPECT_CONTAINS(loadError("TestNoRootNode/NoScene.gltf"), "NoScene.gltf: has no nodes to draw");
  EXPECT_CONTAINS(loadError("TestNoRootNode/SceneWithoutNodes.gltf"), "scenes[0] has no nodes to draw");
}

TEST(GltfBroken, IncorrectVertexArraysRejectsTheTruncatedTriangles) {
  // Mesh 0 (a whole cube) is fine; mesh 1 has 35 vertices for TRIANGLES.
  std::string e = loadError("IncorrectVertexArrays/Cube.gltf");
  EXPECT_CONTAINS(e, "meshes[1].primitives[0]: 35 vertices do not make whole triangles");
}

TEST(GltfBroken, BoxBadNormalsIsRepaired) {
  Scene s = loadScene(assimpModel("BoxBadNormals-glTF-Binary/BoxBadNormals.glb"));
  ASSERT_EQ(s.triangleCount(), 12u);
  const Mesh& m = s.meshes.at(0);
  ASSERT_EQ(m.normals.size(), 24u);
  // A unit cube centred at the origin: every normal, zero or short in the file, is the unit
  // outward normal of its face (the axis of the position's largest |coordinate| per face).
  for (size_t t = 0; t < m.triangleCount(); ++t) {
    glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]],
              c = m.positions[m.indices[3 * t + 2]];
    glm::vec3 face = glm::normalize(glm::cross(b - a, c - a));
    EXPECT_GT(glm::dot(face, a), 0.0f);  // wound outwards
    for (int k = 0; k < 3; ++k) {
      glm::vec3 n = m.normals[m.indices[3 * t + k]];
      EXPECT_NEAR(glm::length(n - face), 0.0f, 1e-5f) << "triangle " << t;
    }
  }
}

TEST(GltfBroken, Issue3269LoadsWithoutTheUnusableTexture) {
  Scene s = loadScene(assimpModel("issue_3269/texcoord_crash.gltf"));
  ASSERT_EQ(s.meshes.size(), 5u);
  EXPECT_EQ(s.triangleCount(), 10u);
  int withUvs = 0;
  for (const Mesh& m : s.meshes) {
    ASSERT_GE(m.material, 0);
    const Material& mat = s.materials[m.material];
    // A textured material always comes with uvs (TopRightMesh has only TEXCOORD_1).
    if (mat.baseColorTexture >= 0) {
      EXPECT_EQ(m.uvs.size(), m.positions.size()) << m.name;
    }
    if (m.name.rfind("TopRightMesh", 0) == 0) {
      EXPECT_TRUE(m.uvs.empty());
      EXPECT_EQ(mat.baseColorTexture, -1);
      EXPECT_NEAR(mat.baseColorFactor.y, 0.08f, 1e-6f);
    }
    withUvs += !m.uvs.empty();
  }
  EXPECT_EQ(withUvs, 3);  // TopLeft, BottomRight, BottomLeft
  ASSERT_EQ(s.textures.size(), 1u);
  EXPECT_EQ(s.textures[0].width, 512);
}

TEST(GltfBroken, NotAFileAndWrongExtension) {
  EXPECT_THROW(loadScene("/nonexistent/model.gltf"), InputError);
  EXPECT_THROW(loadScene(assimpModel("BoxTextured-glTF")), InputError);                      // a folder
  EXPECT_THROW(loadScene(assimpModel("BoxTextured-glTF/CesiumLogoFlat.png")), InputError);  // not a scene
  EXPECT_CONTAINS(loadError("BoxTextured-glTF/BoxTextured0.bin"), "unknown file type");
}

TEST(GltfBroken, GltfOneFilesAreNamedAsSuch) {
  EXPECT_CONTAINS(loadError("../glTF/TwoBoxes/TwoBoxes.gltf"), "penumbra reads glTF 2.0 only");
  EXPECT_CONTAINS(loadError("../glTF/BoxTextured-glTF-Binary/BoxTextured.glb"), "GLB header: version 1");
}

TEST(GltfBroken, EveryAssimpGltfFileLoadsOrFailsCleanly) {
  int loaded = 0, rejected = 0;
  for (const auto& e : std::filesystem::recursive_directory_iterator("/usr/share/assimp/models")) {
    std::string ext = e.path().extension().string();
    if (ext != ".gltf" && ext != ".glb") continue;
    std::string path = e.path().string();
    try {
      Scene s = loadScene(path);
      EXPECT_GT(s.triangleCount(), 0u) << path;
      EXPECT_FALSE(s.lights.empty()) << path;
      for (const Mesh& m : s.meshes)
        for (size_t i = 0; i < m.positions.size(); ++i) {
          ASSERT_TRUE(isFinite(m.positions[i])) << path;
          ASSERT_NEAR(glm::length(m.normals.at(i)), 1.0f, 1e-4f) << path;
        }
      ++loaded;
    } catch (const InputError& err) {
      EXPECT_EQ(std::string(err.what()).rfind(path + ": ", 0), 0u) << err.what();
      ++rejected;
    }
  }
  EXPECT_GE(loaded, 20);  // 25 on Debian bookworm's assimp-testmodels
  EXPECT_GE(rejected, 20);
}

}  // namespace
}  // namespace penumbra::scene
