// LightCells: cell samples and the per-pixel attenuation / irradiance-ratio sums.
#include "raytrace/light_cells.h"

#include "core/error.h"
#include "core/sampling.h"

#include <bit>
#include <limits>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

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

void LightCells::aboveRows(const glm::vec3& p, const glm::vec3& n, CellRow* above) const {
  for (int y = 0; y < cells_; ++y) {
    const float* xs = &xs_[cells_ * y];
    const float* ys = &ys_[cells_ * y];
    const float* zs = &zs_[cells_ * y];
    CellRow row = 0;
    int x = 0;
#if defined(__SSE2__)
    // Four cells at a time: the same float operations per lane, so the same bits.
    const __m128 px = _mm_set1_ps(p.x), py = _mm_set1_ps(p.y), pz = _mm_set1_ps(p.z);
    const __m128 nx = _mm_set1_ps(n.x), ny = _mm_set1_ps(n.y), nz = _mm_set1_ps(n.z);
    for (; x + 4 <= cells_; x += 4) {
      __m128 h = _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(xs + x), px), nx),
                                       _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(ys + x), py), ny)),
                            _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(zs + x), pz), nz));
      row |= CellRow(_mm_movemask_ps(_mm_cmpgt_ps(h, _mm_setzero_ps()))) << x;
    }
#endif
    for (; x < cells_; ++x) {  // glm::dot's order of operations: (x + y) + z
      const float h = (xs[x] - p.x) * n.x + (ys[x] - p.y) * n.y + (zs[x] - p.z) * n.z;
      row |= CellRow(h > 0.0f) << x;
    }
    above[y] = row;
  }
}

void LightCells::rowWeights(const glm::vec3& p, const glm::vec3& n, int y, float* w) const {
  const float* xs = &xs_[cells_ * y];
  const float* ys = &ys_[cells_ * y];
  const float* zs = &zs_[cells_ * y];
  int x = 0;
#if defined(__SSE2__)
  // Four weights at a time: the same float operations per lane, so the same weights
  // (_mm_max_ps(b, a) is std::max(a, b), NaN included).
  const __m128 px = _mm_set1_ps(p.x), py = _mm_set1_ps(p.y), pz = _mm_set1_ps(p.z);
  const __m128 nx = _mm_set1_ps(n.x), ny = _mm_set1_ps(n.y), nz = _mm_set1_ps(n.z);
  const __m128 zero = _mm_setzero_ps(), tiny = _mm_set1_ps(std::numeric_limits<float>::min());
  for (; x + 4 <= cells_; x += 4) {
    const __m128 dx = _mm_sub_ps(_mm_loadu_ps(xs + x), px), dy = _mm_sub_ps(_mm_loadu_ps(ys + x), py),
                 dz = _mm_sub_ps(_mm_loadu_ps(zs + x), pz);
    const __m128 r2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
    const __m128 ci =
        _mm_max_ps(zero, _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, dx), _mm_mul_ps(ny, dy)), _mm_mul_ps(nz, dz)));
    _mm_storeu_ps(w + x, _mm_div_ps(ci, _mm_max_ps(tiny, _mm_mul_ps(r2, r2))));
  }
#endif
  for (; x < cells_; ++x) {
    const float dx = xs[x] - p.x, dy = ys[x] - p.y, dz = zs[x] - p.z;
    const float r2 = dx * dx + dy * dy + dz * dz;
    const float ci = std::max(n.x * dx + n.y * dy + n.z * dz, 0.0f);
    w[x] = ci / std::max(r2 * r2, std::numeric_limits<float>::min());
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
    rowWeights(p, n, y, w);
    const CellRow row = visible[y];
    // Summed in cell order, so the sums round as they always have; w V_c is w masked by V_c,
    // branch-free: the bits of a penumbra pixel are no pattern a branch predictor learns.
    for (int x = 0; x < cells_; ++x) {
      const uint32_t keep = 0u - static_cast<uint32_t>((row >> x) & 1u);
      sumW += w[x];
      sumWV += std::bit_cast<float>(std::bit_cast<uint32_t>(w[x]) & keep);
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
