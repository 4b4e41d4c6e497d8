// A GLFW window with an OpenGL 4.5 core context: the previewer's platform.
#pragma once
#include <memory>
#include <string>

#include "platform/context.h"

struct GLFWwindow;

namespace penumbra::platform {

class Window final : public Context {
 public:
  // Opens a resizable window; throws InternalError when there is no display or no 4.5 context.
  Window(int width, int height, const std::string& title);
  ~Window() override;
  Window(const Window&) = delete;
  Window& operator=(const Window&) = delete;

  void makeCurrent() override;
  std::string description() const override { return "GLFW window"; }
  bool shouldClose() const;
  void requestClose();
  void swapBuffers();
  void pollEvents();
  // Framebuffer size in pixels (may differ from the window size on HiDPI displays).
  void framebufferSize(int& width, int& height) const;
  GLFWwindow* handle() const { return window_; }

 private:
  GLFWwindow* window_ = nullptr;
};

}  // namespace penumbra::platform
