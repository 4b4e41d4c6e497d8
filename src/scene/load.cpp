// loadScene: dispatch on the file extension; readInputFile: one place for file errors.
#include "scene/load.h"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "core/error.h"
#include "scene/gltf_scene.h"
#include "scene/scene_file.h"

namespace penumbra::scene {

namespace fs = std::filesystem;

std::string readInputFile(const std::string& path) {
  std::error_code ec;
  fs::file_status st = fs::status(path, ec);
  if (ec || !fs::exists(st)) throw InputError(path + ": no such file");
  if (fs::is_directory(st)) throw InputError(path + ": is a folder, not a file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(path + ": cannot be opened");
  std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) throw InputError(path + ": read error");
  return bytes;
}

Scene loadScene(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".json") return loadSceneFile(path);
  if (ext == ".gltf" || ext == ".glb") return loadGltfScene(path);
  throw InputError(path + ": unknown file type \"" + ext + "\" (expected .json, .gltf or .glb)");
}

}  // namespace penumbra::scene
