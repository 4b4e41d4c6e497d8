# gpu: thin OpenGL 4.5 wrappers (buffers, textures, framebuffers, programs), shader loading,
# GL error reporting and timing. The only module besides render/platform/ui that includes GL.
add_library(penumbra_gpu program.cpp resources.cpp debug.cpp timing.cpp)
target_link_libraries(penumbra_gpu
  PUBLIC penumbra_core penumbra_gl
  PRIVATE penumbra_warnings)
