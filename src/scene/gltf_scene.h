// Bare glTF files as scenes: the file's lights and camera, or defaults that frame it.
#pragma once
#include <string>

#include "scene/scene.h"

namespace penumbra::scene {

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
