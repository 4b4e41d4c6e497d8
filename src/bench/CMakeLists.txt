# bench: the benchmark's error metrics against the reference, speed ratios, Pareto front and
# its reports (CSV, Markdown, SVG plot). No GL; `penumbra bench` runs the renders.
add_library(penumbra_bench STATIC bench_metrics.cpp bench_report.cpp)
target_link_libraries(penumbra_bench PUBLIC penumbra_core PRIVATE penumbra_warnings)
