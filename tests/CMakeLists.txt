# Tests mirror src/: unit tests without GL, EGL render tests, window tests under Xvfb.
include(GoogleTest)
# penumbra_add_test(NAME SOURCES... LIBS ...): one gtest executable, tests discovered by ctest.
function(penumbra_add_test name)
  cmake_parse_arguments(T "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${T_SOURCES})
  target_link_libraries(${name} PRIVATE ${T_LIBS} GTest::gtest_main penumbra_warnings)
  target_compile_definitions(${name} PRIVATE
    PENUMBRA_SOURCE_DIR="${CMAKE_SOURCE_DIR}" PENUMBRA_BINARY_DIR="${CMAKE_BINARY_DIR}")
  gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS "${T_LABELS}"
    SKIP_RETURN_CODE 77)
endfunction()

add_subdirectory(core)
add_subdirectory(platform)
add_subdirectory(compare)
add_subdirectory(scene)
add_subdirectory(shadow)
add_subdirectory(raytrace)
add_subdirectory(gpu)
add_subdirectory(render)
add_subdirectory(app)
add_subdirectory(bench)
add_subdirectory(ui)
add_subdirectory(golden)
