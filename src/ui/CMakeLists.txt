# ui: Dear ImGui panels that edit plain settings structs (ImGui's GLFW/OpenGL3 backends), the
# key table and help overlay, light edits and camera control side by side, the still and bench
# workers, the progressive rebuild's schedule, the frame log, the raw input events, the
# persistent settings store, and the accuracy panel's plot (the bench's rows and ranking, from
# penumbra_bench: ui uses bench, never the other way).
add_library(penumbra_ui panels.cpp scene_panel.cpp shadow_panel.cpp light_panel.cpp view_panel.cpp
  camera_panel.cpp performance_panel.cpp still_panel.cpp bench_panel.cpp help_overlay.cpp
  key_bindings.cpp light_edit.cpp settings_store.cpp imgui_backend.cpp camera_control.cpp still_job.cpp bench_job.cpp
  rebuild_scheduler.cpp frame_log.cpp input_events.cpp accuracy_plot.cpp)
target_link_libraries(penumbra_ui
  PUBLIC penumbra_render penumbra_bench PkgConfig::IMGUI glfw nlohmann_json::nlohmann_json
  PRIVATE penumbra_warnings)
