# ui: Dear ImGui panels that edit plain settings structs (ImGui's GLFW/OpenGL3 backends).
add_library(penumbra_ui panels.cpp imgui_backend.cpp)
target_link_libraries(penumbra_ui
  PUBLIC penumbra_render PkgConfig::IMGUI glfw
  PRIVATE penumbra_warnings)
