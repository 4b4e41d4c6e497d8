// The std430 structs the engine uploads, as the shaders declare them (shaders/common.glsl);
// tests/render/layout_test.cpp reads every member's offset back from the driver.
#pragma once
#include "core/math.h"

namespace penumbra::render {

// A view from a point on a light (shadow::LightView).
struct LightViewGpu {
  glm::mat4 viewProj;
  glm::mat4 view;
  glm::vec4 params;  // near, far, texelAngle, resolution
  glm::vec4 eye;
};
static_assert(sizeof(LightViewGpu) == 160);

// A light (scene::Light).
struct LightGpu {
  glm::vec4 position;   // w: 0 point, 1 rect, 2 disk
  glm::vec4 direction;  // w: 1 shadowed
  glm::vec4 radiance;   // rgb: colour * intensity; w: 1 where the shadow factor is sampled above the horizon (shade.frag ATT_HORIZON)
  glm::ivec4 outline;   // first vertex, count (a rect's corners only), first hard slot (-1 none), hard slots
  glm::vec4 shade;      // shade pass, PCSS width (metres; 0: no filter), depth tolerance (fraction), disk radius (metres; 0: not a disk)
};
static_assert(sizeof(LightGpu) == 80);

}  // namespace penumbra::render
