# ui: the previewer's settings, camera, light edits, CSV reader, accuracy plot, still worker,
# rebuild schedule, frame log and input events (unit tests), and window tests that run the real
# previewer in a private Xvfb server, driven by xdotool.
penumbra_add_test(ui_test
  SOURCES settings_store_test.cpp camera_control_test.cpp light_edit_test.cpp bench_csv_test.cpp
    accuracy_plot_test.cpp still_job_test.cpp rebuild_scheduler_test.cpp frame_log_test.cpp input_events_test.cpp window_test.cpp
    x_session.cpp
  LIBS penumbra_ui penumbra_raytrace penumbra_core nlohmann_json::nlohmann_json
  LABELS ui)
add_dependencies(ui_test penumbra)
