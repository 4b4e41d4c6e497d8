# scene: the scene model, the scene-file and glTF loaders and their validation, lights, camera.
add_library(penumbra_scene scene.cpp light.cpp shapes.cpp)
target_link_libraries(penumbra_scene
  PUBLIC penumbra_core
  PRIVATE penumbra_warnings)
