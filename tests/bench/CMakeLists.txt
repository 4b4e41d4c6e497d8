# The bench library (src/bench) without the command line: the sweep, the quartiles from
# repetitions, the noise-aware ranking, the CSV and SVG (no GL) ...
penumbra_add_test(bench_report_test SOURCES sweep_report_test.cpp LIBS penumbra_bench LABELS unit)
# ... and the runner on a tiny scene through headless EGL: interleaved repetitions, q1 <= median <= q3.
penumbra_add_test(bench_runner_test SOURCES bench_runner_test.cpp LIBS penumbra_bench penumbra_platform
  LABELS render)
add_dependencies(bench_runner_test penumbra_shaders)
