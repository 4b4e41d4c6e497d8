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
float plainIrradianceRatio(const LightCells& cells, const glm::vec3& p, const glm::vec3& n, const CellRow* above,
                           const CellRow* visible) {
  int visibleCount = 0, aboveCount = 0;
  for (int c = 0; c < cells.count(); ++c) visibleCount += cellBit(visible, cells.cells(), c);
  for (int c = 0; c < cells.count(); ++c) aboveCount += cellBit(above, cells.cells(), c);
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
  if (visibleCount == aboveCount) return 1.0f;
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
    EXPECT_EQ(c.summarize({0.0f, 0.0f, 0.0f}, {0.0f, 1.0f, 0.0f}, above, visible).attenuation, 1.0f);
    // On a wall facing +x 0.1 m short of the centre, which keeps about half of the area
    // lights above it: the centre's visibility, not weighed by that area (a hard shadow).
    const glm::vec3 wallP(0.2f, 1.0f, -0.2f), wallN(1.0f, 0.0f, 0.0f);
    c.aboveRows(wallP, wallN, above);
    ASSERT_EQ(above[0], CellRow(1));
    if (l.isArea()) {
      ASSERT_LT(scene::areaFractionAboveHorizon(l, glm::dvec3(wallP), glm::dvec3(wallN)), 0.7);
    }
    EXPECT_EQ(c.summarize(wallP, wallN, above, visible).attenuation, 1.0f);
  }
}

// The ratio estimator: ATT is the visible fraction of the cells above the receiver's horizon
// times the exact fraction of the light's area above it, so an unoccluded receiver whose
// horizon cuts the light gets that fraction exactly, whatever share of the cells lies above.
TEST(LightCells, AttenuationIsTheVisibleShareOfTheCellsAboveTheHorizonTimesTheAreaAboveIt) {
  // A 2 x 2 m light facing down at y = 2.5; walls facing -x at x = 0.8 and x = -0.55 keep the
  // part with x < 0.8 (0.9 of the area) and x < -0.55 (0.225).
  const scene::Light light = testing::rectLight({0.0f, 2.5f, 0.0f}, {2.0f, 2.0f});
  for (const float wallX : {0.8f, -0.55f}) {
    const double exact = (wallX + 1.0) / 2.0;
    for (const int side : {4, 5, 16}) {
      const LightCells cells(light, side, 3);
      const glm::vec3 p(wallX, 1.0f, 0.0f), n(-1.0f, 0.0f, 0.0f);
      std::vector<CellRow> above(side), visible(side);
      cells.aboveRows(p, n, above.data());
      int aboveCount = 0;
      for (int k = 0; k < cells.count(); ++k) aboveCount += cellBit(above.data(), side, k);
      ASSERT_GT(aboveCount, 0);
      ASSERT_LT(aboveCount, cells.count());
      LightCells::Summary s = cells.summarize(p, n, above.data(), above.data());  // all visible
      EXPECT_EQ(s.visibleAbove, 1.0f);
      EXPECT_NEAR(s.attenuation, exact, 1e-6) << side << " cells per side, " << aboveCount << " above";
      // Every other cell above blocked: the visible share of them times the area above.
      int kept = 0;
      for (int k = 0; k < cells.count(); ++k)
        if (cellBit(above.data(), side, k) && (kept++ % 2 == 1)) visible[k / side] |= CellRow(1) << (k % side);
      int visibleCount = 0;
      for (int k = 0; k < cells.count(); ++k) visibleCount += cellBit(visible.data(), side, k);
      s = cells.summarize(p, n, above.data(), visible.data());
      EXPECT_FLOAT_EQ(s.visibleAbove, static_cast<float>(visibleCount) / static_cast<float>(aboveCount));
      EXPECT_NEAR(s.attenuation, exact * visibleCount / aboveCount, 1e-6);
    }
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
      // Visibility: random cells of those above, then all of them and none (the early-out rows).
      for (int y = 0; y < c; ++y) visible[y] = (CellRow(rng()) << 32 | rng()) & above[y];
      if (trial % 7 == 1) visible = above;
      if (trial % 7 == 2) std::fill(visible.begin(), visible.end(), 0);
      const float plain = plainIrradianceRatio(cells, p, n, above.data(), visible.data());
      int visibleCount = 0, aboveCount = 0;
      for (int k = 0; k < cells.count(); ++k) visibleCount += cellBit(visible.data(), c, k);
      for (int k = 0; k < cells.count(); ++k) aboveCount += cellBit(above.data(), c, k);
      const float plainVisibleAbove =
          aboveCount > 0 ? static_cast<float>(visibleCount) / static_cast<float>(aboveCount) : 0.0f;
      const double areaAbove = scene::areaFractionAboveHorizon(cells.light(), glm::dvec3(p), glm::dvec3(n));
      // With the CPU's extensions (AVX2 sums and POPCNT, where it has them) and without.
      for (bool extensions : {true, false}) {
        LightCells::useCpuExtensions(extensions);
        const LightCells::Summary s = cells.summarize(p, n, above.data(), visible.data());
        mismatchedRatio += s.irradianceRatio != plain;
        mismatchedAttenuation += s.visibleAbove != plainVisibleAbove;
        mismatchedAttenuation += !(std::abs(s.attenuation - plainVisibleAbove * areaAbove) <= 1e-6);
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
