#version 450
// Accumulated shadow maps (Heckbert & Herf 1997), per frame: each G-buffer pixel gets one
// vote from each light-sample view of the batch that sees it. (sum V, count) accumulate.
#include "common.glsl"
#include "light_views.glsl"
#include "sample_views.glsl"
layout(local_size_x = 8, local_size_y = 8) in;

layout(binding = BIND_TEX_GBUFFER_POSITION) uniform sampler2D gPosition;
layout(binding = BIND_TEX_GBUFFER_NORMAL) uniform sampler2D gNormal;
layout(binding = BIND_TEX_VIEW_MAPS) uniform sampler2DArray uViewMaps;
layout(std430, binding = BIND_SSBO_VIEWS) readonly buffer Views { LightViewGpu views[]; };
layout(rg32f, binding = BIND_IMAGE_OUTPUT) uniform image2D uAccum;

uniform ivec2 uSize;
uniform int uViewFirst;
uniform int uViewCount;
uniform float uBiasRel;
uniform vec3 uLightCentre;
uniform vec3 uLightDir;
uniform int uWeighted;  // 1: irradiance weighting

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (px.x >= uSize.x || px.y >= uSize.y) return;
  vec4 pos = texelFetch(gPosition, px, 0);
  if (pos.w == 0.0) return;
  vec3 n = geometricNormal(texelFetch(gNormal, px, 0));  // the seen side's, see common.glsl
  LightViewGpu v0 = views[uViewFirst];
  SampleReceiver r = sampleReceiver(pos.xyz, n, kNormalOffsetTexels * texelFootprint(v0, viewDepth(v0, pos.xyz)), uBiasRel);
  vec2 acc = imageLoad(uAccum, px).xy;
  if (uWeighted == 0) {
    for (int i = 0; i < uViewCount; ++i) acc.x += sampleLit(uViewFirst + i, r, uViewMaps, i);
    acc.y += float(uViewCount);
  } else {
    // Irradiance weighting: each view's vote weighted by its sample's cos_i cos_l / r^2.
    for (int i = 0; i < uViewCount; ++i) {
      vec3 toL = views[uViewFirst + i].eye.xyz - pos.xyz;
      float r2 = max(dot(toL, toL), 1e-30);
      vec3 l = toL * inversesqrt(r2);
      float w = max(dot(n, l), 0.0) * max(-dot(l, uLightDir), 0.0) / r2;
      acc.x += w * sampleLit(uViewFirst + i, r, uViewMaps, i);
      acc.y += w;
    }
  }
  imageStore(uAccum, px, vec4(acc, 0.0, 0.0));
}
