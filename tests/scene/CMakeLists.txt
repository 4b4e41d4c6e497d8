# Scene tests: the loaders against real and broken glTF files, scene files, lights.
penumbra_add_test(scene_test
  SOURCES gltf_real_test.cpp gltf_broken_test.cpp gltf_validation_test.cpp gltf_lights_test.cpp
    scene_file_test.cpp scenes_test.cpp light_test.cpp lod_test.cpp
  LIBS penumbra_scene TinyGLTF::TinyGLTF nlohmann_json::nlohmann_json
  LABELS unit)
