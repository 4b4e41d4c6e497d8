#version 450
// Not a pass: tests/render/layout_test.cpp compiles it to read the std430 layouts of
// common.glsl's structs back from the driver and compare them with render/gpu_layouts.h.
#include "common.glsl"
layout(local_size_x = 1) in;
layout(std430, binding = BIND_SSBO_LIGHTS) buffer Lights { LightGpu lights[]; };
layout(std430, binding = BIND_SSBO_VIEWS) buffer Views { LightViewGpu views[]; };
void main() {
  // Every member used, so that none is optimized away.
  lights[0].position += lights[1].direction + lights[1].radiance + vec4(lights[1].outline) + lights[1].shade;
  views[0].viewProj += views[1].view;
  views[0].params += views[1].eye;
}
