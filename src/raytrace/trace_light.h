// One entry to the offline methods from the shared shadow settings: raytrace or cbrt, as
// `penumbra render`, the previewer's stills and the tests all run them.
#pragma once
#include "raytrace/cbrt.h"
#include "raytrace/reference.h"
#include "shadow/settings.h"

namespace penumbra::raytrace {

// The CBRT settings the flags name (cells, depth images, tracer, coherence, seed); the
// finer controls keep their tested defaults.
CbrtSettings cbrtSettings(const shadow::ShadowSettings& s);

// traceReference (method raytrace, K = s.lightCells) or traceCbrt (method cbrt) for `light`;
// with centreRay (shadow::LightPlan::centreRay), under either method, one ray per pixel to
// the light's centre through Embree. Any other method is a precondition violation.
VisibilityResult traceLight(const EmbreeScene& embree, const scene::Scene& scene, const scene::Light& light,
                            const Receivers& receivers, shadow::Method method, const shadow::ShadowSettings& s,
                            bool centreRay = false, const ProgressCallback& progress = {});

// Builds up front what tracing `method` will ask `embree` for (the occluder BVH of cbrt's shaft
// culling, on the Embree tracer), so that a caller timing its scene set-up times this too.
void prepareForTracing(const EmbreeScene& embree, shadow::Method method, const shadow::ShadowSettings& s);

}  // namespace penumbra::raytrace
