// loadScene: dispatch on the file extension.
#include "scene/load.h"


#include <algorithm>
#include <filesystem>

#include "core/error.h"
#include "scene/gltf_scene.h"
#include "scene/scene_file.h"

namespace penumbra::scene {

namespace fs = std::filesystem;

Scene loadScene(const std::string& path) {
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return std::tolower(c); });
  if (ext == ".json") return loadSceneFile(path);
  if (ext == ".gltf" || ext == ".glb") return loadGltfScene(path);
  throw InputError(path + ": unknown file type \"" + ext + "\" (expected .json, .gltf or .glb)");
}

}  // namespace penumbra::scene
