# compare/ without the CLI: statistics, refusals, heat map, base64, the HTML report.
penumbra_add_test(compare_test SOURCES compare_test.cpp LIBS penumbra_compare LABELS unit)
# compare/flip: FLIP against the paper's formulas on uniform pairs, its properties, --metric flip.
penumbra_add_test(flip_test SOURCES flip_test.cpp LIBS penumbra_compare LABELS unit)
# `penumbra compare` and `render --expect` with --metric flip, run as a user would (exit 0 / 2 / 3).
penumbra_add_test(flip_cli_test SOURCES flip_cli_test.cpp ${CMAKE_SOURCE_DIR}/tests/app/cli_run.cpp
  LIBS penumbra_core LABELS app)
target_include_directories(flip_cli_test PRIVATE ${CMAKE_SOURCE_DIR}/tests/app)
add_dependencies(flip_cli_test penumbra)
