# bench: `penumbra bench` as a library. The sweep (which runs), the runner (the reference,
# repetitions interleaved across runs, GPU and CPU timing, speed ratios, the files), the error
# metrics against the reference, the Pareto front and noise-aware ranking, and the reports (CSV,
# Markdown, SVG plot). The app parses the command line and calls runBench.
add_library(penumbra_bench STATIC bench_metrics.cpp bench_report.cpp sweep.cpp bench_runner.cpp)
target_link_libraries(penumbra_bench PUBLIC penumbra_core penumbra_render PRIVATE penumbra_warnings)
