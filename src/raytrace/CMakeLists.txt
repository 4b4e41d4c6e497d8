# raytrace: Embree and image-based shadow-ray tracers, the coherence sampler, offline integrators.
add_library(penumbra_raytrace INTERFACE)
target_link_libraries(penumbra_raytrace INTERFACE penumbra_shadow)
