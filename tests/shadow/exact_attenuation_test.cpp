// exactAttenuationParallel against hand-computed values.
#include "shadow/exact_attenuation.h"

#include <gtest/gtest.h>

namespace penumbra::shadow {
namespace {

// 1 x 1 m rect light at y = 3 facing down.
scene::Light rectLight() {
  scene::Light l;
  l.type = scene::LightType::kRect;
  l.position = {0, 3, 0};
  l.direction = {0, -1, 0};
  l.up = {0, 0, -1};
  l.size = {1, 1};
  return l;
}

// Axis-aligned square of side `side` centred at (cx, y, cz).
std::vector<glm::vec3> square(float cx, float y, float cz, float side) {
  float h = 0.5f * side;
  return {{cx - h, y, cz - h}, {cx + h, y, cz - h}, {cx + h, y, cz + h}, {cx - h, y, cz + h}};
}

TEST(ExactAttenuation, FullyLitWhenTheShadowMissesTheLight) {
  // Occluder far to the side: its projection from p lands off the light.
  EXPECT_FLOAT_EQ(exactAttenuationParallel(rectLight(), square(3, 1, 0, 1), {0, 0, 0}), 1.0f);
}

TEST(ExactAttenuation, UmbraUnderALargeOccluder) {
  // From p = 0, a 1 m square at y = 1 (2 m below the light, 3 m above p) projects with scale
  // 3 / (3 - 2) = 3 to a 3 m square: it covers the whole light.
  EXPECT_FLOAT_EQ(exactAttenuationParallel(rectLight(), square(0, 1, 0, 1), {0, 0, 0}), 0.0f);
}

TEST(ExactAttenuation, HalfCovered) {
  // Occluder at y = 1.5 (halfway): the projection from p = 0 scales by 2. A square of side 0.5
  // centred at x = 0.25 projects to x in [0, 1], z in [-0.5, 0.5]: half of the light.
  EXPECT_NEAR(exactAttenuationParallel(rectLight(), square(0.25f, 1.5f, 0, 0.5f), {0, 0, 0}), 0.5f, 1e-6f);
  // A quarter: also offset in z.
  EXPECT_NEAR(exactAttenuationParallel(rectLight(), square(0.25f, 1.5f, 0.25f, 0.5f), {0, 0, 0}), 0.75f, 1e-6f);
}

TEST(ExactAttenuation, OffsetReceiver) {
  // p = (1, 0, 0), occluder of side 0.5 at y = 1.5 centred at x = 0.75 (z = 0): the projection
  // is centred at 1 + 2 * (0.75 - 1) = 0.5, width 1: x in [0, 1] -> half of the light.
  EXPECT_NEAR(exactAttenuationParallel(rectLight(), square(0.75f, 1.5f, 0, 0.5f), {1, 0, 0}), 0.5f, 1e-6f);
  // Winding does not matter.
  auto q = square(0.75f, 1.5f, 0, 0.5f);
  std::reverse(q.begin(), q.end());
  EXPECT_NEAR(exactAttenuationParallel(rectLight(), q, {1, 0, 0}), 0.5f, 1e-6f);
}

TEST(ExactAttenuation, OccluderNotBetweenAndPointBehindTheLight) {
  EXPECT_FLOAT_EQ(exactAttenuationParallel(rectLight(), square(0, 4, 0, 1), {0, 0, 0}), 1.0f);   // above the light
  EXPECT_FLOAT_EQ(exactAttenuationParallel(rectLight(), square(0, -1, 0, 1), {0, 0, 0}), 1.0f);  // below p
  EXPECT_FLOAT_EQ(exactAttenuationParallel(rectLight(), square(0, 1, 0, 1), {0, 4, 0}), 0.0f);   // p behind
}

}  // namespace
}  // namespace penumbra::shadow
