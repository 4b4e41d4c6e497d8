// Tests for scene files: each bad case's message, placement maths, paths, lights, camera.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "core/error.h"
#include "scene/load.h"
#include "scene/scene_file.h"
#include "test_util.h"

namespace penumbra::scene {
namespace {

namespace fs = std::filesystem;

const char* kLight = R"({"type": "rect", "position": [0, 3, 0], "direction": [0, -1, 0], "up": [0, 0, -1], "size": [1, 1]})";
const char* kBox = R"({"shape": "box", "size": [1, 1, 1]})";

// A scene file with the given models and lights arrays (JSON text) and extra top-level keys.
std::string sceneText(const std::string& models, const std::string& lights = std::string("[") + kLight + "]",
                      const std::string& extra = "") {
  return "{\"models\": " + models + ", \"lights\": " + lights + extra + "}";
}

const std::string kPath = "dir/scene.json";

// The InputError message parseSceneFile gives for `text`, or "" (and a failure) when it loads.
std::string errorOf(const std::string& text, const std::string& prefix = kPath) {
  try {
    parseSceneFile(text, kPath);
    ADD_FAILURE() << "loaded: " << text;
  } catch (const InputError& e) {
    std::string what = e.what();
    EXPECT_EQ(what.rfind(prefix + ": ", 0), 0u) << what;
    EXPECT_EQ(what.find('\n'), std::string::npos) << what;
    return what;
  }
  return "";
}

std::string lightError(const std::string& light) { return errorOf(sceneText(std::string("[") + kBox + "]", "[" + light + "]")); }

TEST(SceneFileBad, MissingModels) {
  EXPECT_EQ(errorOf(std::string("{\"lights\": [") + kLight + "]}"), kPath + ": missing required key \"models\"");
}
TEST(SceneFileBad, EmptyModels) { EXPECT_EQ(errorOf(sceneText("[]")), kPath + ": models: must have at least one entry"); }
TEST(SceneFileBad, MissingOrEmptyLights) {
  EXPECT_EQ(errorOf(std::string("{\"models\": [") + kBox + "]}"), kPath + ": missing required key \"lights\"");
  EXPECT_EQ(errorOf(sceneText(std::string("[") + kBox + "]", "[]")), kPath + ": lights: must have at least one entry");
}
// The shade pass holds every light in a uniform block (shaders/bindings.h MAX_LIGHTS): one more
// is refused when the scene loads, with the count; the limit itself loads.
TEST(SceneFileBad, MoreLightsThanTheShadePassHolds) {
  auto lights = [](size_t n) {
    std::string a = "[";
    for (size_t i = 0; i < n; ++i) a += (i ? ", " : "") + std::string(kLight);
    return a + "]";
  };
  EXPECT_EQ(errorOf(sceneText(std::string("[") + kBox + "]", lights(kMaxLights + 1))),
            kPath + ": " + std::to_string(kMaxLights + 1) + " lights: at most " + std::to_string(kMaxLights) +
                " are supported");
  EXPECT_EQ(parseSceneFile(sceneText(std::string("[") + kBox + "]", lights(kMaxLights)), kPath).lights.size(), kMaxLights);
}
TEST(SceneFileBad, MisspelledKey) {
  EXPECT_EQ(errorOf(sceneText(R"([{"shape": "box", "size": [1, 1, 1], "tranlsation": [0, 1, 0]}])")),
            kPath + ": models[0]: unknown key \"tranlsation\"");
  EXPECT_EQ(errorOf(sceneText(std::string("[") + kBox + "]", std::string("[") + kLight + "]", ", \"ambeint\": [0, 0, 0]")),
            kPath + ": unknown key \"ambeint\"");
  EXPECT_CONTAINS(lightError(R"({"type": "rect", "position": [0, 3, 0], "direction": [0, -1, 0], "up": [0, 0, 1], "size": [1, 1], "radius": 1})"),
                  "lights[0]: key \"radius\" does not apply to a rect light");
  EXPECT_CONTAINS(errorOf(sceneText(R"([{"path": "a.gltf", "color": [1, 0, 0]}])")),
                  "models[0]: key \"color\" does not apply to a glTF model");
}
TEST(SceneFileBad, WrongType) {
  EXPECT_EQ(lightError(R"({"type": "point", "position": [0, 3, 0], "intensity": "bright"})"),
            kPath + ": lights[0].intensity: expected a number, got string");
  EXPECT_CONTAINS(errorOf(sceneText("{}")), "models: expected an array, got object");
  EXPECT_CONTAINS(errorOf(sceneText(R"([{"shape": "box", "size": [1, "1", 1]}])")), "models[0].size[1]: expected a number");
  EXPECT_CONTAINS(lightError(R"({"type": "point", "position": [0, 3]})"), "lights[0].position: expected an array of 3 numbers");
  EXPECT_CONTAINS(lightError(R"({"type": "point", "position": [0, 3, 0], "shadows": 1})"), "shadows: expected true or false");
  EXPECT_CONTAINS(errorOf("[1, 2]"), "the top level must be a JSON object");
}
TEST(SceneFileBad, HugeNumberIsNotFinite) {
  std::string e = errorOf(sceneText(R"([{"shape": "box", "size": [1, 1e999, 1]}])"));
  EXPECT_CONTAINS(e, "invalid JSON: line 1, column 42: number overflow parsing '1e999'");
  // Finite in JSON and double, but not in float.
  EXPECT_CONTAINS(errorOf(sceneText(R"([{"shape": "box", "size": [1, 1e300, 1]}])")), "models[0].size[1]: must be a finite number");
}
TEST(SceneFileBad, ZeroOrNegativeSize) {
  const char* rect0 = R"({"type": "rect", "position": [0, 3, 0], "direction": [0, -1, 0], "up": [0, 0, -1], "size": [0, 0]})";
  EXPECT_EQ(lightError(rect0), kPath + ": lights[0].size: must be positive, got [0, 0]");
  EXPECT_CONTAINS(lightError(R"({"type": "disk", "position": [0, 3, 0], "direction": [0, -1, 0], "radius": -0.5})"),
                  "lights[0].radius: must be positive");
  EXPECT_CONTAINS(errorOf(sceneText(R"([{"shape": "plane", "size": [-1, 1]}])")), "models[0].size: must be positive");
  EXPECT_CONTAINS(errorOf(sceneText(R"([{"shape": "box", "size": [1, 1, 1], "scale": 0}])")), "models[0].scale: must be non-zero");
}
TEST(SceneFileBad, ZeroDirection) {
  EXPECT_EQ(lightError(R"({"type": "disk", "position": [0, 3, 0], "direction": [0, 0, 0], "radius": 0.5})"),
            kPath + ": lights[0].direction: must be non-zero");
}
TEST(SceneFileBad, UpParallelToDirection) {
  EXPECT_EQ(lightError(R"({"type": "rect", "position": [0, 3, 0], "direction": [0, -1, 0], "up": [0, 2, 0], "size": [1, 1]})"),
            kPath + ": lights[0].up: must not be parallel to direction");
}
TEST(SceneFileBad, CameraAtTarget) {
  std::string models = std::string("[") + kBox + "]", lights = std::string("[") + kLight + "]";
  EXPECT_EQ(errorOf(sceneText(models, lights, R"(, "camera": {"position": [1, 2, 3], "target": [1, 2, 3]})")),
            kPath + ": camera: position equals target");
  EXPECT_CONTAINS(errorOf(sceneText(models, lights, R"(, "camera": {"position": [0, 5, 0], "target": [0, 0, 0]})")),
                  "camera.up: is parallel to the view direction");
  EXPECT_CONTAINS(errorOf(sceneText(models, lights, R"(, "camera": {"position": [0, 0, 5], "target": [0, 0, 0], "fov_y_deg": 180})")),
                  "camera.fov_y_deg: must be in (0, 180) degrees");
}
TEST(SceneFileBad, MalformedJson) {
  EXPECT_CONTAINS(errorOf("{\n  \"models\": [\n    {\"shape\": \"box\",}\n  ]\n}"), "invalid JSON: parse error at line 3, column 21");
  EXPECT_CONTAINS(errorOf(""), "invalid JSON");
}
TEST(SceneFileBad, MissingModelFile) {
  std::string e = errorOf(sceneText(R"([{"path": "nothere.gltf"}])"), "dir/nothere.gltf");
  EXPECT_EQ(e, "dir/nothere.gltf: no such file (models[0] of dir/scene.json)");
}
TEST(SceneFileBad, ModelThatIsNotGltf) {
  std::string png = test::assimpModel("BoxTextured-glTF/CesiumLogoFlat.png");
  EXPECT_CONTAINS(errorOf(sceneText("[{\"path\": \"" + png + "\"}]"), png), "not a glTF file");
}
TEST(SceneFileBad, BothMatrixAndScale) {
  std::string e = errorOf(sceneText(R"([{"shape": "box", "size": [1, 1, 1], "scale": 2, "matrix": [1,0,0,0, 0,1,0,0, 0,0,1,0, 0,0,0,1]}])"));
  EXPECT_CONTAINS(e, "models[0]: has both \"matrix\" and \"scale\"");
}
TEST(SceneFileBad, ShapesAndTypes) {
  EXPECT_CONTAINS(errorOf(sceneText(R"([{"shape": "sphere", "size": [1, 1, 1]}])")), "unknown shape \"sphere\"");
  EXPECT_CONTAINS(errorOf(sceneText(R"([{"size": [1, 1, 1]}])")), "needs \"path\"");
  EXPECT_CONTAINS(errorOf(sceneText(R"([{"shape": "box", "size": [1, 1, 1], "color": [2, 0, 0]}])")), "must be in [0, 1]");
  EXPECT_CONTAINS(lightError(R"({"type": "spot", "position": [0, 3, 0]})"), "unknown light type \"spot\"");
  EXPECT_CONTAINS(errorOf(sceneText(R"([{"shape": "box", "size": [1, 1, 1], "matrix": [1,0,0,5, 0,1,0,6, 0,0,1,7, 0,0,0,1]}])")),
                  "must be affine");  // a row-major translation
}
TEST(SceneFileBad, BrokenModelNamesModelAndSceneFile) {
  std::string model = test::assimpModel("RecursiveNodes/RecursiveNodes.gltf");
  std::string e = errorOf(sceneText("[{\"path\": \"" + model + "\"}]"), model);
  EXPECT_EQ(e.rfind(model + ": node cycle", 0), 0u) << e;
  EXPECT_CONTAINS(e, "(models[0] of dir/scene.json)");
}

// Loads a one-model scene and returns its mesh positions.
std::vector<glm::vec3> placedBox(const std::string& placement, const std::string& size = "[2, 2, 2]") {
  Scene s = parseSceneFile(sceneText("[{\"shape\": \"box\", \"size\": " + size + placement + "}]"), kPath);
  EXPECT_EQ(s.meshes.size(), 1u);
  return s.meshes.at(0).positions;
}

bool contains(const std::vector<glm::vec3>& ps, glm::vec3 q) {
  for (const glm::vec3& p : ps)
    if (glm::length(p - q) < 1e-4f) return true;
  return false;
}

TEST(SceneFileGood, PlacementIsTRzRyRxS) {
  auto ps = placedBox(R"(, "scale": [1, 2, 3], "rotation_deg": [90, 90, 0], "translation": [10, 20, 30])");
  // By hand: (1,1,1) -S-> (1,2,3) -Rx90-> (1,-3,2) -Ry90-> (2,-3,-1) -T-> (12,17,29);
  // (-1,-1,-1) -> (-1,-2,-3) -> (-1,3,-2) -> (-2,3,1) -> (8,23,31).
  EXPECT_TRUE(contains(ps, {12, 17, 29}));
  EXPECT_TRUE(contains(ps, {8, 23, 31}));
  // Rotating about Y first would give (1,1,1) -> (3,2,-1) -> (3,1,2) -> (13,21,32).
  EXPECT_FALSE(contains(ps, {13, 21, 32}));
  // Rz last: (1,0,0) of a unit box corner direction turned by Rz(90) -> (0,1,0).
  auto pz = placedBox(R"(, "scale": [2, 1, 1], "rotation_deg": [0, 0, 90])");
  EXPECT_TRUE(contains(pz, {-1, 2, 1}));  // (1,1,1) -S-> (2,1,1) -Rz90-> (-1,2,1)
}
TEST(SceneFileGood, ScaleAsOneNumber) {
  auto ps = placedBox(R"(, "scale": 2.5)", "[1, 1, 1]");
  EXPECT_TRUE(contains(ps, {1.25f, 1.25f, 1.25f}));
  EXPECT_TRUE(contains(ps, {-1.25f, -1.25f, -1.25f}));
}
TEST(SceneFileGood, MatrixIsColumnMajor) {
  auto ps = placedBox(R"(, "matrix": [0,1,0,0, -1,0,0,0, 0,0,1,0, 5,6,7,1])", "[2, 2, 2]");
  // Columns: x -> (0,1,0), y -> (-1,0,0), z -> z, translation (5,6,7): (1,1,1) -> (4,7,8).
  EXPECT_TRUE(contains(ps, {4, 7, 8}));
  EXPECT_TRUE(contains(ps, {6, 5, 6}));  // (-1,-1,-1)
}
TEST(SceneFileGood, RelativePathsResolveAgainstTheSceneFolder) {
  fs::path dir = test::tempDir();
  fs::create_directories(dir / "models");
  for (const char* f : {"BoxTextured.gltf", "BoxTextured0.bin", "CesiumLogoFlat.png"})
    fs::copy_file(test::assimpModel(std::string("BoxTextured-glTF/") + f), dir / "models" / f,
                  fs::copy_options::overwrite_existing);
  std::ofstream(dir / "scene.json") << sceneText(R"([{"path": "models/BoxTextured.gltf", "translation": [0, 0.5, 0]}])");
  struct Cwd {  // run from "/", not the scene's folder, and come back even on a throw
    fs::path old = fs::current_path();
    Cwd() { fs::current_path("/"); }
    ~Cwd() { fs::current_path(old); }
  };
  Scene s = [&] {
    Cwd cwd;
    return loadScene((dir / "scene.json").string());
  }();
  EXPECT_EQ(s.triangleCount(), 12u);
  EXPECT_NEAR(s.bounds().lo.y, 0.0f, 1e-5f);
  EXPECT_EQ(s.textures.size(), 1u);
  fs::remove_all(dir);
}
TEST(SceneFileGood, LightsDefaultsAndOrthonormalization) {
  Scene s = parseSceneFile(sceneText(std::string("[") + kBox + "]",
      R"([{"type": "rect", "position": [0, 3, 0], "direction": [0, -2, 0], "up": [0, 1, -1], "size": [1, 2]},
          {"type": "disk", "position": [1, 2, 3], "direction": [0, 0, 5], "radius": 0.25, "color": [1, 0.5, 0], "intensity": 7, "shadows": false},
          {"type": "point", "position": [4, 5, 6]}])"),
      kPath);
  ASSERT_EQ(s.lights.size(), 3u);
  const Light& r = s.lights[0];
  EXPECT_EQ(r.type, LightType::kRect);
  EXPECT_NEAR(glm::length(r.direction - glm::vec3(0, -1, 0)), 0.0f, 1e-6f);
  EXPECT_NEAR(glm::length(r.up - glm::vec3(0, 0, -1)), 0.0f, 1e-6f);
  EXPECT_EQ(r.color, glm::vec3(1.0f));
  EXPECT_EQ(r.intensity, 1.0f);
  EXPECT_TRUE(r.shadows);
  const Light& d = s.lights[1];
  EXPECT_EQ(d.type, LightType::kDisk);
  EXPECT_NEAR(glm::dot(d.up, d.direction), 0.0f, 1e-6f);  // chosen automatically, facing +z
  EXPECT_EQ(d.radius, 0.25f);
  EXPECT_EQ(d.intensity, 7.0f);
  EXPECT_FALSE(d.shadows);
  EXPECT_EQ(s.lights[2].type, LightType::kPoint);
  EXPECT_EQ(s.lights[2].position, glm::vec3(4, 5, 6));
}
TEST(SceneFileGood, CameraAmbientAndDefaults) {
  std::string models = std::string("[") + kBox + "]", lights = std::string("[") + kLight + "]";
  Scene s = parseSceneFile(sceneText(models, lights,
      R"(, "camera": {"position": [2, 2, 2], "target": [0, 0.5, 0], "up": [0, 3, 0], "fov_y_deg": 60}, "ambient": [0.1, 0.2, 0.3])"), kPath);
  EXPECT_TRUE(s.hasCamera);
  EXPECT_NEAR(s.camera.fovY, kPi / 3.0f, 1e-6f);
  EXPECT_EQ(s.camera.up, glm::vec3(0, 1, 0));
  EXPECT_EQ(s.ambient, glm::vec3(0.1f, 0.2f, 0.3f));
  EXPECT_EQ(s.path, kPath);
  Scene t = parseSceneFile(sceneText(models, lights), kPath);
  EXPECT_FALSE(t.hasCamera);
  EXPECT_EQ(t.camera.position, t.framingCamera().position);
  EXPECT_EQ(t.ambient, glm::vec3(0.0f));
}
TEST(SceneFileGood, ShapeColourBecomesAMaterial) {
  Scene s = parseSceneFile(sceneText(R"([{"shape": "plane", "size": [6, 4], "color": [0.5, 0.25, 1]}, {"shape": "box", "size": [1, 1, 1]}])"), kPath);
  ASSERT_EQ(s.meshes.size(), 2u);
  ASSERT_EQ(s.meshes[0].material, 0);
  EXPECT_EQ(s.materials[0].baseColorFactor, glm::vec4(0.5f, 0.25f, 1.0f, 1.0f));
  EXPECT_EQ(s.meshes[1].material, -1);
  EXPECT_NEAR(s.bounds().extent().x, 6.0f, 1e-6f);
}

}  // namespace
}  // namespace penumbra::scene

namespace penumbra::scene {
namespace {

// Values past the documented limits (kMaxCoordinate, kMaxRadiance) are refused at load, each
// naming the value; values just inside load.
TEST(SceneFileLimits, PositionsSizesAndEmissionBeyondTheLimits) {
  EXPECT_CONTAINS(lightError(R"({"type": "point", "position": [0, 1e20, 0]})"),
                  "lights[0].position is [0, 1e+20, 0], beyond the 1e+12 m limit on coordinates");
  EXPECT_CONTAINS(lightError(R"({"type": "rect", "position": [0, 3, 0], "direction": [0, -1, 0], "up": [0, 0, -1], "size": [1e19, 1]})"),
                  "lights[0].size[0] is 1e+19, beyond the 1e+12 m limit on sizes");
  EXPECT_CONTAINS(lightError(R"({"type": "disk", "position": [0, 3, 0], "direction": [0, -1, 0], "radius": 2e12})"),
                  "lights[0].radius is 2e+12");
  EXPECT_CONTAINS(lightError(R"({"type": "point", "position": [0, 3, 0], "color": [1e20, 1, 1], "intensity": 1e20})"),
                  "lights[0]: color * intensity = 1e+40 overflows");
  EXPECT_CONTAINS(errorOf(sceneText(R"([{"shape": "box", "size": [1, 1, 1], "translation": [3e38, 3e38, 0]}])")),
                  "beyond the 1e+12 m limit on coordinates");
  EXPECT_CONTAINS(errorOf(sceneText(std::string("[") + kBox + "]", std::string("[") + kLight + "]",
                                    R"(, "camera": {"position": [1e20, 1e20, 1e20], "target": [-7e19, 0, 0]})")),
                  "camera.position is [1e+20, 1e+20, 1e+20], beyond");
  EXPECT_CONTAINS(errorOf(sceneText(std::string("[") + kBox + "]", std::string("[") + kLight + "]",
                                    R"(, "ambient": [1e31, 0, 0])")),
                  "ambient");
  EXPECT_NO_THROW(parseSceneFile(sceneText(R"([{"shape": "box", "size": [1, 1, 1], "translation": [9e11, 0, 0]}])",
                                           R"([{"type": "point", "position": [0, 9e11, 0], "intensity": 1e29}])"),
                                 kPath));
}

TEST(SceneFileLimits, DeepNestingIsRefusedBeforeParsing) {
  EXPECT_CONTAINS(errorOf("{\"models\": " + std::string(100000, '[') + std::string(100000, ']') + "}"),
                  "JSON nested deeper than 256 levels (line 1, column 267)");
}

}  // namespace
}  // namespace penumbra::scene

namespace penumbra::scene {
namespace {

// A scene 20 km out: stored relative to a local origin (its camera target rounded to metres),
// subtracted in double, so local positions carry float's precision near the scene.
TEST(SceneFileOrigin, FarScenesAreStoredRelativeToALocalOrigin) {
  const std::string far = R"({"models": [{"shape": "box", "size": [1, 1, 1], "translation": [20000.25, 0.5, -19999.625]}],
    "lights": [{"type": "rect", "position": [20000.9, 3, -19999.6], "direction": [0, -1, 0], "up": [0, 0, -1], "size": [1, 1]}],
    "camera": {"position": [19998.0, 3.0, -19996.0], "target": [20000.4, 0.2, -19999.7]}})";
  Scene s = parseSceneFile(far, kPath);
  EXPECT_EQ(s.origin, glm::dvec3(20000.0, 0.0, -20000.0));
  // world = local + origin, and the local values are what double arithmetic gives, rounded
  // once to float (world coordinates in float would be 2 mm apart here).
  EXPECT_EQ(s.lights[0].position, glm::vec3(glm::dvec3(20000.9, 3, -19999.6) - s.origin));
  EXPECT_EQ(s.camera.target, glm::vec3(glm::dvec3(20000.4, 0.2, -19999.7) - s.origin));
  Bounds3 b;
  for (const glm::vec3& p : s.meshes[0].positions) b.extend(p);
  EXPECT_FLOAT_EQ(b.lo.x, -0.25f);
  EXPECT_FLOAT_EQ(b.hi.z, 0.875f);
  // Without a camera the first light anchors the scene; a matrix's translation is made local.
  Scene m = parseSceneFile(R"({"models": [{"shape": "box", "size": [1, 1, 1], "matrix":
    [1,0,0,0, 0,1,0,0, 0,0,1,0, 5000.5,0,0,1]}], "lights": [{"type": "point", "position": [5001, 2, 0]}]})", kPath);
  EXPECT_EQ(m.origin, glm::dvec3(5001.0, 2.0, 0.0));
  Bounds3 mb;
  for (const glm::vec3& p : m.meshes[0].positions) mb.extend(p);
  EXPECT_FLOAT_EQ(mb.centre().x, -0.5f);
  EXPECT_FLOAT_EQ(mb.centre().y, -2.0f);
}

TEST(SceneFileOrigin, ScenesNearTheOriginKeepWorldCoordinates) {
  Scene s = parseSceneFile(sceneText(std::string("[") + kBox + "]"), kPath);
  EXPECT_EQ(s.origin, glm::dvec3(0.0));
  EXPECT_EQ(s.lights[0].position, glm::vec3(0, 3, 0));
  // 999 m out is still near (float keeps 0.06 mm there).
  Scene n = parseSceneFile(R"({"models": [{"shape": "box", "size": [1, 1, 1], "translation": [999, 0, 0]}],
    "lights": [{"type": "point", "position": [999, 2, 0]}]})", kPath);
  EXPECT_EQ(n.origin, glm::dvec3(0.0));
  EXPECT_EQ(n.lights[0].position, glm::vec3(999, 2, 0));
}

}  // namespace
}  // namespace penumbra::scene

namespace penumbra::scene {
// A light's "shadow_mode": each name, the default, and an unknown one refused by name.
TEST(SceneFileLights, ShadowModeIsReadAndCheckedPerLight) {
  const std::string light = R"({"type": "point", "position": [0, 3, 0])";
  EXPECT_EQ(parseSceneFile(sceneText(std::string("[") + kBox + "]", "[" + light + "}]"), kPath).lights[0].shadowMode,
            ShadowMode::kAuto);
  for (const char* m : {"auto", "soft", "hard", "off"}) {
    Scene s = parseSceneFile(sceneText(std::string("[") + kBox + "]", "[" + light + ", \"shadow_mode\": \"" + m + "\"}]"), kPath);
    EXPECT_STREQ(shadowModeName(s.lights[0].shadowMode), m);
  }
  EXPECT_CONTAINS(lightError(light + R"(, "shadow_mode": "blurry"})"),
                  "lights[0].shadow_mode: unknown mode \"blurry\" (expected auto, soft, hard or off)");
}
}  // namespace penumbra::scene

namespace penumbra::scene {
namespace {

TEST(SceneFile, DoubleSidedOverridesTheModelsDefault) {
  // Shapes are double-sided, a glTF model follows its materials (BoxTextured's: one side), and
  // "double_sided" sets every mesh of its model.
  const std::string box = test::boxTexturedPath();
  const Scene s = parseSceneFile(sceneText(std::string("[") + kBox + R"(, {"shape": "plane", "size": [1, 1], "double_sided": false},
      {"path": ")" + box + R"("}, {"path": ")" + box + R"(", "double_sided": true}])"), kPath);
  ASSERT_EQ(s.meshes.size(), 4u);
  EXPECT_TRUE(s.meshes[0].doubleSided);
  EXPECT_FALSE(s.meshes[1].doubleSided);
  EXPECT_FALSE(s.meshes[2].doubleSided);
  EXPECT_TRUE(s.meshes[3].doubleSided);
  EXPECT_EQ(errorOf(sceneText(R"([{"shape": "box", "size": [1, 1, 1], "double_sided": 1}])")),
            kPath + ": models[0].double_sided: expected true or false, got number");
}

}  // namespace
}  // namespace penumbra::scene
