# Command-line tests: the built binary run as a user would, exit codes, files, JSON.
penumbra_add_test(cli_test SOURCES cli_test.cpp cli_run.cpp
  LIBS penumbra_core nlohmann_json::nlohmann_json LABELS app)
add_dependencies(cli_test penumbra)
# `penumbra bench`: the quick run end to end, and its metrics and report writers.
penumbra_add_test(bench_test SOURCES bench_test.cpp LIBS penumbra_bench penumbra_core LABELS app)
add_dependencies(bench_test penumbra)
# Hostile and careless input against the binary: exit codes, one clean line, no file clobbered.
penumbra_add_test(hostile_input_test SOURCES hostile_input_test.cpp LIBS penumbra_core OpenEXR::OpenEXR LABELS app)
add_dependencies(hostile_input_test penumbra)
# `penumbra compare` and `render --expect` end to end (exit 0 / 2 / 3, diff image, report).
penumbra_add_test(compare_cli_test SOURCES compare_cli_test.cpp cli_run.cpp
  LIBS penumbra_core LABELS app)
add_dependencies(compare_cli_test penumbra)
# The EGL device of headless runs: `penumbra devices`, PENUMBRA_GPU_DEVICE / --gpu-device.
penumbra_add_test(device_test SOURCES device_test.cpp cli_run.cpp LIBS penumbra_core LABELS app)
add_dependencies(device_test penumbra)
# `render --tile I/N` and `penumbra merge`: tiles joined are the whole still, bit for bit.
penumbra_add_test(tile_test SOURCES tile_test.cpp cli_run.cpp LIBS penumbra_core nlohmann_json::nlohmann_json LABELS app)
add_dependencies(tile_test penumbra)
