// GLFW callbacks into InputEvents (the window's user pointer, which ImGui 1.86 leaves alone).
#include "ui/input_events.h"

#include <GLFW/glfw3.h>

namespace penumbra::ui {

namespace {

InputEvents& events(GLFWwindow* w) { return *static_cast<InputEvents*>(glfwGetWindowUserPointer(w)); }

void onKey(GLFWwindow* w, int key, int /*scancode*/, int action, int mods) { events(w).onKey(key, action, mods); }
void onButton(GLFWwindow* w, int button, int action, int /*mods*/) { events(w).onButton(button, action); }
void onCursor(GLFWwindow* w, double x, double y) { events(w).onCursor(x, y); }
void onScroll(GLFWwindow* w, double /*dx*/, double dy) { events(w).onScroll(dy); }
void onDrop(GLFWwindow* w, int count, const char** paths) {
  for (int i = 0; i < count; ++i) events(w).onDrop(paths[i]);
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

void InputEvents::onKey(int key, int action, int mods) {
  if (action == GLFW_PRESS || action == GLFW_REPEAT) pressed.push_back({key, mods});
  if (action == GLFW_PRESS) {
    down.insert(key);
    wentDown.insert(key);
  }
  if (action == GLFW_RELEASE) down.erase(key);
}

void InputEvents::onButton(int glfwButton, int action) {
  const int b = glfwButton == GLFW_MOUSE_BUTTON_LEFT ? 0 : glfwButton == GLFW_MOUSE_BUTTON_RIGHT ? 1 : -1;
  if (b < 0) return;
  button[b] = action == GLFW_PRESS;
  if (action == GLFW_PRESS) pressedNow[b] = true;
}

void InputEvents::onCursor(double x, double y) {
  const glm::dvec2 now(x, y);
  const glm::vec2 d = cursorKnown ? glm::vec2(now - cursor) : glm::vec2(0.0f);
  cursor = now;
  cursorKnown = true;
  const bool light = down.count(GLFW_KEY_L) > 0;
  for (int b = 0; b < 2; ++b)
    if (button[b]) (light ? lightDrag[b] : drag[b]) += d;
}

void InputEvents::onScroll(double dy) { (down.count(GLFW_KEY_L) ? lightScroll : scroll) += static_cast<float>(dy); }

void InputEvents::onDrop(const std::string& path) { drops.push_back(path); }

void installInputCallbacks(GLFWwindow* window, InputEvents* e) {
  glfwSetWindowUserPointer(window, e);
  glfwSetKeyCallback(window, onKey);
  glfwSetMouseButtonCallback(window, onButton);
  glfwSetCursorPosCallback(window, onCursor);
  glfwSetScrollCallback(window, onScroll);
  glfwSetDropCallback(window, onDrop);
}

}  // namespace penumbra::ui
