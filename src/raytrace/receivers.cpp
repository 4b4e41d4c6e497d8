// Receivers' consistency check.
#include "raytrace/receivers.h"

#include "core/error.h"

namespace penumbra::raytrace {

void Receivers::validate() const {
  if (width <= 0 || height <= 0) throw InputError("receivers: empty image");
  size_t n = pixelCount();
  if (position.size() != n || normal.size() != n || covered.size() != n)
    throw InputError("receivers: position, normal and covered need width * height entries");
}

}  // namespace penumbra::raytrace
