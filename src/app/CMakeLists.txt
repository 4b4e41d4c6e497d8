# app: main, the command line, the modes (view, render, plan, bench). Builds build/penumbra.
add_executable(penumbra main.cpp options.cpp render_command.cpp view_command.cpp
  stats_json.cpp cpu_shadow.cpp plan_command.cpp progress_bar.cpp
  bench_command.cpp output_paths.cpp compare_command.cpp
  init_test_command.cpp merge_command.cpp tiles.cpp)
# The previewer (penumbra view): app/viewer.h and its parts.
target_sources(penumbra PRIVATE viewer.cpp viewer_controls.cpp viewer_render.cpp
  view_files.cpp)
target_link_libraries(penumbra PRIVATE
  penumbra_render penumbra_platform penumbra_ui penumbra_raytrace penumbra_compare penumbra_bench
  CLI11::CLI11 nlohmann_json::nlohmann_json ZLIB::ZLIB penumbra_warnings)
set_target_properties(penumbra PROPERTIES RUNTIME_OUTPUT_DIRECTORY ${CMAKE_BINARY_DIR})
add_dependencies(penumbra penumbra_shaders)
