penumbra_add_test(core_test SOURCES sampling_test.cpp polygon_test.cpp image_io_test.cpp input_guard_test.cpp
  ray_offset_test.cpp text_file_test.cpp image_test.cpp parse_test.cpp
  LIBS penumbra_core PNG::PNG LABELS unit)
# core/percentile: nearest rank, the interpolated median and quartiles (the bench's spread).
penumbra_add_test(percentile_test SOURCES percentile_test.cpp LIBS penumbra_core LABELS unit)
