// traceCbrt: coherence-based ray tracing (Agrawala et al. 2000, section 2 of the paper notes).
#pragma once
#include "raytrace/coherence_sampler.h"
#include "raytrace/embree_scene.h"
#include "raytrace/image_tracer.h"
#include "raytrace/receivers.h"
#include "raytrace/visibility.h"

namespace penumbra::raytrace {

enum class TracerKind {
  kImage,   // shadow rays through depth images (the paper's tracer)
  kEmbree,  // shadow rays through the geometry (the sampler alone)
};

// The sampler's and the depth images' own settings nest (their defaults are the tested ones);
// cells, seed and offsetScale are the run's and override the depth images' copies.
struct CbrtSettings {
  int cells = 16;                // C: C x C light cells
  TracerKind tracer = TracerKind::kImage;
  uint32_t seed = 1;             // cell jitter (and extra depth viewpoints)
  float offsetScale = 1.0f;      // multiplies each ray origin's error-bound offset
  // The sampler; coherence.enabled = false traces every cell of every pixel (brute force). The
  // paper's sampler is borderRule = kAll with twoNeighbourPrediction = false (about 60-85 rays
  // per pixel instead of 18-37 on the test scenes at the same error).
  CoherenceSettings coherence;
  DepthImageSettings depth;      // M images of R^2 (image tracer only)
  ImageTracerSettings image;
};

// Whether a run with these settings uses shaft culling, and so embree.occluders(): coherent
// sampling through Embree with CoherenceSettings::shaftCulling (the image tracer never culls).
inline bool usesShaftCulling(const CbrtSettings& s) {
  return s.tracer == TracerKind::kEmbree && s.coherence.enabled && s.coherence.shaftCulling;
}

// Builds the depth images (image tracer) from scene's triangles with embree (which must hold
// the same meshes), then samples the light at every covered receiver. Same outputs and
// conventions as traceReference; stats split depth-image and tracing time. Deterministic for a
// seed at any thread count. Throws Cancelled when progress returns false, InputError on bad
// settings.
VisibilityResult traceCbrt(const EmbreeScene& embree, const scene::Scene& scene, const scene::Light& light,
                           const Receivers& receivers, const CbrtSettings& settings,
                           const ProgressCallback& progress = {});

}  // namespace penumbra::raytrace
