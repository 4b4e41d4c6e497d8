# core: math helpers, images and their files, sampling, errors, parallel-for. No GL.
add_library(penumbra_core
  image.cpp image_io.cpp sampling.cpp polygon.cpp atomic_file.cpp paths.cpp interrupt.cpp
  text.cpp json_depth.cpp ray_offset.cpp percentile.cpp parallel.cpp parse.cpp text_file.cpp)
target_include_directories(penumbra_core PUBLIC ${CMAKE_SOURCE_DIR}/src)
target_link_libraries(penumbra_core
  PUBLIC penumbra_glm TBB::tbb
  PRIVATE penumbra_warnings OpenEXR::OpenEXR PNG::PNG PkgConfig::STB)
target_compile_definitions(penumbra_core PRIVATE PENUMBRA_SHADER_SOURCE_DIR="${PENUMBRA_SHADER_SOURCE_DIR}")
