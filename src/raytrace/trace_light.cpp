// traceLight: shadow settings to the raytrace integrators.
#include "raytrace/trace_light.h"

#include "core/error.h"

namespace penumbra::raytrace {

CbrtSettings cbrtSettings(const shadow::ShadowSettings& s) {
  CbrtSettings c;
  c.cells = s.lightCells;
  c.depth.count = s.depthImages;
  c.depth.resolution = s.depthImageSize;
  c.depth.singleView = s.singleView;
  c.tracer = s.embreeTracer ? TracerKind::kEmbree : TracerKind::kImage;
  c.coherence.enabled = s.coherence;
  c.seed = s.seed;
  return c;
}

void prepareForTracing(const EmbreeScene& embree, shadow::Method method, const shadow::ShadowSettings& s) {
  if (method == shadow::Method::kCbrt && usesShaftCulling(cbrtSettings(s))) embree.occluders();
}

VisibilityResult traceLight(const EmbreeScene& embree, const scene::Scene& scene, const scene::Light& light,
                            const Receivers& receivers, shadow::Method method, const shadow::ShadowSettings& s,
                            bool centreRay, const ProgressCallback& progress) {
  PENUMBRA_CHECK(shadow::isCpuMethod(method), "traceLight runs raytrace or cbrt");
  if (method == shadow::Method::kRaytrace || centreRay) {
    ReferenceSettings rs;
    rs.cells = s.lightCells;
    rs.seed = s.seed;
    rs.centre = centreRay;
    return traceReference(embree, light, receivers, rs, progress);
  }
  return traceCbrt(embree, scene, light, receivers, cbrtSettings(s), progress);
}

}  // namespace penumbra::raytrace
