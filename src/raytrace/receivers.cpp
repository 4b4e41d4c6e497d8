// Receivers' consistency check.
#include "raytrace/receivers.h"

#include "core/error.h"

namespace penumbra::raytrace {

void Receivers::validate() const {
  if (width <= 0 || height <= 0) throw InputError("receivers: empty image");
  size_t n = pixelCount();
  if (position.size() != n || normal.size() != n || covered.size() != n || (!error.empty() && error.size() != n))
    throw InputError("receivers: position, normal, covered (and error) need width * height entries");
}

Receivers receiversFromImages(const Image& pos, const Image& nrm) {
  const int cx = pos.channelIndex("X"), cy = pos.channelIndex("Y"), cz = pos.channelIndex("Z"), ca = pos.channelIndex("A");
  const int gx = nrm.channelIndex("GX"), gy = nrm.channelIndex("GY"), gz = nrm.channelIndex("GZ");
  if (cx < 0 || cy < 0 || cz < 0 || ca < 0 || gx < 0 || gy < 0 || gz < 0 || pos.width() != nrm.width() ||
      pos.height() != nrm.height())
    throw InputError("receivers: need positions (X, Y, Z, A) and normals (GX, GY, GZ) of one size");
  Receivers r;
  r.width = pos.width();
  r.height = pos.height();
  r.position.resize(r.pixelCount());
  r.normal.resize(r.pixelCount());
  r.covered.resize(r.pixelCount());
  for (int y = 0; y < r.height; ++y)
    for (int x = 0; x < r.width; ++x) {
      size_t i = r.index(x, y);
      r.covered[i] = pos.at(x, y, ca) > 0.0f;
      r.position[i] = {pos.at(x, y, cx), pos.at(x, y, cy), pos.at(x, y, cz)};
      glm::vec3 n(nrm.at(x, y, gx), nrm.at(x, y, gy), nrm.at(x, y, gz));
      float len = glm::length(n);
      r.normal[i] = len > 0.0f ? n / len : glm::vec3(0, 1, 0);
    }
  return r;
}

}  // namespace penumbra::raytrace
