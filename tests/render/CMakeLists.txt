# Headless render tests: real OpenGL 4.5 on Mesa llvmpipe (or a GPU) through EGL.
penumbra_add_test(render_test
  SOURCES render_fixture.cpp hard_shadow_test.cpp unoccluded_test.cpp lam_test.cpp
  LIBS penumbra_render penumbra_platform penumbra_shadow
  LABELS render)
add_dependencies(render_test penumbra_shaders)
