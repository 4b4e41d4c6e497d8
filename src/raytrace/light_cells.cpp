// LightCells: cell samples and the per-pixel attenuation / irradiance-ratio sums.
#include "raytrace/light_cells.h"

#include "core/error.h"
#include "core/sampling.h"

#include <algorithm>
#include <atomic>
#include <bit>
#include <cmath>
#include <limits>

#if defined(__SSE2__)
#include <immintrin.h>
#endif

namespace penumbra::raytrace {

namespace {

#if defined(__SSE2__)
// kLaneMasks[b]: lane k all ones where bit k of b is set.
alignas(16) constexpr int32_t kLaneMasks[16][4] = {
    {0, 0, 0, 0},   {-1, 0, 0, 0},   {0, -1, 0, 0},   {-1, -1, 0, 0},   {0, 0, -1, 0},   {-1, 0, -1, 0},
    {0, -1, -1, 0}, {-1, -1, -1, 0}, {0, 0, 0, -1},   {-1, 0, 0, -1},   {0, -1, 0, -1},  {-1, -1, 0, -1},
    {0, 0, -1, -1}, {-1, 0, -1, -1}, {0, -1, -1, -1}, {-1, -1, -1, -1}};
inline __m128 laneMask(unsigned bits) {
  return _mm_castsi128_ps(_mm_load_si128(reinterpret_cast<const __m128i*>(kLaneMasks[bits & 15u])));
}
#endif

#if defined(__x86_64__) && defined(__GNUC__)
#define PENUMBRA_AVX2_SUMS 1
// summarize's partial sums eight cells at a time (AVX2, where the CPU has it): partial sums
// (x / 8) % 2 hold lanes x % 16, as the four-wide loop's four do, and every lane sees the very
// float operations of that loop (no FMA: the target is avx2 alone), so the bits are the same.
__attribute__((target("avx2"))) inline __m256 lanes8(unsigned bits) {  // lane k all ones where bit k is set
  const __m256i laneBit = _mm256_setr_epi32(1, 2, 4, 8, 16, 32, 64, 128);
  return _mm256_castsi256_ps(
      _mm256_cmpeq_epi32(_mm256_and_si256(_mm256_set1_epi32(static_cast<int>(bits & 255u)), laneBit), laneBit));
}

__attribute__((target("avx2"))) void partialSumsAvx2(const float* xsAll, const float* ysAll, const float* zsAll,
                                                     int stride, int cells, const glm::vec3& p, const glm::vec3& n,
                                                     const CellRow* visible, bool uniform, float* sumW,
                                                     float* sumWV) {
  const __m256 px = _mm256_set1_ps(p.x), py = _mm256_set1_ps(p.y), pz = _mm256_set1_ps(p.z);
  const __m256 nx = _mm256_set1_ps(n.x), ny = _mm256_set1_ps(n.y), nz = _mm256_set1_ps(n.z);
  const __m256 zero = _mm256_setzero_ps(), tiny = _mm256_set1_ps(std::numeric_limits<float>::min());
  __m256 aw[2] = {zero, zero}, awv[2] = {zero, zero};
  for (int y = 0; y < cells; ++y) {
    const float* xs = xsAll + stride * y;
    const float* ys = ysAll + stride * y;
    const float* zs = zsAll + stride * y;
    const CellRow row = visible[y];
    for (int x0 = 0; x0 < cells; x0 += 16) {
      for (int g = 0; g < 2; ++g) {  // cells x .. x + 7 into partial sums g
        const int x = x0 + 8 * g;
        if (x >= cells) break;
        const __m256 dx = _mm256_sub_ps(_mm256_loadu_ps(xs + x), px), dy = _mm256_sub_ps(_mm256_loadu_ps(ys + x), py),
                     dz = _mm256_sub_ps(_mm256_loadu_ps(zs + x), pz);
        const __m256 r2 =
            _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(dx, dx), _mm256_mul_ps(dy, dy)), _mm256_mul_ps(dz, dz));
        const __m256 ci = _mm256_max_ps(
            zero, _mm256_add_ps(_mm256_add_ps(_mm256_mul_ps(nx, dx), _mm256_mul_ps(ny, dy)), _mm256_mul_ps(nz, dz)));
        __m256 w = _mm256_div_ps(ci, _mm256_max_ps(tiny, _mm256_mul_ps(r2, r2)));
        if (x + 8 > cells) w = _mm256_and_ps(w, lanes8((1u << (cells - x)) - 1u));
        aw[g] = _mm256_add_ps(aw[g], w);
        awv[g] = _mm256_add_ps(awv[g], _mm256_and_ps(w, lanes8(static_cast<unsigned>(row >> x))));
      }
    }
    if (uniform) {
      const __m256 any = _mm256_or_ps(_mm256_cmp_ps(aw[0], zero, _CMP_GT_OQ), _mm256_cmp_ps(aw[1], zero, _CMP_GT_OQ));
      if (_mm256_movemask_ps(any) != 0) break;
    }
  }
  _mm256_storeu_ps(sumW, aw[0]);
  _mm256_storeu_ps(sumW + 8, aw[1]);
  _mm256_storeu_ps(sumWV, awv[0]);
  _mm256_storeu_ps(sumWV + 8, awv[1]);
}

bool cpuHasAvx2() {
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
}
#endif

#if defined(__x86_64__) && defined(__GNUC__)
#define PENUMBRA_POPCNT_COUNT 1
// The set bits of `count` rows with the POPCNT instruction, where the CPU has it (the build
// targets baseline x86-64, where std::popcount is a dozen instructions a word: the count took
// 9% of the coherence sampler's instructions on boxes).
__attribute__((target("popcnt"))) int countCellsPopcnt(const CellRow* rows, int count) {
  int n = 0;
  for (int y = 0; y < count; ++y) n += __builtin_popcountll(rows[y]);
  return n;
}

bool cpuHasPopcnt() {
  static const bool has = __builtin_cpu_supports("popcnt");
  return has;
}
#endif

// false: the baseline paths only (LightCells::useCpuExtensions).
std::atomic<bool> cpuExtensions{true};

// The set bits of `count` rows of cell bits.
int countCells(const CellRow* rows, int count) {
#if defined(PENUMBRA_POPCNT_COUNT)
  if (cpuHasPopcnt() && cpuExtensions.load(std::memory_order_relaxed)) return countCellsPopcnt(rows, count);
#endif
  int n = 0;
  for (int y = 0; y < count; ++y) n += cellCount(rows[y]);
  return n;
}

}  // namespace

void LightCells::useCpuExtensions(bool enable) { cpuExtensions = enable; }

namespace {
std::vector<glm::vec3> cellSamples(const scene::Light& light, int cells, uint32_t seed) {
  if (cells < 1 || cells > 64) throw InputError("light cells per side must be in [1, 64]");
  std::vector<glm::vec3> points;
  for (const glm::vec2& u : jitteredGrid(cells, seed)) points.push_back(light.pointAt(u));
  return points;
}
}  // namespace

LightCells::LightCells(const scene::Light& light, int cells, uint32_t seed)
    : LightCells(light, cells, cellSamples(light, cells, seed)) {}

LightCells LightCells::centre(const scene::Light& light) {
  LightCells c(light, 1, {light.position});
  c.centreOnly_ = true;
  return c;
}

LightCells::LightCells(const scene::Light& light, int cells, std::vector<glm::vec3> points)
    : light_(light), cells_(cells), points_(std::move(points)) {
  lo_ = hi_ = points_[0];
  for (const glm::vec3& q : points_) {
    lo_ = glm::min(lo_, q);
    hi_ = glm::max(hi_, q);
  }
  stride_ = (cells + 7) & ~7;
  for (int y = 0; y < cells; ++y)
    for (int x = 0; x < stride_; ++x) {
      const glm::vec3& q = points_[std::min(x, cells - 1) + cells * y];
      xs_.push_back(q.x);
      ys_.push_back(q.y);
      zs_.push_back(q.z);
    }
}

void LightCells::aboveRows(const glm::vec3& p, const glm::vec3& n, CellRow* above) const {
  // The whole light on one side of the plane, by a margin: every cell's bit is known without
  // its own test. h(q) = (q - p) . n is affine in q, so over the cells' bounding box it is
  // extreme at a corner; each cell's float h below (three differences, three products, two
  // sums) is within 4u sum_i |q_i - p_i| |n_i| (u = 2^-24) of the exact value, far inside the
  // margin, so a cell's bit is what its own test would give.
  {
    double hMin = 0.0, hMax = 0.0, magnitude = 0.0;
    for (int i = 0; i < 3; ++i) {
      const double a = static_cast<double>(lo_[i]) - p[i], b = static_cast<double>(hi_[i]) - p[i];
      const double na = a * n[i], nb = b * n[i];
      hMin += std::min(na, nb);
      hMax += std::max(na, nb);
      magnitude += std::max(std::abs(a), std::abs(b)) * std::abs(static_cast<double>(n[i]));
    }
    const double margin = 1e-6 * magnitude + 1e-30;
    if (hMin > margin || hMax < -margin) {
      const CellRow row = hMin > margin ? rowMask(cells_) : 0;
      for (int y = 0; y < cells_; ++y) above[y] = row;
      return;
    }
  }
  for (int y = 0; y < cells_; ++y) {
    const float* xs = &xs_[stride_ * y];
    const float* ys = &ys_[stride_ * y];
    const float* zs = &zs_[stride_ * y];
    CellRow row = 0;
#if defined(__SSE2__)
    // Four cells at a time (the padding lanes past the row are masked off): the same float
    // operations per lane, so the same bits.
    const __m128 px = _mm_set1_ps(p.x), py = _mm_set1_ps(p.y), pz = _mm_set1_ps(p.z);
    const __m128 nx = _mm_set1_ps(n.x), ny = _mm_set1_ps(n.y), nz = _mm_set1_ps(n.z);
    auto group = [&](int x) {
      const __m128 h = _mm_add_ps(_mm_add_ps(_mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(xs + x), px), nx),
                                             _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(ys + x), py), ny)),
                                  _mm_mul_ps(_mm_sub_ps(_mm_loadu_ps(zs + x), pz), nz));
      return static_cast<unsigned>(_mm_movemask_ps(_mm_cmpgt_ps(h, _mm_setzero_ps())));
    };
    for (int x = 0; x < cells_; x += 16) {  // 16 cells' bits, then one shift into the row
      unsigned bits = group(x);
      if (x + 4 < cells_) bits |= group(x + 4) << 4;
      if (x + 8 < cells_) bits |= group(x + 8) << 8;
      if (x + 12 < cells_) bits |= group(x + 12) << 12;
      row |= CellRow(bits) << x;
    }
    row &= rowMask(cells_);
#else
    for (int x = 0; x < cells_; ++x) {  // glm::dot's order of operations: (x + y) + z
      const float h = (xs[x] - p.x) * n.x + (ys[x] - p.y) * n.y + (zs[x] - p.z) * n.z;
      row |= CellRow(h > 0.0f) << x;
    }
#endif
    above[y] = row;
  }
}

LightCells::Summary LightCells::summarize(const glm::vec3& p, const glm::vec3& n, const CellRow* above,
                                         const CellRow* visible) const {
  const int visibleCount = countCells(visible, cells_), aboveCount = countCells(above, cells_);
  Summary s;
  if (aboveCount == 0) return s;  // every cell blocked by the receiver itself
  s.visibleAbove = static_cast<float>(visibleCount) / static_cast<float>(aboveCount);
  s.attenuation = s.visibleAbove * areaAbove(p, n);
  // Weights w_c = cos_i cos_l / r^2 with d = cell point - p: cos_i = n.d / r and, every cell
  // point lying in the light's plane, cos_l = h / r with h = p's height above that plane, the
  // same for all cells. h cancels in the ratio, so w_c is taken as max(n.d, 0) / r^4 (positive
  // exactly on the cells above the horizon). With every cell above it visible, or none, the
  // ratio is 1 or 0 whenever any weight is positive: one row suffices.
  // w V_c is w masked by V_c, branch-free: the bits of a penumbra pixel are no pattern a
  // branch predictor learns.
  const bool uniform = visibleCount == 0 || visibleCount == aboveCount;
  alignas(16) float sumW[kSumLanes] = {}, sumWV[kSumLanes] = {};
#if defined(PENUMBRA_AVX2_SUMS)
  if (cpuHasAvx2() && cpuExtensions.load(std::memory_order_relaxed)) {
    partialSumsAvx2(xs_.data(), ys_.data(), zs_.data(), stride_, cells_, p, n, visible, uniform, sumW, sumWV);
  } else
#endif
  {
    partialSums(p, n, visible, uniform, sumW, sumWV);
  }
  const float totalW = sumLanes(sumW);
  if (!(totalW > 0.0f)) return s;  // the light is below p's horizon: no irradiance to weigh
  if (visibleCount == aboveCount) {
    s.irradianceRatio = 1.0f;
  } else if (visibleCount > 0) {
    float ratio = sumLanes(sumWV) / totalW;
    s.irradianceRatio = std::isfinite(ratio) ? std::clamp(ratio, 0.0f, 1.0f) : 0.0f;
  }
  return s;
}

float LightCells::areaAbove(const glm::vec3& p, const glm::vec3& n) const {
  if (centreOnly_ || !light_.isArea()) return 1.0f;  // summarize calls it only with a cell above
  return static_cast<float>(scene::areaFractionAboveHorizon(light_, glm::dvec3(p), glm::dvec3(n)));
}

void LightCells::partialSums(const glm::vec3& p, const glm::vec3& n, const CellRow* visible, bool uniform,
                             float* sumW, float* sumWV) const {
#if defined(__SSE2__)
  // Four weights at a time, group g of a row into partial sums g % 4: lane x % 16. The same
  // float operations per lane as the plain loop below (_mm_max_ps(b, a) is std::max(a, b),
  // NaN included); the padding lanes past a row add nothing (masked to +0).
  const __m128 px = _mm_set1_ps(p.x), py = _mm_set1_ps(p.y), pz = _mm_set1_ps(p.z);
  const __m128 nx = _mm_set1_ps(n.x), ny = _mm_set1_ps(n.y), nz = _mm_set1_ps(n.z);
  const __m128 zero = _mm_setzero_ps(), tiny = _mm_set1_ps(std::numeric_limits<float>::min());
  __m128 aw0 = zero, aw1 = zero, aw2 = zero, aw3 = zero, awv0 = zero, awv1 = zero, awv2 = zero, awv3 = zero;
  for (int y = 0; y < cells_; ++y) {
    const float* xs = &xs_[stride_ * y];
    const float* ys = &ys_[stride_ * y];
    const float* zs = &zs_[stride_ * y];
    const CellRow row = visible[y];
    // Cells x .. x + 3 into partial sums a (weights) and av (visible weights).
    auto group = [&](int x, __m128& a, __m128& av) {
      const __m128 dx = _mm_sub_ps(_mm_loadu_ps(xs + x), px), dy = _mm_sub_ps(_mm_loadu_ps(ys + x), py),
                   dz = _mm_sub_ps(_mm_loadu_ps(zs + x), pz);
      const __m128 r2 = _mm_add_ps(_mm_add_ps(_mm_mul_ps(dx, dx), _mm_mul_ps(dy, dy)), _mm_mul_ps(dz, dz));
      const __m128 ci =
          _mm_max_ps(zero, _mm_add_ps(_mm_add_ps(_mm_mul_ps(nx, dx), _mm_mul_ps(ny, dy)), _mm_mul_ps(nz, dz)));
      __m128 w = _mm_div_ps(ci, _mm_max_ps(tiny, _mm_mul_ps(r2, r2)));
      if (x + 4 > cells_) w = _mm_and_ps(w, laneMask((1u << (cells_ - x)) - 1u));
      a = _mm_add_ps(a, w);
      av = _mm_add_ps(av, _mm_and_ps(w, laneMask(static_cast<unsigned>(row >> x))));
    };
    for (int x = 0; x < cells_; x += 16) {  // group g of a row into partial sums g % 4
      group(x, aw0, awv0);
      if (x + 4 < cells_) group(x + 4, aw1, awv1);
      if (x + 8 < cells_) group(x + 8, aw2, awv2);
      if (x + 12 < cells_) group(x + 12, aw3, awv3);
    }
    if (uniform) {
      const __m128 any = _mm_or_ps(_mm_or_ps(_mm_cmpgt_ps(aw0, zero), _mm_cmpgt_ps(aw1, zero)),
                                   _mm_or_ps(_mm_cmpgt_ps(aw2, zero), _mm_cmpgt_ps(aw3, zero)));
      if (_mm_movemask_ps(any) != 0) break;
    }
  }
  _mm_store_ps(sumW, aw0);
  _mm_store_ps(sumW + 4, aw1);
  _mm_store_ps(sumW + 8, aw2);
  _mm_store_ps(sumW + 12, aw3);
  _mm_store_ps(sumWV, awv0);
  _mm_store_ps(sumWV + 4, awv1);
  _mm_store_ps(sumWV + 8, awv2);
  _mm_store_ps(sumWV + 12, awv3);
#else
  for (int y = 0; y < cells_; ++y) {
    const float* xs = &xs_[stride_ * y];
    const float* ys = &ys_[stride_ * y];
    const float* zs = &zs_[stride_ * y];
    const CellRow row = visible[y];
    bool anyPositive = false;
    for (int x = 0; x < cells_; ++x) {
      const float dx = xs[x] - p.x, dy = ys[x] - p.y, dz = zs[x] - p.z;
      const float r2 = dx * dx + dy * dy + dz * dz;
      const float ci = std::max(n.x * dx + n.y * dy + n.z * dz, 0.0f);
      const float w = ci / std::max(r2 * r2, std::numeric_limits<float>::min());
      const uint32_t keep = 0u - static_cast<uint32_t>((row >> x) & 1u);
      sumW[x % kSumLanes] += w;
      sumWV[x % kSumLanes] += std::bit_cast<float>(std::bit_cast<uint32_t>(w) & keep);
    }
    for (int k = 0; k < kSumLanes; ++k) anyPositive |= sumW[k] > 0.0f;
    if (uniform && anyPositive) break;
  }
#endif
}

}  // namespace penumbra::raytrace
