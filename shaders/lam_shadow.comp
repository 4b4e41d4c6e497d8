#version 450
// The LAM display pass: each G-buffer pixel's shadow factor from the LAM's layers
// (lam_lookup.glsl), stored as (factor, 1) for the shade pass (SHADOW_TEXTURE); outside every
// face, the horizon term. A pixel in a face that no layer answers is appended to the fallback
// list for lam_fallback.comp, which the list's own dispatch arguments size.
#include "common.glsl"
#include "light_views.glsl"
#include "lam_lookup.glsl"
layout(local_size_x = LAM_DISPLAY_GROUP_X, local_size_y = LAM_DISPLAY_GROUP_Y) in;

layout(binding = BIND_TEX_GBUFFER_POSITION) uniform sampler2D gPosition;
layout(binding = BIND_TEX_GBUFFER_NORMAL) uniform sampler2D gNormal;
layout(rg32f, binding = BIND_IMAGE_OUTPUT) writeonly uniform image2D uFactor;
uniform ivec2 uSize;

void main() {
  ivec2 px = ivec2(gl_GlobalInvocationID.xy);
  if (px.x >= uSize.x || px.y >= uSize.y) return;
  vec4 pos = texelFetch(gPosition, px, 0);
  if (pos.w == 0.0) return;  // nothing here: the shade pass does not read the factor
  vec3 n = geometricNormal(texelFetch(gNormal, px, 0));  // the seen side's, see common.glsl
  int f = lamFace(pos.xyz);
  float att = f == uLamFaces ? lamHorizon(pos.xyz, n) : 0.0;  // outside every face: one plane test
  if (f == uLamFaces || lamLookup(f, pos.xyz, n, att)) {
    imageStore(uFactor, px, vec4(att, 1.0, 0.0, 0.0));
    return;
  }
  atomicAdd(counted, 1u);
  uint i = atomicAdd(count, 1u);
  if (i % uint(LAM_FALLBACK_GROUP) == 0u) atomicAdd(groups[0], 1u);
  pixels[i] = uint(px.x) | (uint(px.y) << 16);
}
