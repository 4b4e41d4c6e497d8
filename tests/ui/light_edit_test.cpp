// Light edits keep the light valid: unit direction, up orthogonal to it, motion in its plane.
#include <gtest/gtest.h>

#include "ui/light_edit.h"

using namespace penumbra;

namespace {
void expectValid(const scene::Light& l) {
  EXPECT_NEAR(glm::length(l.direction), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::length(l.up), 1.0f, 1e-5f);
  EXPECT_NEAR(glm::dot(l.up, l.direction), 0.0f, 1e-5f);
}
}  // namespace

TEST(LightEdit, AnglesRoundTrip) {
  scene::Light l;
  ui::setDirectionAngles(l, {30.0f, -45.0f});
  expectValid(l);
  glm::vec2 a = ui::directionAngles(l);
  EXPECT_NEAR(a.x, 30.0f, 1e-3f);
  EXPECT_NEAR(a.y, -45.0f, 1e-3f);
}

TEST(LightEdit, DirectionParallelToUpPicksANewUp) {
  scene::Light l;  // up (0, 0, -1)
  ui::setDirection(l, {0.0f, 0.0f, -2.0f});
  expectValid(l);
  EXPECT_NEAR(l.direction.z, -1.0f, 1e-6f);
  ui::setDirection(l, {0.0f, 0.0f, 0.0f});  // ignored
  expectValid(l);
}

TEST(LightEdit, MoveStaysInThePlane) {
  scene::Light l;  // facing down: its plane is horizontal
  ui::moveInPlane(l, 0.5f, -0.25f);
  EXPECT_NEAR(l.position.y, 3.0f, 1e-6f);
  EXPECT_NEAR(glm::length(glm::vec2(l.position.x, l.position.z)), std::sqrt(0.5f * 0.5f + 0.25f * 0.25f), 1e-5f);
}

TEST(LightEdit, TurnKeepsItValid) {
  scene::Light l;
  ui::turnLight(l, 0.3f, -0.2f);
  expectValid(l);
  EXPECT_LT(l.direction.y, -0.9f);
  EXPECT_GT(glm::length(l.direction - glm::vec3(0, -1, 0)), 0.1f);
}
