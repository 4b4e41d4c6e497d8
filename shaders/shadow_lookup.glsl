// Light shadow factors for shade.frag. The light uSoftLight gets its soft input, a per-pixel
// factor (SHADOW_TEXTURE: from the LAM's display pass, accumulation or a CPU tracer); SHADOW_PCSS filters
// the lights whose shade.y is a width; SHADOW_HARD, where the pass shades a light with hard
// shadow maps, compiles their lookup: lights[l].outline.z is the first slot (-1 for none) and
// outline.w the light's face count, one map per face (shadow/light_view.h). A pass compiles
// only the lookups its lights use: llvmpipe runs every branch under a mask, taken or not.
#include "light_views.glsl"

layout(binding = BIND_TEX_VIEW_MAPS) uniform sampler2DArray uHardMaps;
#if defined(HARD_VIEWS_SSBO)
layout(std430, binding = BIND_SSBO_HARD_VIEWS) readonly buffer HardViews { LightViewGpu hardViews[]; };
#else
layout(std140, binding = BIND_UBO_HARD_VIEWS) uniform HardViews { LightViewGpu hardViews[MAX_HARD_VIEWS]; };
#endif
uniform int uSoftLight;  // the light whose soft input is bound (-1: none)

#if defined(SHADOW_TEXTURE)
// Precomputed per pixel (the LAM's display pass, accumulated shadow maps, or a CPU tracer):
// RG = (sum, weight).
layout(binding = BIND_TEX_SHADOW_INPUT) uniform sampler2D uShadowTexture;
#endif
#if defined(SHADOW_PCSS)
#include "pcss.glsl"
#endif

// n: the geometric normal of the side the camera sees; a light below its horizon is blocked
// by the surface itself (shaders/common.glsl).
// The slot of the light's face (maps slot .. slot + faces - 1) whose window holds p; -1 if
// none (outside the region). A single face answers everywhere, as one map always has.
int hardFace(int slot, int faces, vec3 p) {
  if (faces == 1) return slot;
  for (int f = slot; f < slot + faces; ++f)
    if (inWindow(hardViews[f], p)) return f;
  return -1;
}

// A point in no face is unshadowed; in a face, the receiver-plane test (viewLit).
float hardShadow(int slot, int faces, vec3 p, vec3 n, vec3 eye, float biasRel) {
  if (dot(n, eye - p) <= 0.0) return 0.0;
  int f = hardFace(slot, faces, p);
  if (f < 0) return 1.0;
  return viewLit(hardViews[f], uHardMaps, f, p, n, biasRel);
}

float shadowFactor(int l, vec3 p, vec3 n, LightGpu L, ivec2 px) {
  if (L.position.w != 0.0 && dot(p - L.position.xyz, L.direction.xyz) <= 0.0) return 0.0;
  if (L.direction.w == 0.0) return 1.0;  // no shadow pass
  int slot = L.outline.z, faces = max(L.outline.w, 1);
#if defined(SHADOW_PCSS)
  // PCSS filters the shadow map of the light's face that holds p.
  if (L.shade.y > 0.0) {
    if (dot(n, L.position.xyz - p) <= 0.0) return 0.0;
    int f = hardFace(slot, faces, p);
    return f < 0 ? 1.0 : pcssShadow(f, p, n, L);
  }
#endif
  if (l == uSoftLight) {
#if defined(SHADOW_TEXTURE)
    vec2 s = texelFetch(uShadowTexture, px, 0).rg;
    return s.g > 0.0 ? clamp(s.r / s.g, 0.0, 1.0) : 0.0;
#endif
  }
#if defined(SHADOW_HARD)
  return slot >= 0 ? hardShadow(slot, faces, p, n, L.position.xyz, L.shade.z) : 1.0;
#else
  return 1.0;
#endif
}
