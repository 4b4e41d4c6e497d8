#version 450
// Accumulated shadow maps (Heckbert & Herf 1997), per frame: each G-buffer pixel gets one
// vote from each light-sample view of the batch that sees it. (sum V, count) accumulate.
#include "common.glsl"
#include "light_views.glsl"
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = 0) uniform sampler2D gPosition;
layout(binding = 1) uniform sampler2D gNormal;
layout(binding = 3) uniform sampler2DArray uViewMaps;
layout(std430, binding = 0) readonly buffer Views { LightViewGpu views[]; };
layout(rg32f, binding = 0) uniform image2D uAccum;

uniform ivec2 uSize;
uniform int uViewFirst;
uniform int uViewCount;
uniform float uBiasRel;
uniform vec3 uLightCentre;

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (px.x >= uSize.x || px.y >= uSize.y) return;
  vec4 pos = texelFetch(gPosition, px, 0);
  if (pos.w == 0.0) return;
  vec3 n = facing(texelFetch(gNormal, px, 0).xyz, pos.xyz, uLightCentre);
  vec3 q = offsetReceiver(views[uViewFirst], pos.xyz, n);
  vec2 acc = imageLoad(uAccum, px).xy;
  for (int i = 0; i < uViewCount; ++i) acc.x += litFromView(views[uViewFirst + i], uViewMaps, i, q, uBiasRel);
  acc.y += float(uViewCount);
  imageStore(uAccum, px, vec4(acc, 0.0, 0.0));
}
