// LightCells: cell samples and the per-pixel attenuation / irradiance-ratio sums.
#include "raytrace/light_cells.h"

#include "core/error.h"
#include "core/sampling.h"

namespace penumbra::raytrace {

LightCells::LightCells(const scene::Light& light, int cells, uint32_t seed) : light_(light), cells_(cells) {
  if (cells < 1 || cells > 64) throw InputError("light cells per side must be in [1, 64]");
  for (const glm::vec2& u : jitteredGrid(cells, seed)) points_.push_back(light.pointAt(u));
}

LightCells::Summary LightCells::summarize(const glm::vec3& p, const glm::vec3& n, const uint8_t* visible) const {
  int visibleCount = 0;
  double sumW = 0.0, sumWV = 0.0;
  for (int c = 0; c < count(); ++c) {
    visibleCount += visible[c] ? 1 : 0;
    glm::vec3 d = points_[c] - p;
    float r2 = glm::dot(d, d);
    if (!(r2 > 0.0f)) continue;
    // cos_i cos_l / r^2 = (n . d)(-dir . d) / r^4.
    double w = static_cast<double>(std::max(glm::dot(n, d), 0.0f)) *
               std::max(-glm::dot(light_.direction, d), 0.0f) / (static_cast<double>(r2) * r2);
    sumW += w;
    if (visible[c]) sumWV += w;
  }
  Summary s;
  s.attenuation = static_cast<float>(visibleCount) / static_cast<float>(count());
  float ratio = sumW > 0.0 ? static_cast<float>(sumWV / sumW) : 0.0f;
  s.irradianceRatio = std::isfinite(ratio) ? std::clamp(ratio, 0.0f, 1.0f) : 0.0f;
  return s;
}

}  // namespace penumbra::raytrace
