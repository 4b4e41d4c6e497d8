penumbra_add_test(shadow_test SOURCES exact_attenuation_test.cpp plan_test.cpp light_faces_test.cpp settings_schema_test.cpp
  LIBS penumbra_shadow LABELS unit)
