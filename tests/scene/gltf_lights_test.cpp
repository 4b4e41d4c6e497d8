// Tests for bare glTF scenes: KHR_lights_punctual lights, cameras, and the default light.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include <nlohmann/json.hpp>

#include "core/error.h"
#include "scene/load.h"
#include "test_util.h"

namespace penumbra::scene {
namespace {

using json = nlohmann::json;

// A 2 x 2 m floor triangle pair at y = 0 plus the given extra nodes and KHR lights.
std::string writeGltf(const std::string& name, const json& extraNodes, const json& lights, const json& cameras = json::array()) {
  std::vector<float> pos = {-1, 0, 1, 1, 0, 1, 1, 0, -1, -1, 0, -1};
  std::vector<uint16_t> idx = {0, 1, 2, 0, 2, 3};
  json nodes = json::array({{{"mesh", 0}}});
  json roots = json::array({0});
  for (const json& n : extraNodes) {
    roots.push_back(nodes.size());
    nodes.push_back(n);
  }
  json d = {{"asset", {{"version", "2.0"}}},
            {"scene", 0},
            {"scenes", {{{"nodes", roots}}}},
            {"nodes", nodes},
            {"meshes", {{{"primitives", {{{"attributes", {{"POSITION", 0}}}, {"indices", 1}}}}}}},
            {"buffers", {{{"byteLength", 60}, {"uri", test::dataUri(pos, idx)}}}},
            {"bufferViews", {{{"buffer", 0}, {"byteLength", 48}}, {{"buffer", 0}, {"byteOffset", 48}, {"byteLength", 12}}}},
            {"accessors", {{{"bufferView", 0}, {"componentType", 5126}, {"count", 4}, {"type", "VEC3"}},
                           {{"bufferView", 1}, {"componentType", 5123}, {"count", 6}, {"type", "SCALAR"}}}}};
  if (!lights.empty()) d["extensions"] = {{"KHR_lights_punctual", {{"lights", lights}}}};
  if (!cameras.empty()) d["cameras"] = cameras;
  std::string path = (test::tempDir() / name).string();
  std::ofstream(path) << d.dump();
  return path;
}

// Removes the test's generated files.
class GltfLights : public ::testing::Test {
 protected:
  void TearDown() override { std::filesystem::remove_all(test::tempDir()); }
};

json lightNode(int light, const json& trs) {
  json n = trs;
  n["extensions"] = {{"KHR_lights_punctual", {{"light", light}}}};
  return n;
}

TEST_F(GltfLights, PointSpotAndDirectional) {
  json lights = json::array({json{{"type", "point"}, {"color", {1, 0.5, 0.25}}, {"intensity", 40}},
                             json{{"type", "spot"}, {"intensity", 5}, {"spot", json::object()}},
                             json{{"type", "directional"}, {"intensity", 3}}});
  // -90 degrees about x turns the light's -Z to -Y: straight down.
  json down = {{"rotation", {-std::sqrt(0.5), 0, 0, std::sqrt(0.5)}}};
  json nodes = json::array({lightNode(0, {{"translation", {1, 2, 3}}}),
                            lightNode(1, {{"translation", {0, 4, 0}}, {"rotation", down["rotation"]}}),
                            lightNode(2, down)});
  Scene s = loadScene(writeGltf("lights.gltf", nodes, lights));
  ASSERT_EQ(s.lights.size(), 3u);
  EXPECT_EQ(s.lights[0].type, LightType::kPoint);
  EXPECT_EQ(s.lights[0].position, glm::vec3(1, 2, 3));
  EXPECT_EQ(s.lights[0].color, glm::vec3(1, 0.5f, 0.25f));
  EXPECT_EQ(s.lights[0].intensity, 40.0f);
  EXPECT_EQ(s.lights[1].type, LightType::kPoint);  // spot: its cone is dropped
  EXPECT_NEAR(glm::length(s.lights[1].position - glm::vec3(0, 4, 0)), 0.0f, 1e-6f);
  const Light& sun = s.lights[2];
  EXPECT_EQ(sun.type, LightType::kRect);
  EXPECT_NEAR(glm::length(sun.direction - glm::vec3(0, -1, 0)), 0.0f, 1e-5f);
  glm::vec3 c = s.bounds().centre();
  EXPECT_GT(sun.position.y, s.bounds().hi.y);
  // Illuminance 3 lux at the centre, from a light the size of the sun (0.53 degrees).
  EXPECT_NEAR(sun.intensity * unoccludedIrradianceFactor(sun, c, {0, 1, 0}), 3.0f, 1e-3f);
  float angle = 2.0f * std::atan(0.5f * sun.size.x / glm::length(sun.position - c));
  EXPECT_NEAR(degrees(angle), 0.53f, 1e-3f);
  EXPECT_FALSE(s.hasCamera);
}

TEST_F(GltfLights, BadLightsAreRejected) {
  // nlohmann reads a one-element braced list of objects ambiguously: spell the arrays out.
  auto one = [](const json& j) { return json::array({j}); };
  json node = one(lightNode(0, json::object()));
  EXPECT_THROW(loadScene(writeGltf("l1.gltf", one(lightNode(3, json::object())), one({{"type", "point"}}))), InputError);
  EXPECT_THROW(loadScene(writeGltf("l2.gltf", node, one({{"type", "area"}}))), InputError);
  EXPECT_THROW(loadScene(writeGltf("l3.gltf", node, one({{"type", "point"}, {"intensity", -1}}))), InputError);
  EXPECT_THROW(loadScene(writeGltf("l4.gltf", node, one({{"type", "point"}, {"color", {1, 1}}}))), InputError);
}

TEST_F(GltfLights, NoLightGivesTheDefaultRectLight) {
  Scene s = loadScene(writeGltf("nolight.gltf", json::array(), json::array()));
  ASSERT_EQ(s.lights.size(), 1u);
  const Light& l = s.lights[0];
  EXPECT_EQ(l.type, LightType::kRect);
  EXPECT_NEAR(l.position.y, 2.0f, 1e-6f);  // one horizontal extent (2 m) above the floor
  EXPECT_NEAR(l.size.x, 0.5f, 1e-6f);      // a quarter of it
  EXPECT_NEAR(l.intensity * unoccludedIrradianceFactor(l, {0, 0, 0}, {0, 1, 0}), kPi, 1e-4f);
  EXPECT_FALSE(s.hasCamera);
  EXPECT_EQ(s.camera.position, s.framingCamera().position);
}

TEST_F(GltfLights, CameraNodeWorldTransform) {
  json cams = json::array({json{{"type", "orthographic"}, {"orthographic", {{"xmag", 1}, {"ymag", 1}, {"znear", 0.1}, {"zfar", 10}}}},
                           json{{"type", "perspective"}, {"perspective", {{"yfov", 0.5}, {"znear", 0.1}}}}});
  // The orthographic camera comes first and is skipped; the perspective one hangs under a
  // parent translated by (0, 1, 0), itself at (0, 0, 5) turned 90 degrees about y: looking down -X.
  json child = {{"camera", 1}, {"translation", {0, 0, 5}}, {"rotation", {0, std::sqrt(0.5), 0, std::sqrt(0.5)}}};
  json nodes = json::array({json{{"camera", 0}}, json{{"translation", {0, 1, 0}}, {"children", {3}}}, child});
  std::string path = writeGltf("camera.gltf", nodes, json::array(), cams);
  // Node 3 is listed as a root too by writeGltf; drop that so it has one parent.
  std::ifstream in(path);
  json d = json::parse(in);
  in.close();
  d["scenes"][0]["nodes"] = {0, 1, 2};
  std::ofstream(path) << d.dump();
  Scene s = loadScene(path);
  ASSERT_TRUE(s.hasCamera);
  EXPECT_NEAR(s.camera.fovY, 0.5f, 1e-6f);
  EXPECT_NEAR(glm::length(s.camera.position - glm::vec3(0, 1, 5)), 0.0f, 1e-5f);
  glm::vec3 fwd = glm::normalize(s.camera.target - s.camera.position);
  EXPECT_NEAR(glm::length(fwd - glm::vec3(-1, 0, 0)), 0.0f, 1e-5f);
  EXPECT_NEAR(glm::length(s.camera.up - glm::vec3(0, 1, 0)), 0.0f, 1e-5f);
}

}  // namespace
}  // namespace penumbra::scene
