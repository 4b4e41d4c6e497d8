// traceReference: the brute-force Embree integrator (--method raytrace), the accuracy baseline.
#pragma once
#include "raytrace/embree_scene.h"
#include "raytrace/receivers.h"
#include "raytrace/visibility.h"

namespace penumbra::raytrace {

struct ReferenceSettings {
  int cells = 32;     // K: the light is split into K x K cells, one shadow ray each
  uint32_t seed = 1;  // jitter of the cell samples (the same for every pixel; see LightCells)
  float offsetScale = 1.0f;  // multiplies each ray origin's error-bound offset (tests sweep it)
  // One ray per pixel to the light's centre (LightCells::centre; cells and seed unused): a
  // hard shadow by rays, where the plan says the light's shadows are hard.
  bool centre = false;
};

// For each covered pixel, a shadow ray from the receiver (offset along its normal by its own
// error bound, shadowRayOrigin) to the jittered sample of each of the K x K cells above its plane,
// traced with Embree; parallel over rows. Identical, bit for bit, to traceCbrt with the Embree
// tracer, coherence off and cells = K for the same seed. Throws Cancelled when progress
// returns false.
VisibilityResult traceReference(const EmbreeScene& scene, const scene::Light& light, const Receivers& receivers,
                                const ReferenceSettings& settings, const ProgressCallback& progress = {});

}  // namespace penumbra::raytrace
