// defaultEpsilon and its relative form.
#include "shadow/bias.h"

namespace penumbra::shadow {

float referenceDepth(const LightView& centre, const Bounds3& region) {
  float d = -(centre.view * glm::vec4(region.centre(), 1.0f)).z;
  return std::max(d, centre.nearPlane);
}

float defaultEpsilon(const LightView& centre, const Bounds3& region) {
  return 2.0f * referenceDepth(centre, region) * centre.texelAngle + 1e-5f * region.diagonal();
}

float relativeEpsilon(float epsilonMetres, const LightView& centre, const Bounds3& region) {
  return epsilonMetres / referenceDepth(centre, region);
}

}  // namespace penumbra::shadow
