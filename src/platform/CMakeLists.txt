# platform: the GL context behind one interface: headless EGL, or a GLFW window.
add_library(penumbra_platform egl_context.cpp glfw_window.cpp)
target_link_libraries(penumbra_platform
  PUBLIC penumbra_core penumbra_gl glfw
  PRIVATE penumbra_warnings)
