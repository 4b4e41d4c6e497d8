# scene: the scene model, the scene-file and glTF loaders and their validation, lights, camera.
add_library(penumbra_scene scene.cpp light.cpp shapes.cpp lod.cpp
  load.cpp scene_file.cpp gltf_loader.cpp gltf_scene.cpp gltf_accessor.cpp gltf_schema.cpp json_keys.cpp)
target_link_libraries(penumbra_scene
  PUBLIC penumbra_core
  PRIVATE penumbra_warnings meshoptimizer::meshoptimizer TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json PkgConfig::STB)
