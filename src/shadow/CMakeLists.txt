# shadow: the CPU side of the shadow algorithms (light views, bias policy, exact references,
# the render plan). No GL.
add_library(penumbra_shadow STATIC
  light_view.cpp
  settings.cpp
  settings_schema.cpp
  bias.cpp
  plan.cpp
  shadow_region.cpp
  exact_attenuation.cpp)
target_link_libraries(penumbra_shadow
  PUBLIC penumbra_scene
  PRIVATE penumbra_warnings)
