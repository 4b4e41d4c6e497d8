// Receivers: the surface point and normal seen through each pixel, input of every integrator.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/image.h"
#include "core/math.h"
#include "core/ray_offset.h"

namespace penumbra::raytrace {

// Per pixel, row-major, row 0 at the top: the world-space surface point (metres) and unit
// normal seen through the pixel centre. covered[i] = 0 where no surface is seen (the other
// entries are then ignored). The normal serves twice: shadow rays leave along it (the seen
// side, see shadowRayOrigin) and it is cos_i in the irradiance ratio; a geometric normal keeps
// interpolated normals from shadowing their own surface. `error` bounds each position's
// rounding error per component (metres, core/ray_offset.h): what the shadow ray's origin is
// offset by. Empty means unknown: conservativeError() of the position is used. The GPU
// renderer fills positions from its G-buffer (refineReceivers() then re-intersects them);
// primaryHits() fills them from Embree camera rays.
struct Receivers {
  int width = 0;
  int height = 0;
  std::vector<glm::vec3> position;
  std::vector<glm::vec3> normal;
  std::vector<uint8_t> covered;
  std::vector<glm::vec3> error;  // empty or one per pixel
  // The rows the integrators trace, [traceBegin, traceEnd): a band of a still split into tiles
  // (render --tile). Rows outside it come out as if uncovered. A coherent trace needs both ends
  // on its scan tiles' rows (multiples of CoherenceSettings::tileSize, or traceEnd >= height),
  // so that a band traces each of its pixels exactly as the whole image does. Default: all.
  int traceBegin = 0;
  int traceEnd = 1 << 30;

  size_t pixelCount() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
  size_t index(int x, int y) const { return static_cast<size_t>(y) * width + x; }
  // Throws InputError unless the arrays hold width * height entries (width, height > 0; error
  // may be empty).
  void validate() const;
  // The error bound of pixel k's position (error[k], or conservativeError(position[k])).
  glm::vec3 errorAt(size_t k) const { return error.empty() ? conservativeError(position[k]) : error[k]; }
  bool traced(int y) const { return y >= traceBegin && y < traceEnd; }
};

// Receivers from G-buffer images (row 0 at the top): `positions` with channels X, Y, Z, A
// (A > 0 where covered) and `normals` with the unit normal to use in channels GX, GY, GZ
// (penumbra's renderer writes the geometric normal there: shadow rays leave the true surface).
Receivers receiversFromImages(const Image& positions, const Image& normals);

}  // namespace penumbra::raytrace
