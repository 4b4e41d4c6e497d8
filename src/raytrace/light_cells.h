// LightCells: the light split into C x C cells with one sample each, and per-pixel summaries.
#pragma once
#include <cstdint>
#include <vector>

#include "raytrace/cell_bits.h"
#include "scene/light.h"

namespace penumbra::raytrace {

// C x C cells over the light's [0, 1)^2 parameter square, row-major (cell = x + C * y), each
// with one jittered sample from jitteredGrid(C, seed) mapped by Light::pointAt (rect: affine,
// disk: concentric, so every cell has the same area). The same samples serve every pixel:
// neighbouring pixels then query the very same light points, so their visibility images differ
// only where a shadow boundary actually moves, which is what coherence sampling predicts; a
// per-pixel scramble would turn that into noise at every boundary cell. The price is the
// structured look of C * C hard shadows averaged (256 levels at C = 16), not noise.
class LightCells {
 public:
  LightCells(const scene::Light& light, int cells, uint32_t seed);
  // One cell whose sample is the light's centre: a hard shadow by rays (shadow::LightPlan's
  // centreRay; a point light's only point).
  static LightCells centre(const scene::Light& light);

  int cells() const { return cells_; }
  int count() const { return cells_ * cells_; }
  const std::vector<glm::vec3>& points() const { return points_; }  // world space, metres
  // The bounding box of points() (world space, metres).
  const glm::vec3& pointsLo() const { return lo_; }
  const glm::vec3& pointsHi() const { return hi_; }
  const scene::Light& light() const { return light_; }

  // The cells a shadow ray from p can reach: those whose sample lies strictly above the plane
  // through p with unit normal n (not belowSurface, shadow_tracer.h, with its very float
  // operations, so the two agree bit for bit), as cells() rows of cell bits into `above`.
  void aboveRows(const glm::vec3& p, const glm::vec3& n, CellRow* above) const;

  // A pixel's shadow factors from its visibility image (cells() rows of cell bits, 1 = visible).
  struct Summary {
    // The fraction of the cells above p's horizon that are visible (0 when none is above): the
    // shade pass's factor for the light's irradiance over that part (shaders/shade.frag).
    float visibleAbove = 0.0f;
    // The fraction of the light visible (the paper's ATT, the part below the horizon blocked):
    // visibleAbove times the exact fraction of the light's area above the horizon
    // (scene::areaFractionAboveHorizon), a ratio estimator: exact wherever nothing above the
    // horizon is blocked, however few cells a grazing horizon leaves above it. For centre():
    // 0 or 1, the hard shadow of the light's centre.
    float attenuation = 0.0f;
    float irradianceRatio = 0.0f;
  };
  // p: receiver point (in front of the light), n: its unit normal, above: aboveRows(p, n),
  // visible: a subset of above. ratio = sum w_c V_c / sum w_c with w_c = max(cos_i, 0)
  // max(cos_l, 0) / r^2 for cell c's sample; 0 when every w_c is 0 (the light below p's
  // horizon). Both sums are taken in kSumLanes partial sums, cell
  // (x, y) going to lane x % kSumLanes (each lane in row-major order), then reduced in a fixed
  // tree (sumLanes): no chain of C * C dependent additions, and the same bits on every build.
  Summary summarize(const glm::vec3& p, const glm::vec3& n, const CellRow* above, const CellRow* visible) const;

  static constexpr int kSumLanes = 16;
  // summarize's sums go eight cells at a time where the CPU has AVX2, else four (SSE2), and
  // its count of visible cells uses POPCNT where the CPU has it: the same results either way.
  // false forces the baseline paths, the four-wide loop and the plain bit count (tests hold
  // both to one formula).
  static void useCpuExtensions(bool enable);
  // The fixed reduction of summarize's partial sums: lane k of four groups of four is
  // (s[k] + s[k + 8]) + (s[k + 4] + s[k + 12]), then (l0 + l2) + (l1 + l3).
  static float sumLanes(const float* s) {
    float l[4];
    for (int k = 0; k < 4; ++k) l[k] = (s[k] + s[k + 8]) + (s[k + 4] + s[k + 12]);
    return (l[0] + l[2]) + (l[1] + l[3]);
  }

 private:
  LightCells(const scene::Light& light, int cells, std::vector<glm::vec3> points);
  // The fraction of the light's area above the plane through p with unit normal n, for a
  // pixel with a cell above it (Summary::attenuation); 1 for centre() and a point light.
  float areaAbove(const glm::vec3& p, const glm::vec3& n) const;
  // summarize's kSumLanes partial sums of w and w V into sumW, sumWV (zeroed by the caller),
  // four cells at a time; with `uniform` it may stop after the first row with a positive w.
  void partialSums(const glm::vec3& p, const glm::vec3& n, const CellRow* visible, bool uniform, float* sumW,
                   float* sumWV) const;

  scene::Light light_;
  int cells_ = 0;
  bool centreOnly_ = false;  // centre(): ATT is the centre's visibility, not weighed by area
  std::vector<glm::vec3> points_;
  // points_ as separate arrays, for the per-cell loops: rows of stride_ (cells_ rounded up to
  // a multiple of 8) floats, padded with copies of the row's last point.
  int stride_ = 0;
  glm::vec3 lo_{0.0f}, hi_{0.0f};  // bounds of points_ (see aboveRows)
  std::vector<float> xs_, ys_, zs_;
};

// True when p can receive light: strictly in front of the light's (one-sided) plane.
inline bool inFrontOfLight(const scene::Light& light, const glm::vec3& p) {
  return glm::dot(p - light.position, light.direction) > 0.0f;
}

}  // namespace penumbra::raytrace
