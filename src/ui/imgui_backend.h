// Dear ImGui on a GLFW window with the OpenGL 3 renderer backend (from Debian's libimgui.a).
#pragma once

struct GLFWwindow;

namespace penumbra::ui {

class ImGuiBackend {
 public:
  explicit ImGuiBackend(GLFWwindow* window);
  ~ImGuiBackend();
  ImGuiBackend(const ImGuiBackend&) = delete;
  ImGuiBackend& operator=(const ImGuiBackend&) = delete;
  void beginFrame();
  void endFrame();  // renders the draw lists into the current framebuffer
  bool wantsMouse() const;
  bool wantsKeyboard() const;
};

}  // namespace penumbra::ui
