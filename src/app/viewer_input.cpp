// GLFW callbacks into InputEvents (the window's user pointer, which ImGui 1.86 leaves alone).
#include "app/viewer_input.h"

#include <GLFW/glfw3.h>

namespace penumbra::app {

namespace {

InputEvents& events(GLFWwindow* w) { return *static_cast<InputEvents*>(glfwGetWindowUserPointer(w)); }

void onKey(GLFWwindow* w, int key, int /*scancode*/, int action, int mods) {
  InputEvents& e = events(w);
  if (action == GLFW_PRESS || action == GLFW_REPEAT) e.pressed.push_back({key, mods});
  if (action == GLFW_PRESS) {
    e.down.insert(key);
    e.wentDown.insert(key);
  }
  if (action == GLFW_RELEASE) e.down.erase(key);
}

void onButton(GLFWwindow* w, int button, int action, int /*mods*/) {
  InputEvents& e = events(w);
  int b = button == GLFW_MOUSE_BUTTON_LEFT ? 0 : button == GLFW_MOUSE_BUTTON_RIGHT ? 1 : -1;
  if (b < 0) return;
  e.button[b] = action == GLFW_PRESS;
  if (action == GLFW_PRESS) e.pressedNow[b] = true;
}

void onCursor(GLFWwindow* w, double x, double y) {
  InputEvents& e = events(w);
  glm::dvec2 now(x, y);
  glm::vec2 d = e.cursorKnown ? glm::vec2(now - e.cursor) : glm::vec2(0.0f);
  e.cursor = now;
  e.cursorKnown = true;
  const bool light = e.down.count(GLFW_KEY_L) > 0;
  for (int b = 0; b < 2; ++b)
    if (e.button[b]) (light ? e.lightDrag[b] : e.drag[b]) += d;
}

void onScroll(GLFWwindow* w, double /*dx*/, double dy) {
  InputEvents& e = events(w);
  (e.down.count(GLFW_KEY_L) ? e.lightScroll : e.scroll) += static_cast<float>(dy);
}

void onDrop(GLFWwindow* w, int count, const char** paths) {
  for (int i = 0; i < count; ++i) events(w).drops.emplace_back(paths[i]);
}

}  // namespace

void InputEvents::beginFrame() {
  pressed.clear();
  wentDown.clear();
  scroll = lightScroll = 0.0f;
  drag[0] = drag[1] = lightDrag[0] = lightDrag[1] = glm::vec2(0.0f);
  pressedNow[0] = pressedNow[1] = false;
  drops.clear();
}

void installInputCallbacks(GLFWwindow* window, InputEvents* e) {
  glfwSetWindowUserPointer(window, e);
  glfwSetKeyCallback(window, onKey);
  glfwSetMouseButtonCallback(window, onButton);
  glfwSetCursorPosCallback(window, onCursor);
  glfwSetScrollCallback(window, onScroll);
  glfwSetDropCallback(window, onDrop);
}

}  // namespace penumbra::app
