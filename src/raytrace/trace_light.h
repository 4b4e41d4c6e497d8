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

// traceReference (method raytrace, K = s.lightCells) or traceCbrt (method cbrt) for `light`.
// Any other method is a precondition violation.
VisibilityResult traceLight(const EmbreeScene& embree, const scene::Scene& scene, const scene::Light& light,
                            const Receivers& receivers, shadow::Method method, const shadow::ShadowSettings& s,
                            const ProgressCallback& progress = {});

}  // namespace penumbra::raytrace
