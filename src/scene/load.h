// The public entry to scenes: load a scene file (.json) or a bare glTF model (.gltf/.glb).
#pragma once
#include <string>

#include "scene/scene.h"

namespace penumbra::scene {

// Loads `path` by its extension: .json is a scene file (docs/scene-format.md), .gltf/.glb a
// bare glTF 2.0 model given its own lights and camera (or defaults framing it). The result
// is validated: finite world-space geometry in metres, >= 1 triangle, >= 1 light.
// Any problem throws InputError with one line "<path>: <problem>".
Scene loadScene(const std::string& path);

}  // namespace penumbra::scene
