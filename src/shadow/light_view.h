// Views from points on a light: frustum fitting for shadow maps, LAM layers and depth images.
#pragma once
#include <vector>

#include "core/math.h"
#include "scene/light.h"

namespace penumbra::shadow {

// A perspective view from a point on the light, looking along the light's direction with
// the light's up; reversed-Z clip space (core/projection.h). World space, metres.
struct LightView {
  glm::vec3 eye{0.0f};
  glm::mat4 view{1.0f};
  glm::mat4 proj{1.0f};
  glm::mat4 viewProj{1.0f};
  float nearPlane = 0.01f;  // metres along the view axis
  float farPlane = 1.0f;
  int resolution = 512;     // square image, texels per side
  // Width of one texel at unit view depth (metres per metre): a texel at depth d covers
  // d * texelAngle metres. The larger of the two axes.
  float texelAngle = 0.0f;
};

// Widest half-angle a light view covers (tan = 4, about 76 degrees): points further off the
// light's axis get almost no light (cos_l < 0.25) and are treated as unshadowed there.
inline constexpr float kMaxViewTan = 4.0f;

// Fits the view from `eye` whose window covers the part of `region` in front of the light's
// plane (clipped at kMaxViewTan). All views of one light share orientation, so a light's
// views differ only by a shear: that keeps their texels aligned for the LAM.
LightView fitLightView(const scene::Light& light, const glm::vec3& eye, const Bounds3& region,
                       int resolution);

// One view per sample point (points on the light's plane), each covering `region`. They share
// orientation, near and far planes and window size, and differ only by eye and window centre
// (a shear), so a point has one view depth in all of them and one depth threshold serves
// every view: the LAM votes and accumulation test a point against N views for the cost of
// N texel fetches.
std::vector<LightView> fitLightViews(const scene::Light& light, const std::vector<glm::vec3>& eyes,
                                     const Bounds3& region, int resolution);

// The world-space texel footprint (metres) of `view` at the depth of `p`.
float texelFootprint(const LightView& view, const glm::vec3& p);

}  // namespace penumbra::shadow
