// traceReference: every cell of every pixel through Embree.
#include "raytrace/reference.h"

#include "core/timer.h"
#include "raytrace/coherence_sampler.h"

namespace penumbra::raytrace {

VisibilityResult traceReference(const EmbreeScene& scene, const scene::Light& light, const Receivers& receivers,
                                const ReferenceSettings& settings, const ProgressCallback& progress) {
  receivers.validate();
  const LightCells cells = settings.centre ? LightCells::centre(light) : LightCells(light, settings.cells, settings.seed);
  EmbreeTracer tracer(scene);
  CoherenceSettings bruteForce;
  bruteForce.enabled = false;
  VisibilityResult out;
  Stopwatch clock;
  sampleLight(tracer, cells, receivers, settings.offsetScale, bruteForce, out, {&progress, 0.0f, 1.0f});
  out.stats.tracingMs = clock.elapsedMs();
  return out;
}

}  // namespace penumbra::raytrace
