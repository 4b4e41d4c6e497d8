# raytrace: Embree and image-based shadow-ray tracers, the coherence sampler, offline integrators.
add_library(penumbra_raytrace STATIC
  receivers.cpp embree_scene.cpp shaft.cpp occluder_bvh.cpp primary_hits.cpp shadow_tracer.cpp light_cells.cpp progress.cpp
  depth_image.cpp image_tracer.cpp coherence_sampler.cpp reference.cpp cbrt.cpp trace_light.cpp)
target_link_libraries(penumbra_raytrace
  PUBLIC penumbra_scene penumbra_shadow
  PRIVATE embree penumbra_warnings)
