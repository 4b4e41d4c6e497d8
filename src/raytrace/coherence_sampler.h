// The coherence-based light sampler (the paper's contribution) and its brute-force mode.
#pragma once
#include "raytrace/light_cells.h"
#include "raytrace/progress.h"
#include "raytrace/receivers.h"
#include "raytrace/shadow_tracer.h"
#include "raytrace/visibility.h"

namespace penumbra::raytrace {

// Which border cells of the light a coherent pixel re-traces. A shadow boundary can only enter
// the light across its border, where the prediction has no boundary to flag it.
enum class BorderRule {
  kAll,      // the paper: every border cell (4C - 4: 60 of 256), every pixel
  kStrided,  // every borderStride-th border cell (10 of 60 at the default 6), the phase
             // advancing by one per pixel, so each border cell is re-checked every borderStride
             // pixels; a contradiction propagates to its neighbours, so an entering shadow is
             // caught within a few pixels, and the pixel above has often seen it already
};

struct CoherenceSettings {
  bool enabled = true;       // false: brute force, every cell of every pixel
  BorderRule borderRule = BorderRule::kStrided;
  int borderStride = 6;
  // false: the paper's prediction, the previous pixel in scan order. true: also the pixel above
  // (the previous row of the tile); cells where the two disagree are traced, and cells
  // they agree on are predicted with that value (see sampleLight).
  bool twoNeighbourPrediction = true;
  // Boundary cells traced: 1 = all of them (the paper); k > 1 = those with (x + y + pixel) % k
  // == 0, a rotating checkerboard: a boundary that moved flips a connected strip of cells
  // along it, one traced cell of which floods the rest through propagation.
  int boundaryStride = 1;
  int tileSize = 16;         // pixels per side of a scan tile; each tile starts from scratch
  // Coherence breaks (full recompute) where the receiver jumps: the step to this pixel is
  // longer than jumpFactor times the neighbouring steps along the same direction (the local
  // pixel footprint), or the normals differ by more than maxNormalAngle (radians).
  float jumpFactor = 3.0f;
  float maxNormalAngle = 0.4363323f;  // 25 degrees
  // Before a tile is scanned, ask the tracer (ShadowTracer::mayBlock) whether anything can
  // block a segment from the tile's ray origins to the light's cells (a shaft, shaft.h); where
  // nothing can, each receiver sees every cell above its plane, with no ray: the exact answer.
  bool shaftCulling = true;
};

// Samples every covered receiver's visibility of `cells` with `tracer`, writing attenuation,
// irradiance ratio, rays per pixel and the ray statistics into `out` (which it allocates).
// Shadow rays start at shadowRayOrigin(receivers, k, offsetScale); cells on or below a
// receiver's tangent plane are blocked without a ray. Points on or behind the light's plane
// get 0 and no rays; uncovered pixels get Y = A = 0.
//
// Brute force runs parallel over rows. Coherent sampling runs parallel over tiles, each
// scanned in serpentine order (left to right, then back) so that consecutive pixels touch:
//  0. With shaftCulling, a tile whose shaft nothing can block is answered without rays.
//  1. The first pixel of a tile, and any pixel where coherence breaks, traces every cell.
//  2. Otherwise predict from the previous pixel's visibility image (and, with two-neighbour
//     prediction, the one above: agreeing cells take the shared value, disagreeing ones the
//     value that differs from the pixel diagonally between them, which extrapolates a moving
//     boundary, and are traced); trace the low-confidence cells: the border cells the rule
//     picks, the boundary cells (a 4-neighbour predicted the other way) the stride picks, and
//     the disagreeing cells, all as one batch (tracer.occludedMany: packets on Embree).
//  3. Where a traced cell contradicts the prediction, trace its 8 neighbours too, and so on
//     until no new contradiction appears (a flood fill of the moved region), in waves: the
//     untraced neighbours of one wave's contradicted cells are the next batch. The cells
//     traced are those of a cell-by-cell flood fill in any order.
// A neighbour serves as a predictor only if coherent with the pixel (no position jump, normal
// within maxNormalAngle, both covered and lit); with none, the pixel is traced in full.
// Each tile depends only on its pixels, so output is identical for any thread count.
void sampleLight(const ShadowTracer& tracer, const LightCells& cells, const Receivers& receivers, float offsetScale,
                 const CoherenceSettings& settings, VisibilityResult& out, const ProgressSpan& progress);

}  // namespace penumbra::raytrace
