penumbra_add_test(core_test SOURCES sampling_test.cpp polygon_test.cpp image_io_test.cpp input_guard_test.cpp
  ray_offset_test.cpp
  LIBS penumbra_core PNG::PNG LABELS unit)
