// ShadowTracer's default batch query.
#include "raytrace/shadow_tracer.h"

namespace penumbra::raytrace {

void ShadowTracer::occludedMany(const glm::vec3& origin, std::span<const glm::vec3> lightPoints,
                                std::span<uint8_t> out) const {
  for (size_t i = 0; i < lightPoints.size(); ++i) out[i] = occluded(origin, lightPoints[i]) ? 1 : 0;
}

}  // namespace penumbra::raytrace
