// Scene-test helpers: paths of assimp's glTF models and the repo's scenes/, EXPECT_CONTAINS.
#pragma once
#include <unistd.h>

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include <gtest/gtest.h>

namespace penumbra::scene::test {

// A file under /usr/share/assimp/models/glTF2 (Debian package assimp-testmodels).
inline std::string assimpModel(const std::string& rel) { return "/usr/share/assimp/models/glTF2/" + rel; }
inline std::string enginePath() { return assimpModel("2CylinderEngine-glTF-Binary/2CylinderEngine.glb"); }
inline std::string boxTexturedPath() { return assimpModel("BoxTextured-glTF/BoxTextured.gltf"); }
inline std::string sceneFile(const std::string& name) { return std::string(PENUMBRA_SOURCE_DIR) + "/scenes/" + name; }

// A fresh folder for the running test's files, unique per process and test, since ctest -j
// runs tests as parallel processes.
inline std::filesystem::path tempDir() {
  const ::testing::TestInfo* t = ::testing::UnitTest::GetInstance()->current_test_info();
  std::filesystem::path dir = std::filesystem::path(::testing::TempDir()) /
                              ("penumbra_" + std::to_string(getpid()) + "_" + t->test_suite_name() + "_" + t->name());
  std::filesystem::create_directories(dir);
  return dir;
}

// Little-endian bytes of `floats` then `shorts` as a base64 data URI, for generated glTF buffers.
inline std::string dataUri(const std::vector<float>& floats, const std::vector<uint16_t>& shorts = {}) {
  std::string bytes(reinterpret_cast<const char*>(floats.data()), floats.size() * 4);
  bytes.append(reinterpret_cast<const char*>(shorts.data()), shorts.size() * 2);
  static const char* k = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  std::string out = "data:application/octet-stream;base64,";
  for (size_t i = 0; i < bytes.size(); i += 3) {
    uint32_t v = uint32_t(uint8_t(bytes[i])) << 16;
    if (i + 1 < bytes.size()) v |= uint32_t(uint8_t(bytes[i + 1])) << 8;
    if (i + 2 < bytes.size()) v |= uint8_t(bytes[i + 2]);
    for (size_t j = 0; j < 4; ++j) out += i + j <= bytes.size() ? k[(v >> (18 - 6 * j)) & 63] : '=';
  }
  return out;
}

}  // namespace penumbra::scene::test

// Expects `haystack` (evaluated once) to contain `needle`, printing it when not.
#define EXPECT_CONTAINS(haystack, needle)                                   \
  do {                                                                      \
    const std::string hay_ = (haystack);                                    \
    EXPECT_NE(hay_.find(needle), std::string::npos) << hay_;                \
  } while (0)
