penumbra_add_test(core_test SOURCES sampling_test.cpp polygon_test.cpp image_io_test.cpp
  LIBS penumbra_core PNG::PNG LABELS unit)
