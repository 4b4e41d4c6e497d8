// computeCpuShadow: G-buffer receivers -> raytrace integrators -> light 0's shadow factor.
#include "app/cpu_shadow.h"

#include "core/error.h"

namespace penumbra::app {

CpuShadowResult computeCpuShadow(const scene::Scene&, render::Renderer&, const shadow::ShadowSettings&,
                                 const scene::Camera&, int, int, bool) {
  throw InputError("--method: raytrace and cbrt are being integrated");
}

}  // namespace penumbra::app
