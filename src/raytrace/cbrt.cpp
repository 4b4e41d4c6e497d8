// traceCbrt: depth images, then the coherence sampler over the chosen tracer.
#include "raytrace/cbrt.h"

#include <memory>

#include "core/error.h"
#include "core/timer.h"

namespace penumbra::raytrace {

VisibilityResult traceCbrt(const EmbreeScene& embree, const scene::Scene& scene, const scene::Light& light,
                           const Receivers& receivers, const CbrtSettings& settings,
                           const ProgressCallback& progress) {
  receivers.validate();
  if (settings.depth.count < 1 || settings.depth.count > 64) throw InputError("depth images must be in [1, 64]");
  LightCells cells(light, settings.cells, settings.seed);
  VisibilityResult out;
  Stopwatch clock;

  std::unique_ptr<ShadowTracer> tracer;
  float split = 0.0f;  // progress fraction given to the depth images
  if (settings.tracer == TracerKind::kImage) {
    split = 0.2f;
    DepthImageSettings ds = settings.depth;
    ds.cells = settings.cells;
    ds.seed = settings.seed;
    ds.offsetScale = settings.offsetScale;
    tracer = std::make_unique<ImageTracer>(
        buildDepthImages(embree, scene, light, receivers, ds, {&progress, 0.0f, split}), settings.image);
  }
  out.stats.depthImagesMs = clock.elapsedMs();

  clock.reset();
  if (settings.tracer == TracerKind::kEmbree) {
    // The image tracer answers from its depth images, not the triangles: it keeps the paper's
    // rays, every tile traced.
    tracer = std::make_unique<EmbreeTracer>(embree, usesShaftCulling(settings) ? &embree.occluders() : nullptr);
  }
  sampleLight(*tracer, cells, receivers, settings.offsetScale, settings.coherence, out, {&progress, split, 1.0f});
  out.stats.tracingMs = clock.elapsedMs();
  return out;
}

}  // namespace penumbra::raytrace
