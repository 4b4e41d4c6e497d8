# gpu module tests: shader loading and error reporting, on a real headless context.
penumbra_add_test(gpu_test SOURCES program_test.cpp
  LIBS penumbra_gpu penumbra_platform LABELS render)
