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

struct CbrtSettings {
  int cells = 16;                // C: C x C light cells
  int depthImages = 4;           // M (image tracer only)
  int depthResolution = 1024;    // R (image tracer only)
  TracerKind tracer = TracerKind::kImage;
  bool coherence = true;         // false: every cell of every pixel (brute force)
  BorderRule borderRule = BorderRule::kStrided;
  uint32_t seed = 1;             // cell jitter (and extra depth viewpoints)
  float offsetScale = 1.0f;      // multiplies each ray origin's error-bound offset
  // Finer controls; the defaults are the tested ones. The paper's sampler is borderRule =
  // kAll with twoNeighbourPrediction = false (about 60-85 rays per pixel instead of 18-37 on
  // the test scenes at the same error).
  int borderStride = 6;              // see BorderRule::kStrided
  bool twoNeighbourPrediction = true;  // false: the paper's previous-pixel prediction
  int boundaryStride = 1;              // see CoherenceSettings
  int tileSize = 16;
  float depthNearFraction = 0.02f;
  float continuityTolerance = 5e-3f;
  ImageTracerSettings image;
};

// Builds the depth images (image tracer) from scene's triangles with embree (which must hold
// the same meshes), then samples the light at every covered receiver. Same outputs and
// conventions as traceReference; stats split depth-image and tracing time. Deterministic for a
// seed at any thread count. Throws Cancelled when progress returns false, InputError on bad
// settings.
VisibilityResult traceCbrt(const EmbreeScene& embree, const scene::Scene& scene, const scene::Light& light,
                           const Receivers& receivers, const CbrtSettings& settings,
                           const ProgressCallback& progress = {});

}  // namespace penumbra::raytrace
