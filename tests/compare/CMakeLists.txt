# compare/ without the CLI: statistics, refusals, heat map, base64, the HTML report.
penumbra_add_test(compare_test SOURCES compare_test.cpp LIBS penumbra_compare LABELS unit)
