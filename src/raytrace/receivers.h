// Receivers: the surface point and normal seen through each pixel, input of every integrator.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "core/image.h"
#include "core/math.h"

namespace penumbra::raytrace {

// Per pixel, row-major, row 0 at the top: the world-space surface point (metres) and unit
// normal seen through the pixel centre. covered[i] = 0 where no surface is seen (the other two
// entries are then ignored). The normal serves twice: shadow rays leave along it (flipped to
// the light's side, see shadowRayOrigin) and it is cos_i in the irradiance ratio; a geometric
// normal keeps interpolated normals from shadowing their own surface. The GPU renderer fills
// this from its G-buffer; primaryHits() fills it from Embree camera rays.
struct Receivers {
  int width = 0;
  int height = 0;
  std::vector<glm::vec3> position;
  std::vector<glm::vec3> normal;
  std::vector<uint8_t> covered;

  size_t pixelCount() const { return static_cast<size_t>(width) * static_cast<size_t>(height); }
  size_t index(int x, int y) const { return static_cast<size_t>(y) * width + x; }
  // Throws InputError unless the three arrays hold width * height entries (width, height > 0).
  void validate() const;
};

// Receivers from G-buffer images (row 0 at the top): `positions` with channels X, Y, Z, A
// (A > 0 where covered) and `normals` with the unit normal to use in channels GX, GY, GZ
// (penumbra's renderer writes the geometric normal there: shadow rays leave the true surface).
Receivers receiversFromImages(const Image& positions, const Image& normals);

}  // namespace penumbra::raytrace
