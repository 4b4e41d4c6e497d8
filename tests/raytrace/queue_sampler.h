// The coherence sampler before its rays were batched: the oracle for coherence_sampler_test.
#pragma once
#include "raytrace/coherence_sampler.h"

namespace penumbra::raytrace::testing {

// sampleLight (raytrace/coherence_sampler.h) as it was: every ray traced one at a time through
// tracer.occluded(), in the coherent case in candidate order and then from a LIFO queue of
// contradicted cells' neighbours (brute force: occludedMany per pixel). Same contract and
// outputs.
void queueSampleLight(const ShadowTracer& tracer, const LightCells& cells, const Receivers& receivers,
                      float offsetScale, const CoherenceSettings& settings, VisibilityResult& out,
                      const ProgressSpan& progress);

}  // namespace penumbra::raytrace::testing
