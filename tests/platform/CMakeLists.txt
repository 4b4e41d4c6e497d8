# platform/device_choice: the EGL device order, pure (no EGL, no GL).
penumbra_add_test(device_choice_test SOURCES device_choice_test.cpp
  LIBS penumbra_device_choice penumbra_core LABELS unit)
