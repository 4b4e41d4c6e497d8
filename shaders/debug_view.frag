#version 450
// The previewer's debug views (render/debug_view.h): per pixel, the LAM layer its surface
// falls in, the layers its LAM texel holds, a layer's depth there; a LAM layer as the light's
// centre sees it; and the heat map |interactive ATT - still ATT|. Output is display-ready
// (no sRGB encoding follows).
#include "common.glsl"
#include "light_views.glsl"
#include "lam_lookup.glsl"

in vec2 vUv;
layout(binding = BIND_TEX_GBUFFER_POSITION) uniform sampler2D gPosition;  // xyz world (metres), w = coverage
layout(binding = BIND_TEX_GBUFFER_NORMAL) uniform sampler2D gNormal;    // octahedral shading, geometric normals
layout(binding = BIND_TEX_DEBUG_SHADOW_A) uniform sampler2D uShadowA;   // interactive: R = ATT, G = coverage
layout(binding = BIND_TEX_DEBUG_SHADOW_B) uniform sampler2D uShadowB;   // the still: R = ATT, G = coverage
uniform int uMode;     // 0 layer index, 1 layer count, 2 layer depth, 3 LAM ATT, 4 LAM depth, 5 error
uniform int uLayer;    // the layer shown by modes 2..4
uniform float uScale;  // mode 5: |dATT| * uScale = 1 is red
out vec4 outColor;

const vec3 kBackground = vec3(0.05);
const vec3 kOutside = vec3(0.12);           // outside the LAM's view
const vec3 kNoLayer = vec3(0.0);               // the texel holds no layer
const vec3 kFallback = vec3(0.45, 0.3, 0.45);  // no layer matches: the resident fallback views answer

vec3 palette(int i) {
  const vec3 c[8] = vec3[8](vec3(0.9, 0.25, 0.2), vec3(0.3, 0.8, 0.3), vec3(0.25, 0.45, 0.95), vec3(0.95, 0.85, 0.2),
                            vec3(0.2, 0.85, 0.85), vec3(0.85, 0.3, 0.85), vec3(0.95, 0.55, 0.15), vec3(0.9));
  return c[i & 7];
}

// Black -> red -> yellow -> white as t goes 0 -> 1 -> 2 -> 3.
vec3 heat(float t) { return clamp(vec3(t, t - 1.0, t - 2.0), 0.0, 1.0); }

// Depth (metres) mapped to grey between face f's centre view's near (white) and far (dark)
// planes.
vec3 depthGrey(int f, float d) {
  vec4 params = uLamParams[f];
  float t = clamp((d - params.x) / max(params.y - params.x, 1e-6), 0.0, 1.0);
  return vec3(1.0 - 0.85 * sqrt(t));
}

// p's nearest LAM texel as lamLookup reads it (lamMatch, in the face that holds p): x = the
// matching layer (-1 none: the resident fallback views answer, -2 outside every face), y =
// layers at the texel, z = depth of layer uLayer there (0: empty); w = the face.
vec4 lamTexel(vec3 p, vec3 n) {
  int f = lamFace(p);
  if (f == uLamFaces) return vec4(-2.0, 0.0, 0.0, 0.0);
  LamFace F = lamFaceAt(f);
  LightViewGpu v = F.centre;
  vec4 c = v.viewProj * vec4(p, 1.0);
  vec2 ndc = c.xy / c.w;
  int res = int(v.params.w);
  ivec2 q = clamp(ivec2((0.5 * ndc + 0.5) * float(res)), ivec2(0), ivec2(res - 1));
  float att;
  int match = lamMatch(F, q, (v.view * vec4(p, 1.0)).xyz, mat3(v.view) * n, lamTolerance(v, c.w), att);
  int count = lamLayerCount(F, q);
  float depthK = uLayer < count ? lamEntryAt(F.slice0 + uLayer, q).depth : 0.0;
  return vec4(float(match), float(count), depthK, float(f));
}

void main() {
  if (uMode == 3 || uMode == 4) {  // the LAM layer itself, the light centre's view (face 0)
    int res = int(uLamParams[0].w);
    ivec2 q = clamp(ivec2(vUv * float(res)), ivec2(0), ivec2(res - 1));
    LamFace F = lamFaceAt(0);
    bool present = uLayer < lamLayerCount(F, q);
    LamEntry e = lamEntryAt(F.slice0 + min(uLayer, F.layers - 1), q);
    vec3 c = !present ? vec3(0.05, 0.05, 0.2) : uMode == 3 ? vec3(e.att) : depthGrey(0, e.depth);
    outColor = vec4(c, 1.0);
    return;
  }
  if (uMode == 5) {
    vec2 a = texture(uShadowA, vUv).rg, b = texture(uShadowB, vUv).rg;
    outColor = vec4(a.g > 0.0 && b.g > 0.0 ? heat(abs(a.r - b.r) * uScale) : kBackground, 1.0);
    return;
  }
  vec4 pos = texture(gPosition, vUv);
  if (pos.w == 0.0) {
    outColor = vec4(kBackground, 1.0);
    return;
  }
  vec3 n = geometricNormal(texture(gNormal, vUv));  // the seen side's, as shade.frag
  vec4 t = lamTexel(pos.xyz, n);
  vec3 c;
  if (t.x == -2.0) c = kOutside;
  else if (uMode == 0) c = t.x >= 0.0 ? palette(int(t.x)) : t.y > 0.0 ? kFallback : kNoLayer;
  else if (uMode == 1) c = t.y > 0.0 ? palette(int(t.y) - 1) : kNoLayer;
  else c = t.z > 0.0 ? depthGrey(int(t.w), t.z) * (int(t.x) == uLayer ? vec3(0.6, 1.0, 0.6) : vec3(1.0)) : vec3(0.05, 0.05, 0.2);
  outColor = vec4(c, 1.0);
}
