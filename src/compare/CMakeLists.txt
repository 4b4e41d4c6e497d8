# compare: image comparison against tolerances (absolute or FLIP), its heat map and HTML report. Uses only core.
add_library(penumbra_compare flip.cpp image_compare.cpp report.cpp)
target_link_libraries(penumbra_compare PUBLIC penumbra_core PRIVATE penumbra_warnings)
