# platform: the GL context behind one interface: headless EGL, or a GLFW window.
# device_choice: the EGL device order, pure (no EGL, no GL), unit-tested on its own.
add_library(penumbra_device_choice device_choice.cpp)
target_link_libraries(penumbra_device_choice PUBLIC penumbra_core PRIVATE penumbra_warnings)
add_library(penumbra_platform egl_context.cpp glfw_window.cpp)
target_link_libraries(penumbra_platform
  PUBLIC penumbra_core penumbra_gl glfw penumbra_device_choice
  PRIVATE penumbra_warnings)
