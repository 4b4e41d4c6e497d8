// The previewer's raw input (ui/input_events.h): nothing lost between frames, motion summed,
// and motion while L is held kept apart for the light.
#include "ui/input_events.h"

#include <GLFW/glfw3.h>
#include <gtest/gtest.h>

namespace penumbra::ui {
namespace {

TEST(InputEvents, APressAndReleaseWithinOneFrameStillCounts) {
  InputEvents e;
  e.beginFrame();
  e.onKey(GLFW_KEY_W, GLFW_PRESS, 0);
  e.onKey(GLFW_KEY_W, GLFW_RELEASE, 0);
  EXPECT_TRUE(e.held(GLFW_KEY_W));  // went down this frame
  ASSERT_EQ(e.pressed.size(), 1u);
  EXPECT_EQ(e.pressed[0].key, GLFW_KEY_W);
  e.beginFrame();
  EXPECT_FALSE(e.held(GLFW_KEY_W));
  EXPECT_TRUE(e.pressed.empty());
  e.onKey(GLFW_KEY_A, GLFW_PRESS, GLFW_MOD_SHIFT);
  e.onKey(GLFW_KEY_A, GLFW_REPEAT, GLFW_MOD_SHIFT);
  e.beginFrame();
  EXPECT_TRUE(e.held(GLFW_KEY_A));  // still down in the next frame
  EXPECT_TRUE(e.pressed.empty());
  e.onKey(GLFW_KEY_A, GLFW_REPEAT, GLFW_MOD_SHIFT);
  ASSERT_EQ(e.pressed.size(), 1u);  // repeats are presses
  EXPECT_EQ(e.pressed[0].mods, GLFW_MOD_SHIFT);
}

TEST(InputEvents, MotionIsSummedPerButtonAndSplitByTheLightKey) {
  InputEvents e;
  e.onCursor(100, 100);  // the first position moves nothing
  e.onButton(GLFW_MOUSE_BUTTON_LEFT, GLFW_PRESS);
  EXPECT_TRUE(e.pressedNow[0]);
  e.onCursor(110, 95);
  e.onCursor(130, 90);
  EXPECT_EQ(e.drag[0], glm::vec2(30, -10));
  EXPECT_EQ(e.drag[1], glm::vec2(0, 0));
  e.onKey(GLFW_KEY_L, GLFW_PRESS, 0);
  e.onCursor(140, 90);
  e.onScroll(2.0);
  e.onKey(GLFW_KEY_L, GLFW_RELEASE, 0);  // released in the same frame: the motion stays the light's
  e.onScroll(-1.0);
  EXPECT_EQ(e.lightDrag[0], glm::vec2(10, 0));
  EXPECT_EQ(e.drag[0], glm::vec2(30, -10));
  EXPECT_EQ(e.lightScroll, 2.0f);
  EXPECT_EQ(e.scroll, -1.0f);
  e.onButton(GLFW_MOUSE_BUTTON_LEFT, GLFW_RELEASE);
  e.onCursor(200, 200);  // no button: no drag
  e.onButton(GLFW_MOUSE_BUTTON_MIDDLE, GLFW_PRESS);  // not used
  e.onDrop("/tmp/a.gltf");
  EXPECT_EQ(e.drag[0], glm::vec2(30, -10));
  EXPECT_EQ(e.drops, std::vector<std::string>{"/tmp/a.gltf"});
  e.beginFrame();
  EXPECT_EQ(e.drag[0], glm::vec2(0, 0));
  EXPECT_EQ(e.lightDrag[0], glm::vec2(0, 0));
  EXPECT_EQ(e.scroll, 0.0f);
  EXPECT_FALSE(e.pressedNow[0]);
  EXPECT_TRUE(e.drops.empty());
  EXPECT_FALSE(e.button[0]);
  EXPECT_EQ(e.cursor, glm::dvec2(200, 200));  // the position is kept across frames
}

}  // namespace
}  // namespace penumbra::ui
