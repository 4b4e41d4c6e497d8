# shadow: the CPU side of the shadow algorithms (bias policy, frusta, the render plan). No GL.
add_library(penumbra_shadow INTERFACE)
target_link_libraries(penumbra_shadow INTERFACE penumbra_scene)
