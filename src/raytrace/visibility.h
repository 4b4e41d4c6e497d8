// What the integrators return: attenuation and irradiance-ratio images, ray counts, timings.
#pragma once
#include <cstdint>
#include <functional>
#include <stdexcept>

#include "core/image.h"

namespace penumbra::raytrace {

struct Stats {
  uint64_t raysTotal = 0;
  // Over shaded pixels: covered and in front of the light's plane (the others trace nothing).
  int64_t shadedPixels = 0;
  double raysPerPixelMean = 0.0;
  int raysPerPixelMax = 0;
  // Shaded pixels of tiles that no triangle can shadow (CoherenceSettings::shaftCulling): every
  // cell above the receiver's plane visible, no ray.
  int64_t unblockedPixels = 0;
  double depthImagesMs = 0.0;  // building the depth images (0 for Embree-only runs)
  double tracingMs = 0.0;      // sampling the light: every shadow ray (and the culling's BVH)
};

// All images have the receivers' size, row 0 at the top.
struct VisibilityResult {
  // "Y": the fraction of the light visible (the paper's ATT; LightCells::Summary); "A": coverage
  Image attenuation;
  // "Y": the fraction of the cells above the receiver's horizon that are visible, the shade
  // pass's factor (render::Renderer::setShadowImage); "A": coverage
  Image visibleAbove;
  Image irradianceRatio;  // "Y": sum_c w_c V_c / sum_c w_c, w_c = cos_i cos_l / r^2; "A": coverage
  Image raysPerPixel;     // "Y": shadow rays traced for the pixel
  Stats stats;
};

// Progress: called with the fraction done in [0, 1], always on the thread that called the
// integrator, at most about every 100 ms (not at all for runs shorter than that). Returning
// false cancels: the integrator stops its workers and throws Cancelled.
using ProgressCallback = std::function<bool(float fraction)>;

class Cancelled : public std::runtime_error {
 public:
  Cancelled() : std::runtime_error("cancelled") {}
};

}  // namespace penumbra::raytrace
