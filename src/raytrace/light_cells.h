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

  int cells() const { return cells_; }
  int count() const { return cells_ * cells_; }
  const std::vector<glm::vec3>& points() const { return points_; }  // world space, metres
  const scene::Light& light() const { return light_; }

  // The cells a shadow ray from p can reach: those whose sample lies strictly above the plane
  // through p with unit normal n (not belowSurface, shadow_tracer.h, with its very float
  // operations, so the two agree bit for bit), as cells() rows of cell bits into `above`.
  void aboveRows(const glm::vec3& p, const glm::vec3& n, CellRow* above) const;

  // Attenuation and irradiance ratio of a pixel from its visibility image (cells() rows of
  // cell bits, 1 = visible).
  struct Summary {
    float attenuation = 0.0f;
    float irradianceRatio = 0.0f;
  };
  // p: receiver point (in front of the light), n: its unit normal. ratio = sum w_c V_c /
  // sum w_c with w_c = max(cos_i, 0) max(cos_l, 0) / r^2 for cell c's sample; 0 when every
  // w_c is 0 (the light below p's horizon).
  Summary summarize(const glm::vec3& p, const glm::vec3& n, const CellRow* visible) const;

 private:
  // Row y's weights max(n.d, 0) / r^4 into w[0..cells()) (see summarize).
  void rowWeights(const glm::vec3& p, const glm::vec3& n, int y, float* w) const;

  scene::Light light_;
  int cells_ = 0;
  std::vector<glm::vec3> points_;
  std::vector<float> xs_, ys_, zs_;  // points_ as separate arrays, for the per-cell loops
};

// True when p can receive light: strictly in front of the light's (one-sided) plane.
inline bool inFrontOfLight(const scene::Light& light, const glm::vec3& p) {
  return glm::dot(p - light.position, light.direction) > 0.0f;
}

}  // namespace penumbra::raytrace
