// Window over GLFW 3.3 (X11).
#include <GLFW/glfw3.h>

#include <cstdio>

#include "core/error.h"
#include "platform/window.h"

namespace penumbra::platform {

namespace {
void onGlfwError(int code, const char* msg) { std::fprintf(stderr, "penumbra: GLFW error %d: %s\n", code, msg); }
}  // namespace

Window::Window(int width, int height, const std::string& title) {
  glfwSetErrorCallback(onGlfwError);
  if (!glfwInit()) throw InternalError("GLFW: cannot initialize (is DISPLAY set?)");
  glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
  glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
  glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
  glfwWindowHint(GLFW_OPENGL_FORWARD_COMPAT, GLFW_TRUE);
  glfwWindowHint(GLFW_RESIZABLE, GLFW_TRUE);
  window_ = glfwCreateWindow(width, height, title.c_str(), nullptr, nullptr);
  if (!window_) {
    glfwTerminate();
    throw InternalError("GLFW: cannot create an OpenGL 4.5 core window");
  }
  glfwMakeContextCurrent(window_);
  glfwSwapInterval(0);  // frame times are measured, not vsync-limited
}

Window::~Window() {
  if (window_) glfwDestroyWindow(window_);
  glfwTerminate();
}

void Window::makeCurrent() { glfwMakeContextCurrent(window_); }
bool Window::shouldClose() const { return glfwWindowShouldClose(window_); }
void Window::requestClose() { glfwSetWindowShouldClose(window_, GLFW_TRUE); }
void Window::swapBuffers() { glfwSwapBuffers(window_); }
void Window::pollEvents() { glfwPollEvents(); }
void Window::framebufferSize(int& w, int& h) const { glfwGetFramebufferSize(window_, &w, &h); }

}  // namespace penumbra::platform
