add_library(raytrace_test_scenes STATIC test_scenes.cpp double_tracer.cpp)
target_link_libraries(raytrace_test_scenes PUBLIC penumbra_raytrace GTest::gtest PRIVATE penumbra_warnings)

penumbra_add_test(raytrace_test
  SOURCES embree_scene_test.cpp reference_test.cpp image_tracer_test.cpp cbrt_test.cpp coherence_sampler_test.cpp
    light_cells_test.cpp shaft_test.cpp queue_sampler.cpp
  LIBS raytrace_test_scenes penumbra_raytrace penumbra_shadow LABELS unit)
# shadow/shadow_region held to the double-precision tracer: no shadowed point outside it.
penumbra_add_test(region_coverage_test SOURCES region_coverage_test.cpp
  LIBS raytrace_test_scenes penumbra_shadow LABELS unit)
penumbra_add_test(raytrace_stability_test SOURCES stability_test.cpp
  LIBS raytrace_test_scenes penumbra_raytrace LABELS unit)

# Not a test: prints rays and timings side by side (run by hand).
add_executable(raytrace_bench raytrace_bench.cpp)
target_link_libraries(raytrace_bench PRIVATE raytrace_test_scenes penumbra_raytrace penumbra_warnings)
