// LightCells' vectorized per-cell loops and bit counts against the plain formulas they compute: bit for bit.
#include "raytrace/light_cells.h"

#include <gtest/gtest.h>

#include <limits>
#include <random>

#include "raytrace/shadow_tracer.h"
#include "test_scenes.h"

namespace penumbra::raytrace {
namespace {

// summarize()'s irradiance ratio written out cell by cell: the formula its loops vectorize
// (cell (x, y) into partial sum x % kSumLanes, in row-major order, then sumLanes).
float plainIrradianceRatio(const LightCells& cells, const glm::vec3& p, const glm::vec3& n, const CellRow* visible) {
  int visibleCount = 0;
  for (int c = 0; c < cells.count(); ++c) visibleCount += cellBit(visible, cells.cells(), c);
  float lanesW[LightCells::kSumLanes] = {}, lanesWV[LightCells::kSumLanes] = {};
  for (int c = 0; c < cells.count(); ++c) {
    const glm::vec3 d = cells.points()[c] - p;
    const float r2 = d.x * d.x + d.y * d.y + d.z * d.z;
    const float w = std::max(n.x * d.x + n.y * d.y + n.z * d.z, 0.0f) / std::max(r2 * r2, std::numeric_limits<float>::min());
    const int lane = (c % cells.cells()) % LightCells::kSumLanes;
    lanesW[lane] += w;
    lanesWV[lane] += cellBit(visible, cells.cells(), c) ? w : 0.0f;
  }
  const float sumW = LightCells::sumLanes(lanesW), sumWV = LightCells::sumLanes(lanesWV);
  if (!(sumW > 0.0f) || visibleCount == 0) return 0.0f;
  if (visibleCount == cells.count()) return 1.0f;
  const float ratio = sumWV / sumW;
  return std::isfinite(ratio) ? std::clamp(ratio, 0.0f, 1.0f) : 0.0f;
}

// LightCells::centre: one cell, at the light's centre, for rect, disk and point lights alike
// (a jittered single cell would shift a hard shadow by up to half the light).
TEST(LightCells, TheCentreIsOneCellAtTheLightsPosition) {
  scene::Light rect = testing::rectLight({0.3f, 2.5f, -0.2f}, {2.0f, 1.0f});
  scene::Light disk = rect, point = rect;
  disk.type = scene::LightType::kDisk;
  disk.radius = 0.7f;
  point.type = scene::LightType::kPoint;
  for (const scene::Light& l : {rect, disk, point}) {
    const LightCells c = LightCells::centre(l);
    ASSERT_EQ(c.count(), 1);
    EXPECT_EQ(c.points()[0], l.position);
    EXPECT_EQ(c.pointsLo(), l.position);
    EXPECT_EQ(c.pointsHi(), l.position);
    // Seen from below the light, its one cell is above the plane and, visible, is the whole light.
    CellRow above[1], visible[1] = {1};
    c.aboveRows({0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, above);
    EXPECT_EQ(above[0], CellRow(1));
    EXPECT_EQ(c.summarize({0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, visible).attenuation, 1.0f);
  }
}

TEST(LightCells, VectorizedLoopsMatchThePlainFormulas) {
  std::mt19937 rng(7);
  std::uniform_real_distribution<float> u(-1.0f, 1.0f);
  for (int cellsPerSide : {1, 3, 4, 7, 16, 33, 64}) {
    LightCells cells(testing::rectLight({0.0f, 2.5f, 0.0f}, {2.0f, 2.0f}), cellsPerSide, 1);
    const int c = cellsPerSide;
    int mismatchedAbove = 0, mismatchedRatio = 0, mismatchedAttenuation = 0;
    for (int trial = 0; trial < 500; ++trial) {
      // Receivers under the light and up to its plane, normals every way (many cells grazing).
      const glm::vec3 p(2.0f * u(rng), 1.25f + 1.25f * u(rng), 2.0f * u(rng));
      glm::vec3 n = glm::normalize(glm::vec3(u(rng), u(rng), u(rng)) + glm::vec3(0.0f, 0.2f, 0.0f));
      if (trial % 5 == 0) n = {0.0f, 0.0f, 1.0f};  // a wall: half the light on each side
      if (trial % 11 == 3) n = {0.0f, 1.0f, 0.0f};  // a floor: the whole light above (one bound)
      if (trial % 11 == 4) n = {0.0f, -1.0f, 0.0f};  // a ceiling: the whole light below
      std::vector<CellRow> above(c), visible(c);
      cells.aboveRows(p, n, above.data());
      for (int k = 0; k < cells.count(); ++k)
        mismatchedAbove += cellBit(above.data(), c, k) == belowSurface(p, n, cells.points()[k]);
      // Visibility: random, then all and none (the early-out rows).
      for (int y = 0; y < c; ++y) visible[y] = (CellRow(rng()) << 32 | rng()) & rowMask(c);
      if (trial % 7 == 1) std::fill(visible.begin(), visible.end(), rowMask(c));
      if (trial % 7 == 2) std::fill(visible.begin(), visible.end(), 0);
      const float plain = plainIrradianceRatio(cells, p, n, visible.data());
      int visibleCount = 0;
      for (int k = 0; k < cells.count(); ++k) visibleCount += cellBit(visible.data(), c, k);
      const float plainAttenuation = static_cast<float>(visibleCount) / static_cast<float>(cells.count());
      // With the CPU's extensions (AVX2 sums and POPCNT, where it has them) and without.
      for (bool extensions : {true, false}) {
        LightCells::useCpuExtensions(extensions);
        const LightCells::Summary s = cells.summarize(p, n, visible.data());
        mismatchedRatio += s.irradianceRatio != plain;
        mismatchedAttenuation += s.attenuation != plainAttenuation;
      }
      LightCells::useCpuExtensions(true);
    }
    EXPECT_EQ(mismatchedAbove, 0) << c << " cells per side";
    EXPECT_EQ(mismatchedRatio, 0) << c << " cells per side";
    EXPECT_EQ(mismatchedAttenuation, 0) << c << " cells per side";
  }
}

}  // namespace
}  // namespace penumbra::raytrace
