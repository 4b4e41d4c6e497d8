// glTF 2.0 files as penumbra geometry: flattening, materials and textures; lights and cameras found.
#pragma once
#include <string>
#include <vector>

#include "scene/scene.h"

namespace penumbra::scene {

// A KHR_lights_punctual light of the drawn scene, in world space (glTF's own units).
struct GltfLight {
  std::string type;            // "point", "spot" or "directional"
  glm::vec3 position{0.0f};    // metres (unused for directional)
  glm::vec3 direction{0.0f, 0.0f, -1.0f};  // unit; where the light shines (spot, directional)
  glm::vec3 color{1.0f};
  float intensity = 1.0f;      // point/spot: candela, directional: lux; used by penumbra as is
};

// What a glTF file holds besides geometry, in world space.
struct GltfExtras {
  std::vector<GltfLight> lights;
  bool hasCamera = false;       // the first perspective camera node in traversal order
  glm::vec3 cameraPosition{0.0f};
  glm::vec3 cameraForward{0.0f, 0.0f, -1.0f};  // unit; glTF cameras look down their -Z
  glm::vec3 cameraUp{0.0f, 1.0f, 0.0f};        // unit, orthogonal to cameraForward
  float cameraFovY = 0.0f;                      // radians
};

// Appends the meshes of the file's drawn scene (its default scene, else scene 0, else every
// root node) to `scene`, each primitive flattened to world space = placement * node
// transforms, with its materials and textures. Throws InputError "<path>: <problem>" for any
// malformed, out-of-range or non-finite data, a node cycle, or a file with no triangles.
GltfExtras appendGltf(const std::string& path, const glm::mat4& placement, Scene& scene);

}  // namespace penumbra::scene
