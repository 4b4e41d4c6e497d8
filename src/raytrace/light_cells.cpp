// LightCells: cell samples and the per-pixel attenuation / irradiance-ratio sums.
#include "raytrace/light_cells.h"

#include "core/error.h"
#include "core/sampling.h"

#include <limits>

namespace penumbra::raytrace {

LightCells::LightCells(const scene::Light& light, int cells, uint32_t seed) : light_(light), cells_(cells) {
  if (cells < 1 || cells > 64) throw InputError("light cells per side must be in [1, 64]");
  for (const glm::vec2& u : jitteredGrid(cells, seed)) points_.push_back(light.pointAt(u));
  for (const glm::vec3& q : points_) {
    xs_.push_back(q.x);
    ys_.push_back(q.y);
    zs_.push_back(q.z);
  }
}

LightCells::Summary LightCells::summarize(const glm::vec3& p, const glm::vec3& n, const CellRow* visible) const {
  int visibleCount = 0;
  for (int y = 0; y < cells_; ++y) visibleCount += std::popcount(visible[y]);
  Summary s;
  s.attenuation = static_cast<float>(visibleCount) / static_cast<float>(count());
  // Weights w_c = cos_i cos_l / r^2 with d = cell point - p: cos_i = n.d / r and, every cell
  // point lying in the light's plane, cos_l = h / r with h = p's height above that plane, the
  // same for all cells. h cancels in the ratio, so w_c is taken as max(n.d, 0) / r^4. With all
  // or no cells visible the ratio is 1 or 0 whenever any weight is positive: one row suffices.
  const bool uniform = visibleCount == 0 || visibleCount == count();
  float sumW = 0.0f, sumWV = 0.0f;
  float w[64];
  for (int y = 0; y < cells_; ++y) {
    const CellRow row = visible[y];
    const float* xs = &xs_[cells_ * y];
    const float* ys = &ys_[cells_ * y];
    const float* zs = &zs_[cells_ * y];
    for (int x = 0; x < cells_; ++x) {  // branch-free, so that it vectorizes
      const float dx = xs[x] - p.x, dy = ys[x] - p.y, dz = zs[x] - p.z;
      const float r2 = dx * dx + dy * dy + dz * dz;
      const float ci = std::max(n.x * dx + n.y * dy + n.z * dz, 0.0f);
      w[x] = ci / std::max(r2 * r2, std::numeric_limits<float>::min());
    }
    for (int x = 0; x < cells_; ++x) {
      sumW += w[x];
      sumWV += ((row >> x) & 1u) ? w[x] : 0.0f;
    }
    if (uniform && sumW > 0.0f) break;
  }
  if (!(sumW > 0.0f)) return s;  // the light is below p's horizon: no irradiance to weigh
  if (visibleCount == count()) {
    s.irradianceRatio = 1.0f;
  } else if (visibleCount > 0) {
    float ratio = sumWV / sumW;
    s.irradianceRatio = std::isfinite(ratio) ? std::clamp(ratio, 0.0f, 1.0f) : 0.0f;
  }
  return s;
}

}  // namespace penumbra::raytrace
