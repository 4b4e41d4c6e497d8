# render: the passes (G-buffer, light views, LAM, accumulation, PCSS, CPU traces, shading) and read-back.
add_library(penumbra_render gpu_scene.cpp depth_views.cpp lam.cpp renderer.cpp present.cpp
  debug_view.cpp cpu_pass.cpp display_cache.cpp window_target.cpp)
target_link_libraries(penumbra_render
  PUBLIC penumbra_gpu penumbra_scene penumbra_shadow penumbra_raytrace
  PRIVATE penumbra_warnings)
add_dependencies(penumbra_render penumbra_shaders)
