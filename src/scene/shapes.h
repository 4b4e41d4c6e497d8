// Built-in shapes for scenes and tests: planes and boxes as world-space meshes.
#pragma once
#include "scene/scene.h"

namespace penumbra::scene {

// A w x d rectangle in the xz plane at height y = 0, centred at the origin, normal +y,
// transformed by m (normals by its inverse transpose). Two triangles, uvs over [0, 1]^2.
Mesh makePlane(float w, float d, const glm::mat4& m = glm::mat4(1.0f), int material = -1);
// An axis-aligned box of the given full size centred at the origin, transformed by m.
// 12 triangles, flat normals facing out.
Mesh makeBox(const glm::vec3& size, const glm::mat4& m = glm::mat4(1.0f), int material = -1);

}  // namespace penumbra::scene
