// Scene files, format v1 (docs/scene-format.md): strict JSON -> validated Scene.
#pragma once
#include <string>

#include "scene/scene.h"

namespace penumbra::scene {

// Reads and parses the scene file at `path`. Throws InputError "<path>: <where>: <problem>";
// a problem inside a referenced model names the model file and then the scene file.
Scene loadSceneFile(const std::string& path);

// Parses scene-file text as if read from `path`: errors name `path`, and relative model
// paths resolve against its folder.
Scene parseSceneFile(const std::string& text, const std::string& path);

// A model's placement M = T * Rz * Ry * Rx * S: scale, then rotate about world X, world Y,
// world Z (degrees), then translate (metres).
glm::mat4 placementMatrix(const glm::vec3& scale, const glm::vec3& rotationDeg, const glm::vec3& translation);

}  // namespace penumbra::scene
