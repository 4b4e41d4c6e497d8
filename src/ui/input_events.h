// The previewer's raw input, collected by GLFW callbacks between frames so that nothing is
// lost when a frame takes long (a key pressed and released within one frame still counts,
// mouse motion is summed). Installed before ImGui's backend, which chains to these callbacks.
#pragma once
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "core/math.h"

struct GLFWwindow;

namespace penumbra::ui {

struct InputEvents {
  struct Key {
    int key;   // GLFW_KEY_*
    int mods;  // GLFW_MOD_*
  };
  std::vector<Key> pressed;        // this frame's presses (and repeats), in order
  std::set<int> down;              // keys held now
  std::set<int> wentDown;          // keys that went down this frame (held for this frame at least)
  // Motion and wheel are split by whether the light key (L) was held when they happened, so
  // that releasing L in the same frame as the last motion does not hand it to the camera.
  float scroll = 0.0f, lightScroll = 0.0f;  // wheel steps this frame
  glm::vec2 drag[2] = {glm::vec2(0.0f), glm::vec2(0.0f)};       // cursor motion with left / right held, pixels
  glm::vec2 lightDrag[2] = {glm::vec2(0.0f), glm::vec2(0.0f)};  // the same while L was held
  bool button[2] = {false, false};     // left / right held now
  bool pressedNow[2] = {false, false}; // went down this frame
  std::vector<std::string> drops;  // files dropped on the window this frame
  glm::dvec2 cursor{0.0};          // last cursor position, window pixels
  bool cursorKnown = false;

  // Clears what is per frame; call before glfwPollEvents.
  void beginFrame();
  // One event each, as GLFW reports it (GLFW_PRESS / GLFW_REPEAT / GLFW_RELEASE, GLFW_MOUSE_BUTTON_*,
  // window pixels, wheel steps): what the callbacks below call, and the tests.
  void onKey(int key, int action, int mods);
  void onButton(int button, int action);
  void onCursor(double x, double y);
  void onScroll(double dy);
  void onDrop(const std::string& path);
  bool held(int key) const { return down.count(key) > 0 || wentDown.count(key) > 0; }
};

// Routes the window's key, mouse button, cursor, scroll and drop callbacks into `events`
// (which must outlive the window's callbacks). Call before creating the ImGui backend.
void installInputCallbacks(GLFWwindow* window, InputEvents* events);

}  // namespace penumbra::ui
