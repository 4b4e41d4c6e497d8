# Headless render tests: real OpenGL 4.5 on Mesa llvmpipe (or a GPU) through EGL.
penumbra_add_test(render_test
  SOURCES render_fixture.cpp hard_shadow_test.cpp unoccluded_test.cpp lam_test.cpp debug_view_test.cpp
  LIBS penumbra_render penumbra_platform penumbra_shadow
  LABELS render)
add_dependencies(render_test penumbra_shaders)

# Hard cases for every method (lam, accum, hard, pcss on the GPU; raytrace, cbrt on the CPU
# from the G-buffer): exact answers, scale, grazing and behind-the-light lights, contact,
# coincident surfaces, depth complexity, thin occluders, degenerate lights, determinism.
penumbra_add_test(hard_cases_test
  SOURCES render_fixture.cpp hard_cases_common.cpp hard_cases_test.cpp hard_cases_cpu_test.cpp scenes_accuracy_test.cpp
  LIBS penumbra_render penumbra_platform penumbra_shadow penumbra_raytrace
  LABELS render)
add_dependencies(hard_cases_test penumbra_shaders)
