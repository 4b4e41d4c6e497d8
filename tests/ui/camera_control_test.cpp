// Camera control: orbit keeps the distance to the target, look keeps the position, walking
// moves both, pitch stays off the poles, and nothing moves without input.
#include <gtest/gtest.h>

#include "ui/camera_control.h"

using namespace penumbra;

namespace {
scene::Camera camera() {
  scene::Camera c;
  c.position = {2.0f, 2.0f, 3.0f};
  c.target = {0.0f, 0.5f, 0.0f};
  return c;
}
}  // namespace

TEST(CameraControl, NoInputNoMove) {
  scene::Camera c = camera();
  EXPECT_FALSE(ui::updateCamera(c, {}, 1.0f));
  EXPECT_EQ(c.position, camera().position);
}

TEST(CameraControl, OrbitKeepsTheDistanceAndTarget) {
  scene::Camera c = camera();
  float d0 = glm::length(c.position - c.target);
  ui::CameraInput in;
  in.orbitDx = 120.0f;
  in.orbitDy = -40.0f;
  EXPECT_TRUE(ui::updateCamera(c, in, 5.0f));
  EXPECT_NEAR(glm::length(c.position - c.target), d0, 1e-4f);
  EXPECT_EQ(c.target, camera().target);
  EXPECT_GT(glm::length(c.position - camera().position), 0.1f);
}

TEST(CameraControl, LookKeepsThePosition) {
  scene::Camera c = camera();
  float d0 = glm::length(c.position - c.target);
  ui::CameraInput in;
  in.lookDx = 100.0f;  // right: the view turns right
  EXPECT_TRUE(ui::updateCamera(c, in, 5.0f));
  EXPECT_EQ(c.position, camera().position);
  EXPECT_NEAR(glm::length(c.position - c.target), d0, 1e-4f);
  glm::vec3 before = glm::normalize(camera().target - camera().position), after = glm::normalize(c.target - c.position);
  glm::vec3 right = glm::cross(before, glm::vec3(0, 1, 0));
  EXPECT_GT(glm::dot(after - before, right), 0.0f);
}

TEST(CameraControl, PitchIsClampedOffThePoles) {
  scene::Camera c = camera();
  ui::CameraInput in;
  in.orbitDy = 1e5f;
  ui::updateCamera(c, in, 5.0f);
  glm::vec3 off = glm::normalize(c.position - c.target);
  EXPECT_LE(std::asin(off.y), ui::kMaxPitch + 1e-4f);
  EXPECT_TRUE(std::isfinite(c.position.x));
  in = {};
  in.lookDy = -1e5f;  // look straight up, as far as allowed
  ui::updateCamera(c, in, 5.0f);
  glm::vec3 dir = glm::normalize(c.target - c.position);
  EXPECT_LE(std::asin(dir.y), ui::kMaxPitch + 1e-4f);
}

TEST(CameraControl, WalkMovesPositionAndTargetTogetherScaledByShiftAndTime) {
  scene::Camera c = camera();
  ui::CameraInput in;
  in.walk = {0.0f, 0.0f, 1.0f};
  in.dt = 0.5f;
  ui::updateCamera(c, in, 10.0f);
  glm::vec3 moved = c.position - camera().position;
  EXPECT_NEAR(glm::length(moved), 10.0f * 0.3f * 0.5f, 1e-4f);
  EXPECT_NEAR(glm::length((c.target - camera().target) - moved), 0.0f, 1e-5f);
  scene::Camera f = camera();
  in.fast = true;
  ui::updateCamera(f, in, 10.0f);
  EXPECT_NEAR(glm::length(f.position - camera().position), 4.0f * glm::length(moved), 1e-3f);
}

TEST(CameraControl, ScrollDolliesTowardsTheTarget) {
  scene::Camera c = camera();
  ui::CameraInput in;
  in.scroll = 2.0f;
  ui::updateCamera(c, in, 1.0f);
  EXPECT_NEAR(glm::length(c.position - c.target), 0.81f * glm::length(camera().position - camera().target), 1e-4f);
}
