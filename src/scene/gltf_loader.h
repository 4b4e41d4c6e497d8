// glTF 2.0 files as penumbra geometry: flattening, materials, textures, lights and cameras.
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
  float intensity = 1.0f;      // point/spot: candela; directional: lux (taken as W units as is)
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

// A bare glTF file as a scene: its geometry, its KHR_lights_punctual lights (spot as a point
// light; directional as a distant rect light, see directionalLight) or else defaultLight(),
// its first perspective camera or else Scene::framingCamera().
Scene loadGltfScene(const std::string& path);

// A square rect light facing down, one horizontal extent H above the top of `bounds`, side
// H / 4, with intensity such that the irradiance on the bounds' floor straight below is pi
// (a white Lambertian floor then has radiance 1).
Light defaultLight(const Bounds3& bounds);

// A directional light (illuminance `lux` along unit `direction`) as a rect light two
// diagonals from the bounds' centre, subtending the sun's 0.53 degrees, with the same
// irradiance at the centre.
Light directionalLight(const Bounds3& bounds, const glm::vec3& direction, const glm::vec3& color, float lux);

}  // namespace penumbra::scene
