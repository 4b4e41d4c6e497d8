#version 450
// The LAM display pass's second half: the pixels lam_shadow.comp listed get their factor
// from the LAM's resident sample views (lamFallbackShadow), stored as (factor, 1).
#include "common.glsl"
#include "light_views.glsl"
#include "lam_lookup.glsl"
layout(local_size_x = LAM_FALLBACK_GROUP) in;

layout(binding = BIND_TEX_GBUFFER_POSITION) uniform sampler2D gPosition;
layout(binding = BIND_TEX_GBUFFER_NORMAL) uniform sampler2D gNormal;
layout(rg32f, binding = BIND_IMAGE_OUTPUT) writeonly uniform image2D uFactor;

void main() {
  uint i = gl_GlobalInvocationID.x;
  if (i >= count) return;
  ivec2 px = ivec2(pixels[i] & 0xffffu, pixels[i] >> 16);
  vec3 p = texelFetch(gPosition, px, 0).xyz;
  vec3 n = geometricNormal(texelFetch(gNormal, px, 0));
  imageStore(uFactor, px, vec4(lamFallbackShadow(p, n), 1.0, 0.0, 0.0));
}
