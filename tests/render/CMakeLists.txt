# Headless render tests: real OpenGL 4.5 on Mesa llvmpipe (or a GPU) through EGL.
penumbra_add_test(render_test
  SOURCES render_fixture.cpp hard_shadow_test.cpp unoccluded_test.cpp lam_test.cpp debug_view_test.cpp layout_test.cpp
    shade_pass_test.cpp
  LIBS penumbra_render penumbra_platform penumbra_shadow
  LABELS render)
add_dependencies(render_test penumbra_shaders)

# Hard cases for every method (lam, accum, hard, pcss on the GPU; raytrace, cbrt on the CPU
# from the G-buffer): exact answers, scale, grazing and behind-the-light lights, contact,
# coincident surfaces, depth complexity, thin occluders, degenerate lights, determinism.
penumbra_add_test(hard_cases_test
  SOURCES render_fixture.cpp hard_cases_common.cpp hard_cases_test.cpp hard_cases_cpu_test.cpp scenes_accuracy_test.cpp
    horizon_test.cpp receiver_plane_test.cpp single_sided_test.cpp geometry_detail_test.cpp
  LIBS penumbra_render penumbra_platform penumbra_shadow penumbra_raytrace
  LABELS render)
add_dependencies(hard_cases_test penumbra_shaders)

# Small detail in a big world and scenes far from the origin, every method.
penumbra_add_test(stability_render_test
  SOURCES render_fixture.cpp hard_cases_common.cpp stability_render_test.cpp
  LIBS penumbra_render penumbra_platform penumbra_shadow penumbra_raytrace raytrace_test_scenes
  LABELS render)
add_dependencies(stability_render_test penumbra_shaders)

# Lights in rooms: a closed room under a ceiling panel, every method against the double tracer.
penumbra_add_test(room_test
  SOURCES render_fixture.cpp hard_cases_common.cpp room_test.cpp
  LIBS penumbra_render penumbra_platform penumbra_shadow penumbra_raytrace raytrace_test_scenes
  LABELS render)
add_dependencies(room_test penumbra_shaders)

# Several area lights: every method per light against the double tracer, the colour as the sum
# of each light's term, the per-light plan (view culling, progressive build, memory budget).
penumbra_add_test(two_lights_test
  SOURCES render_fixture.cpp hard_cases_common.cpp two_lights_test.cpp
  LIBS penumbra_render penumbra_platform penumbra_shadow penumbra_raytrace raytrace_test_scenes
  LABELS render)
add_dependencies(two_lights_test penumbra_shaders)

# Not a test: prints the README's stability table (run by hand on scenes/hard/*.json).
add_executable(stability_table stability_table.cpp render_fixture.cpp hard_cases_common.cpp)
target_link_libraries(stability_table PRIVATE penumbra_render penumbra_platform penumbra_shadow penumbra_raytrace
  raytrace_test_scenes GTest::gtest penumbra_warnings)
add_dependencies(stability_table penumbra_shaders)
target_compile_definitions(stability_table PRIVATE
  PENUMBRA_SOURCE_DIR="${CMAKE_SOURCE_DIR}" PENUMBRA_BINARY_DIR="${CMAKE_BINARY_DIR}")
