// Tests that the glTF loader checks every index, range and type: mutated and generated files.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <functional>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "core/image_io.h"
#include "scene/load.h"
#include "test_util.h"

namespace penumbra::scene {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

class GltfValidation : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = test::tempDir();
    for (const char* f : {"BoxTextured0.bin", "CesiumLogoFlat.png"})
      fs::copy_file(test::assimpModel(std::string("BoxTextured-glTF/") + f), dir_ / f, fs::copy_options::overwrite_existing);
    std::ifstream in(test::boxTexturedPath());
    box_ = json::parse(in);
  }
  void TearDown() override { fs::remove_all(dir_); }

  // Writes `doc` next to the box's buffer and image and loads it.
  Scene load(const json& doc) {
    std::string path = (dir_ / "mutated.gltf").string();
    std::ofstream(path) << doc.dump();
    return loadScene(path);
  }
  // The InputError message for BoxTextured mutated by `edit`.
  std::string errorAfter(const std::function<void(json&)>& edit) {
    json doc = box_;
    edit(doc);
    try {
      load(doc);
      ADD_FAILURE() << "loaded: " << doc.dump().substr(0, 400);
    } catch (const InputError& e) {
      std::string what = e.what();
      EXPECT_CONTAINS(what, "mutated.gltf: ");
      return what;
    }
    return "";
  }

  fs::path dir_;
  json box_;
};

// BoxTextured: accessors 0 indices, 1 NORMAL, 2 POSITION, 3 TEXCOORD_0; bufferViews 0 indices,
// 1 normals + positions (stride 12), 2 uvs (stride 8); node 0 -> node 1 -> mesh 0.
TEST_F(GltfValidation, AccessorBufferViewAndBufferRanges) {
  EXPECT_CONTAINS(errorAfter([](json& d) { d["accessors"][2]["count"] = 1000000000; }), "runs past the end of bufferViews[1]");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["accessors"][2]["count"] = 25; }), "runs past the end of bufferViews[1]");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["accessors"][2]["byteOffset"] = 1000000000000LL; }), "runs past the end");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["bufferViews"][1]["byteStride"] = 8; }), "byteStride 8 does not fit 12-byte");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["bufferViews"][1]["byteStride"] = 2; }), "byteStride");  // tinygltf
  EXPECT_CONTAINS(errorAfter([](json& d) { d["bufferViews"][1]["byteLength"] = 100000; }), "runs past the end of buffer 0");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["bufferViews"][2]["byteOffset"] = 700; }), "runs past the end of buffer 0");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["accessors"][2]["bufferView"] = 9; }), "bufferView 9 does not exist");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["bufferViews"][1]["buffer"] = 3; }), "buffer 3 does not exist");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["meshes"][0]["primitives"][0]["attributes"]["POSITION"] = 8; }),
                  "accessor 8 does not exist");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["accessors"][2].erase("bufferView"); }), "has no bufferView");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["accessors"][2]["sparse"] = json::object({{"count", 1}}); }), "sparse");
}

TEST_F(GltfValidation, AccessorTypes) {
  EXPECT_CONTAINS(errorAfter([](json& d) { d["accessors"][2]["componentType"] = 5123; }),
                  "POSITION: accessors[2] has component type UNSIGNED_SHORT, expected FLOAT");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["accessors"][2]["type"] = "VEC2"; }), "has type VEC2, expected VEC3");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["meshes"][0]["primitives"][0]["indices"] = 2; }),
                  "indices: accessors[2] has type VEC3, expected SCALAR");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["accessors"][0]["componentType"] = 5126; }), "expected UNSIGNED_BYTE or UNSIGNED_SHORT or UNSIGNED_INT");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["meshes"][0]["primitives"][0]["attributes"]["NORMAL"] = 3; }),
                  "NORMAL: accessors[3] has type VEC2");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["meshes"][0]["primitives"][0]["attributes"].erase("POSITION"); }),
                  "has no POSITION attribute");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["accessors"][1]["count"] = 12; }), "12 normals for 24 positions");
}

TEST_F(GltfValidation, ObjectIndices) {
  EXPECT_CONTAINS(errorAfter([](json& d) { d["nodes"][1]["mesh"] = 5; }), "nodes[1]: mesh 5 does not exist");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["meshes"][0]["primitives"][0]["material"] = 7; }), "material 7 does not exist");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["materials"][0]["pbrMetallicRoughness"]["baseColorTexture"]["index"] = 3; }),
                  "texture 3 does not exist");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["textures"][0]["sampler"] = 4; }), "sampler 4 does not exist");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["textures"][0]["source"] = 2; }), "image 2 does not exist");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["nodes"][0]["camera"] = 0; }), "camera 0 does not exist");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["scene"] = 3; }), "scene 3 does not exist");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["scenes"][0]["nodes"] = {9}; }), "node 9 does not exist");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["nodes"][1]["children"] = {0}; }), "node cycle");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["nodes"][1]["children"] = {1}; }), "node cycle: nodes[1]");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["scenes"][0]["nodes"] = {-1}; }), "expected an array of indices");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["extensionsRequired"] = {"KHR_draco_mesh_compression"}; }),
                  "requires KHR_draco_mesh_compression, which penumbra does not support");
}

TEST_F(GltfValidation, ModesAndTransforms) {
  EXPECT_CONTAINS(errorAfter([](json& d) { d["meshes"][0]["primitives"][0]["mode"] = 1; }), "has no triangles to draw");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["meshes"][0]["primitives"][0]["mode"] = 9; }), "unknown mode 9");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["nodes"][0]["matrix"][0] = 1e39; }), "not finite once transformed");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["nodes"][1]["rotation"] = {0, 0, 0, 0}; }), "not a unit quaternion");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["nodes"][0]["translation"] = {0, 0, 0}; }), "has both matrix and");
  EXPECT_CONTAINS(errorAfter([](json& d) { d["nodes"][0]["matrix"] = {1, 0, 0}; }), "expected an array of 16 numbers");
}

TEST_F(GltfValidation, RepairsAndConversions) {
  // No scenes: every root node is drawn (node 1 is node 0's child, so drawn once).
  json d = box_;
  d.erase("scenes");
  d.erase("scene");
  EXPECT_EQ(load(d).triangleCount(), 12u);
  // A zero scale collapses the box but stays finite, with unit normals.
  d = box_;
  d["nodes"][1]["scale"] = {0, 0, 0};
  Scene s = load(d);
  for (const glm::vec3& n : s.meshes.at(0).normals) EXPECT_NEAR(glm::length(n), 1.0f, 1e-5f);
  // Without NORMAL: flat normals, one vertex per corner, each the face's outward normal.
  d = box_;
  d["meshes"][0]["primitives"][0]["attributes"].erase("NORMAL");
  s = load(d);
  const Mesh& m = s.meshes.at(0);
  ASSERT_EQ(m.positions.size(), 36u);
  ASSERT_EQ(m.uvs.size(), 36u);
  for (size_t t = 0; t < 12; ++t) {
    glm::vec3 a = m.positions[3 * t], b = m.positions[3 * t + 1], c = m.positions[3 * t + 2];
    glm::vec3 face = glm::normalize(glm::cross(b - a, c - a));
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(glm::length(m.normals[3 * t + k] - face), 0.0f, 1e-6f);
  }
  // A material with a texture but a primitive without TEXCOORD_0: drawn untextured.
  d = box_;
  d["meshes"][0]["primitives"][0]["attributes"].erase("TEXCOORD_0");
  s = load(d);
  EXPECT_EQ(s.materials.at(s.meshes.at(0).material).baseColorTexture, -1);
  EXPECT_TRUE(s.textures.empty());
}

TEST_F(GltfValidation, DoubleSidedFollowsTheMaterialAndDefaultsToOneSide) {
  // glTF: a material is single-sided unless doubleSided is true; so is the default material.
  EXPECT_FALSE(load(box_).meshes.at(0).doubleSided);
  json two = box_;
  two["materials"][0]["doubleSided"] = true;
  EXPECT_TRUE(load(two).meshes.at(0).doubleSided);
  json one = box_;
  one["materials"][0]["doubleSided"] = false;
  EXPECT_FALSE(load(one).meshes.at(0).doubleSided);
  json none = box_;
  none["meshes"][0]["primitives"][0].erase("material");
  EXPECT_FALSE(load(none).meshes.at(0).doubleSided);
  EXPECT_CONTAINS(errorAfter([](json& d) { d["materials"][0]["doubleSided"] = 1; }), "doubleSided");
}

TEST_F(GltfValidation, SixteenBitGreyTextureBecomesRgba8) {
  Image grey(2, 2, {"Y"});
  const float v[4] = {0.0f, 0.25f, 0.5f, 1.0f};
  for (int i = 0; i < 4; ++i) grey.at(i % 2, i / 2, 0) = v[i];
  writePng((dir_ / "grey16.png").string(), grey, PngEncoding::kLinearGrey);
  json d = box_;
  d["images"][0]["uri"] = "grey16.png";
  Scene s = load(d);
  ASSERT_EQ(s.textures.size(), 1u);
  const Texture& t = s.textures[0];
  ASSERT_EQ(t.width, 2);
  ASSERT_EQ(t.rgba.size(), 16u);
  for (int i = 0; i < 4; ++i) {
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(t.rgba[4 * i + c], v[i] * 255.0f, 0.51f) << i;
    EXPECT_EQ(t.rgba[4 * i + 3], 255);
  }
}

// A generated glTF whose nodes are given; its one mesh has no primitives (nothing is read).
std::string nodesOnly(const json& nodes) {
  json d = {{"asset", {{"version", "2.0"}}}, {"scenes", {{{"nodes", {0}}}}}, {"nodes", nodes}};
  return d.dump();
}

TEST_F(GltfValidation, HierarchiesThatWouldHangOrOverflowTheStack) {
  json chain = json::array();
  for (int i = 0; i < 5000; ++i) chain.push_back(i + 1 < 5000 ? json{{"children", {i + 1}}} : json::object());
  std::string path = (dir_ / "deep.gltf").string();
  std::ofstream(path) << nodesOnly(chain);
  try {
    loadScene(path);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_CONTAINS(std::string(e.what()), "node hierarchy deeper than 1000");
  }
  // 40 levels, each node's two children the same next node: 2^40 paths, no cycle.
  json dag = json::array();
  for (int i = 0; i < 40; ++i) dag.push_back(json{{"children", {i + 1, i + 1}}});
  dag.push_back(json::object());
  path = (dir_ / "dag.gltf").string();
  std::ofstream(path) << nodesOnly(dag);
  try {
    loadScene(path);
    ADD_FAILURE();
  } catch (const InputError& e) {
    EXPECT_CONTAINS(std::string(e.what()), "more than 1000000 node instances");
  }
}

// One primitive over the 4 corners of a unit square in xz, vertex 3 raised by `extra`, with
// the given mode and uint16 indices (none: unindexed).
Scene square(const fs::path& dir, int mode, const std::vector<uint16_t>& indices, float extra = 0.0f) {
  std::vector<float> pos = {0, 0, 0, 1, 0, 0, 0, 0, -1, 1, extra, -1};
  json d = {{"asset", {{"version", "2.0"}}},
            {"scenes", {{{"nodes", {0}}}}},
            {"nodes", {{{"mesh", 0}}}},
            {"buffers", {{{"byteLength", 48 + 2 * indices.size()}, {"uri", test::dataUri(pos, indices)}}}},
            {"bufferViews", {{{"buffer", 0}, {"byteLength", 48}}}},
            {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}}}}};
  json prim = {{"attributes", {{"POSITION", 0}}}, {"mode", mode}};
  if (!indices.empty()) {
    d["bufferViews"].push_back({{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 2 * indices.size()}});
    d["accessors"].push_back({{"bufferView", 1}, {"componentType", 5123}, {"count", indices.size()}, {"type", "SCALAR"}});
    prim["indices"] = 1;
  }
  d["meshes"] = {{{"primitives", {prim}}}};
  std::string path = (dir / "square.gltf").string();
  std::ofstream(path) << d.dump();
  return loadScene(path);
}

TEST_F(GltfValidation, StripsAndFansBecomeTriangles) {
  // Vertices 0 (0,0,0), 1 (1,0,0), 2 (0,0,-1), 3 (1,0,-1): the strips 0 1 2 3 and 1 3 0 2 and
  // the fan 0 1 3 2 cover the square; every triangle must face +y.
  for (auto [mode, idx] : {std::pair<int, std::vector<uint16_t>>{5, {1, 3, 0, 2}}, {5, {}}, {6, {0, 1, 3, 2}}}) {
    Scene s = square(dir_, mode, idx);
    const Mesh& m = s.meshes.at(0);
    ASSERT_EQ(m.triangleCount(), 2u) << "mode " << mode;
    float area = 0.0f;
    for (size_t t = 0; t < 2; ++t) {
      glm::vec3 a = m.positions[m.indices[3 * t]], b = m.positions[m.indices[3 * t + 1]], c = m.positions[m.indices[3 * t + 2]];
      glm::vec3 n = glm::cross(b - a, c - a);
      area += 0.5f * glm::length(n);
      EXPECT_GT(n.y, 0.0f) << "mode " << mode << " triangle " << t;
    }
    EXPECT_NEAR(area, 1.0f, 1e-6f);
  }
  EXPECT_THROW(square(dir_, 4, {0, 1, 9}), InputError);  // index past the 4 vertices
  EXPECT_THROW(square(dir_, 4, {0, 1, 2}, std::nanf("")), InputError);  // NaN in an unused vertex
}

}  // namespace
}  // namespace penumbra::scene
