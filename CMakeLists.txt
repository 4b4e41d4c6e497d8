# penumbra: soft shadows from area lights (Agrawala et al. 2000), interactive and offline.
cmake_minimum_required(VERSION 3.25)
project(penumbra LANGUAGES C CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo)
endif()

option(PENUMBRA_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(PENUMBRA_TESTS "Build the test suite" ON)

# Dependencies: Debian packages only (third_party/debian-packages.txt).
add_subdirectory(third_party)

# Warnings on everything; -Werror on the project's own code (the penumbra_warnings target).
add_compile_options(-Wall -Wextra)
add_library(penumbra_warnings INTERFACE)
target_compile_options(penumbra_warnings INTERFACE -Werror -Wno-error=deprecated-declarations)
if(PENUMBRA_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer -fno-sanitize-recover=undefined)
  add_link_options(-fsanitize=address,undefined)
endif()

# Shaders are copied next to the binary (build/shaders), where penumbra finds them from any
# working directory; the source folder is the fallback for tests run from the tree.
set(PENUMBRA_SHADER_SOURCE_DIR ${CMAKE_SOURCE_DIR}/shaders)
file(GLOB PENUMBRA_SHADERS CONFIGURE_DEPENDS ${CMAKE_SOURCE_DIR}/shaders/*)
add_custom_target(penumbra_shaders ALL
  COMMAND ${CMAKE_COMMAND} -E copy_directory ${CMAKE_SOURCE_DIR}/shaders ${CMAKE_BINARY_DIR}/shaders
  DEPENDS ${PENUMBRA_SHADERS}
  COMMENT "Copying shaders")

# Modules, in dependency order: each may use only those above it.
add_subdirectory(src/core)
add_subdirectory(src/compare)
add_subdirectory(src/bench)
add_subdirectory(src/scene)
add_subdirectory(src/shadow)
add_subdirectory(src/raytrace)
add_subdirectory(src/gpu)
add_subdirectory(src/platform)
add_subdirectory(src/render)
add_subdirectory(src/ui)
add_subdirectory(src/app)

if(PENUMBRA_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
