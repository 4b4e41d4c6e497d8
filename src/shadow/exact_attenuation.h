// Analytic attenuation for a planar occluder parallel to a rect light: the tests' exact reference.
#pragma once
#include <vector>

#include "scene/light.h"

namespace penumbra::shadow {

// ATT(p) = 1 - area(occluder projected from p onto the light's plane, clipped to the light) /
// area(light): the fraction of a rect light visible from p past one convex planar occluder
// parallel to the light (vertices in any order of winding, world space, metres).
// Conventions: 0 when p is on or behind the light's plane (one-sided emitter); 1 when the
// occluder is not strictly between the light's plane and p. The light must be a rect.
float exactAttenuationParallel(const scene::Light& rectLight, const std::vector<glm::vec3>& occluderQuad,
                               const glm::vec3& p);

}  // namespace penumbra::shadow
